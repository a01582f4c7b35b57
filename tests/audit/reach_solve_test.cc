// Secure by construction: a plan the audit calls insecure becomes secure
// when the solver keeps the reach sets of the scheduled gaps clear.
#include <gtest/gtest.h>

#include <memory>

#include "vigil/audit.h"
#include "vigil/autodiff_objective.h"
#include "vigil/reach_set_constraint.h"
#include "vigil/solver.h"
#include "vigil/verifier.h"

namespace vigil {
namespace {

// Path energy: r = q_j - q_{j-1}.
template <int kDim>
struct Step {
  template <typename T>
  void operator()(const T* x, T* r) const {
    for (int i = 0; i < kDim; ++i) r[i] = x[kDim + i] - x[i];
  }
};

// (x, y) in 2-D, (x, y, z) in 3-D.
template <int kDim>
Eigen::VectorXd P(double x, double y, double z = 0.0) {
  Eigen::VectorXd p(kDim);
  p[0] = x, p[1] = y;
  if (kDim == 3) p[2] = z;
  return p;
}

// Two agents cross a 20 m field in 20 steps (v = 2) on parallel lines 1 m
// apart and meet at steps 7 and 13 (one-step windows); in between b visits
// a waypoint 4 m north, out of sight of a.  A protected vault lies 2.5 m
// south of a's line, under the middle of the 7-13 gap: the ellipse of that
// gap (budget 12 m, foci about 6 m apart) reaches it unless a's meeting
// points move north or apart.  In 3-D the same happens in the plane z = 0,
// with the vault 2 m thick.
template <int kDim>
struct Scenario {
  Problem problem{kDim, 20, 2.0};
  ObservationModel observation{0.75, true, true};
  std::vector<ProtectedZone> zones;
  std::vector<int> schedule = {0, 7, 13, 20};

  Scenario() {
    for (const auto& [name, y] : {std::pair{"a", 0.0}, std::pair{"b", -1.0}}) {
      Agent agent;
      agent.name = name;
      agent.start = P<kDim>(0, y);
      agent.goal = P<kDim>(20, y);
      problem.AddAgent(agent);
    }
    auto energy =
        std::make_unique<AutoDiffObjectiveTerm<Step<kDim>, kDim, 2, kDim>>(
            "energy", Step<kDim>{}, 1.0);
    for (int a = 0; a < 2; ++a) {
      for (int j = 1; j <= 20; ++j) {
        energy->AddStencil({PositionRef{a, j - 1}, PositionRef{a, j}});
      }
    }
    problem.AddObjectiveTerm(std::move(energy));
    zones.push_back(
        {"vault", ConvexZone::Box(P<kDim>(9, -4, -1), P<kDim>(11, -2.5, 1))});
    problem.AddZone("vault", zones[0].zone);  // protected zones stay forbidden
    problem.AddMeeting("meet/7", 0, 1, {7, 7}, 0.5);
    problem.AddMeeting("meet/13", 0, 1, {13, 13}, 0.5);
    problem.AddWaypoint("north", P<kDim>(10, 4), 0.3, {10, 10}, 1);
  }

  void AddReachSets(double margin) {
    for (int a = 0; a < 2; ++a) {
      for (size_t i = 1; i < schedule.size(); ++i) {
        AddReachSetConstraint(&problem,
                              "reach/" + problem.agent(a).name + "/" +
                                  std::to_string(schedule[i - 1]),
                              a, schedule[i - 1], schedule[i], zones, margin);
      }
    }
  }

  Trajectory Solve(SolverSummary* summary) {
    SolverOptions options;
    options.max_iterations = 3000;
    Trajectory q = problem.StraightLine();
    vigil::Solve(options, &problem, &q, summary);
    return q;
  }
};

template <int kDim>
void CheckReachSetsMakeThePlanSecure() {
  Scenario<kDim> plain;
  SolverSummary summary;
  const Trajectory q = plain.Solve(&summary);
  ASSERT_EQ(summary.status, SolverStatus::kConverged) << summary.message << "\n"
                                                      << summary.FullReport();
  ASSERT_TRUE(Verify(plain.problem, q).Feasible(1e-6));
  const AuditReport before =
      AuditPlan(plain.problem, q, plain.observation, plain.zones);
  EXPECT_FALSE(before.secure);
  ASSERT_FALSE(before.breaches.empty());
  EXPECT_EQ(before.breaches[0].step_from, 7);
  EXPECT_EQ(before.breaches[0].step_to, 13);
  std::printf("%d-D without reach sets: %s\n", kDim,
              before.FullReport(plain.problem).c_str());

  Scenario<kDim> secure;
  secure.AddReachSets(0.05);
  SolverSummary secure_summary;
  const Trajectory qs = secure.Solve(&secure_summary);
  ASSERT_EQ(secure_summary.status, SolverStatus::kConverged)
      << secure_summary.message;
  const VerificationReport verified = Verify(secure.problem, qs);
  EXPECT_TRUE(verified.Feasible(1e-6)) << verified.Table(1e-6);
  const AuditReport after =
      AuditPlan(secure.problem, qs, secure.observation, secure.zones);
  EXPECT_TRUE(after.secure) << after.FullReport(secure.problem);
  std::printf(
      "%d-D with reach sets: %s after %d iterations, energy %.4g -> "
      "%.4g\n",
      kDim, after.BriefReport(secure.problem).c_str(),
      secure_summary.iterations, summary.final_objective,
      secure_summary.final_objective);
}

TEST(ReachSolveTest, ReachSetConstraintsMakeThePlanSecure2d) {
  CheckReachSetsMakeThePlanSecure<2>();
}
TEST(ReachSolveTest, ReachSetConstraintsMakeThePlanSecure3d) {
  CheckReachSetsMakeThePlanSecure<3>();
}

}  // namespace
}  // namespace vigil
