// The public test kit (vigil/testing/constraint_checks.h): every built-in
// constraint passes it, and each check fails on the obvious mutant (a wrong
// Jacobian entry, a projection that is not idempotent, one that is not the
// nearest point).
#include "vigil/testing/constraint_checks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <memory>
#include <random>

#include "vigil/problem.h"
#include "vigil/reach_set_constraint.h"

namespace vigil {
namespace {

using testing::CheckJacobian;
using testing::CheckProjection;
using testing::CheckResult;

Eigen::VectorXd V(double x, double y) { return Eigen::Vector2d(x, y); }

// Three agents crossing a field with every built-in kind, and a trajectory
// that wanders (so that zones, meetings and separation are active).
struct Field {
  Problem problem{2, 8, 1.5};
  Trajectory q;
  Field() : q(1, 1, 2) {
    problem.AddAgent({"a", V(0, 0), V(8, 0), std::nullopt});
    problem.AddAgent({"b", V(0, 2), V(8, 2), std::nullopt});
    problem.AddAgent({"c", V(4, -3), std::nullopt, std::nullopt});
    problem.AddZone("z", ConvexZone::Box(V(3, -0.5), V(5, 0.5)),
                    {.margin = 0.1});
    problem.AddZone("z_points", ConvexZone::Box(V(3, 1.5), V(5, 2.5)),
                    {.segments = false});
    problem.AddWaypoint("w", V(4, 1), 0.5, {2, 6});
    problem.AddWaypoint("w_step", V(2, 0), 0.2, {3, 3}, 0);
    problem.AddMeeting("m", 0, 1, {3, 5}, 0.4);
    problem.AddBounds("b", V(-1, -4), V(9, 3));
    problem.AddSeparation("s", 0.8);
    AddReachSetConstraint(&problem, "r", 0, 0, 8,
                          {{"vault", ConvexZone::Box(V(3, 4), V(4, 5))}});
    q = problem.StraightLine();
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 0.6);
    for (int a = 0; a < q.num_agents(); ++a) {
      for (int j = 1; j < q.horizon(); ++j) {
        for (int i = 0; i < 2; ++i) q.at(a, j)[i] += noise(rng);
      }
    }
    for (int c = 0; c < problem.num_constraints(); ++c) {
      problem.mutable_constraint(c).UpdateTerms(q);
    }
  }
};

TEST(ConstraintChecks, EveryBuiltinPasses) {
  const Field field;
  for (int c = 0; c < field.problem.num_constraints(); ++c) {
    const Constraint& constraint = field.problem.constraint(c);
    SCOPED_TRACE(constraint.name());
    ASSERT_GT(constraint.num_terms(), 0);
    const CheckResult jacobian = CheckJacobian(constraint, field.q);
    EXPECT_TRUE(jacobian.passed) << jacobian;
    EXPECT_GT(jacobian.checked, 0) << jacobian;
    const CheckResult projection = CheckProjection(constraint, field.q);
    EXPECT_TRUE(projection.passed) << projection;
  }
}

// d = the position of agent 0 at step 1, Z = the unit disc; the mutants
// break one part each.
class Disc : public Constraint {
 public:
  enum class Mutant { kNone, kJacobian, kNotIdempotent };
  explicit Disc(Mutant mutant) : Constraint("disc", 2), mutant_(mutant) {
    const std::array<PositionRef, 1> stencil = {PositionRef{0, 1}};
    AddTerm(stencil, 2);
  }
  std::string type() const override { return "disc"; }
  void EvaluateTerm(int, const double* x, double* d,
                    double* jacobian) const override {
    d[0] = x[0];
    d[1] = x[1];
    if (jacobian == nullptr) return;
    jacobian[0] = mutant_ == Mutant::kJacobian ? 1.01 : 1.0;
    jacobian[1] = 0.0;
    jacobian[2] = 0.0;
    jacobian[3] = 1.0;
  }
  void Project(const double* v, double* z) const override {
    const double norm = std::hypot(v[0], v[1]);
    double scale = norm > 1.0 ? 1.0 / norm : 1.0;
    // Moves only halfway to the disc: the result is not in Z.
    if (mutant_ == Mutant::kNotIdempotent) scale = 0.5 * (1.0 + scale);
    z[0] = scale * v[0];
    z[1] = scale * v[1];
  }

 private:
  Mutant mutant_;
};

// d = the x coordinate of agent 0 at step 1, Z = (-inf, 0] u [2, inf).
// The mutant always moves to the left member, which is idempotent but not
// the nearest point for d in (1, 2).
class Gap : public Constraint {
 public:
  explicit Gap(bool left_only) : Constraint("gap", 2), left_only_(left_only) {
    const std::array<PositionRef, 1> stencil = {PositionRef{0, 1}};
    AddTerm(stencil, 1);
  }
  std::string type() const override { return "gap"; }
  void EvaluateTerm(int, const double* x, double* d,
                    double* jacobian) const override {
    d[0] = x[0];
    if (jacobian != nullptr) jacobian[0] = 1.0, jacobian[1] = 0.0;
  }
  void Project(const double* v, double* z) const override {
    const bool inside = v[0] <= 0.0 || v[0] >= 2.0;
    z[0] = inside ? v[0] : (left_only_ || v[0] < 1.0 ? 0.0 : 2.0);
  }

 private:
  bool left_only_;
};

Trajectory OneAgent() {
  Trajectory q(1, 2, 2);
  q.at(0, 1)[0] = 1.5;
  q.at(0, 1)[1] = -0.5;
  return q;
}

TEST(ConstraintChecks, CorrectUserConstraintsPass) {
  const Disc disc(Disc::Mutant::kNone);
  EXPECT_TRUE(CheckJacobian(disc, OneAgent()).passed);
  EXPECT_TRUE(CheckProjection(disc, OneAgent()).passed);
  EXPECT_TRUE(CheckProjection(Gap(false), OneAgent()).passed);
}

TEST(ConstraintChecks, WrongJacobianFails) {
  const CheckResult r =
      CheckJacobian(Disc(Disc::Mutant::kJacobian), OneAgent());
  EXPECT_FALSE(r.passed);
  EXPECT_FALSE(r.failure.empty());
}

TEST(ConstraintChecks, ProjectionNotIdempotentFails) {
  EXPECT_FALSE(
      CheckProjection(Disc(Disc::Mutant::kNotIdempotent), OneAgent()).passed);
}

TEST(ConstraintChecks, ProjectionNotNearestFails) {
  EXPECT_FALSE(CheckProjection(Gap(true), OneAgent()).passed);
}

TEST(ConstraintChecks, ShapeMismatchThrows) {
  const Disc disc(Disc::Mutant::kNone);
  EXPECT_THROW(CheckJacobian(disc, Trajectory(1, 2, 3)), std::invalid_argument);
  EXPECT_THROW(CheckProjection(disc, Trajectory(1, 0, 2)),
               std::invalid_argument);
}

}  // namespace
}  // namespace vigil
