// ReachSetConstraint: values, Jacobian against central differences,
// projection, argument checks, and the verifier's measure.
#include "vigil/reach_set_constraint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "audit/random_zones.h"
#include "constraints/constraint_test_util.h"
#include "vigil/verifier.h"

namespace vigil {
namespace {

using testing::RandomBoundedZone;
using testing::RandomPoint;

Eigen::VectorXd V(double x, double y) { return Eigen::Vector2d(x, y); }

ProtectedZone Box2(const std::string& name, Eigen::Vector2d min,
                   Eigen::Vector2d max) {
  return {name, ConvexZone::Box(min, max)};
}

std::vector<double> Packed(const Eigen::VectorXd& p1,
                           const Eigen::VectorXd& p2) {
  std::vector<double> x(p1.data(), p1.data() + p1.size());
  x.insert(x.end(), p2.data(), p2.data() + p2.size());
  return x;
}

TEST(ReachSetConstraintTest, ValueIsTheDetourThroughTheGrownZone) {
  const ProtectedZone vault = Box2("vault", {4, -3}, {6, -2});
  const ReachSetConstraint c("reach/a", 2, 0, 2, 8, 1.5, {vault}, 0.5);
  EXPECT_EQ(c.type(), "reach");
  ASSERT_EQ(c.num_terms(), 1);
  EXPECT_EQ(c.term_rows(0), 1);
  EXPECT_EQ(c.term_stencil(0)[0], (PositionRef{0, 2}));
  EXPECT_EQ(c.term_stencil(0)[1], (PositionRef{0, 8}));
  EXPECT_DOUBLE_EQ(c.budget(), 9.0);
  // Grown by 0.5 the top edge is y = -1.5: detour 2 sqrt(9 + 1.5^2).
  const std::vector<double> d =
      testing::TermValue(c, 0, Packed(V(2, 0), V(8, 0)));
  EXPECT_NEAR(d[0], 2.0 * std::sqrt(9.0 + 2.25), 1e-12);
}

void CheckJacobians(int dim, unsigned seed) {
  std::mt19937 rng(seed);
  int checked = 0, skipped = 0, through = 0;
  double worst = 0.0;
  for (int c = 0; c < 300; ++c) {
    const Eigen::VectorXd centre = RandomPoint(rng, dim, -1.0, 1.0);
    const ProtectedZone zone{"z", RandomBoundedZone(rng, dim, centre)};
    const double margin = c % 3 == 0 ? 0.3 : 0.0;
    const ReachSetConstraint constraint("reach", dim, 0, 0, 5, 1.0, {zone},
                                        margin);
    std::vector<double> x = testing::RandomVector(rng, 2 * dim, -6.0, 6.0);
    if (c % 5 == 0) {  // p1 == p2: the open-ball-like case
      for (int i = 0; i < dim; ++i) x[dim + i] = x[i];
    }
    // p1 == p2 inside the zone: D = |p1 - p2| = 0, the cone's apex, a kink
    // (the constraint returns a subgradient there).
    if (c % 5 == 0 && testing::TermValue(constraint, 0, x)[0] == 0.0) {
      ++skipped;
      continue;
    }
    const testing::JacobianComparison cmp =
        testing::CompareJacobian(constraint, 0, x);
    if (!cmp.smooth) {
      ++skipped;
      continue;
    }
    ++checked;
    worst = std::max(worst, cmp.max_error);
    const ZoneDetour detour = ShortestDetourThrough(
        zone.zone.Inflated(margin), Eigen::Map<Eigen::VectorXd>(x.data(), dim),
        Eigen::Map<Eigen::VectorXd>(x.data() + dim, dim));
    const double straight = (Eigen::Map<Eigen::VectorXd>(x.data(), dim) -
                             Eigen::Map<Eigen::VectorXd>(x.data() + dim, dim))
                                .norm();
    if (detour.length <= straight + 1e-12) ++through;
  }
  EXPECT_LE(worst, 1e-6);
  EXPECT_GE(checked, 250) << "skipped " << skipped;
  EXPECT_GE(through, 5);  // segment-through-zone cases are exercised
  std::printf(
      "dim %d: %d checked (%d through the zone), %d skipped, worst "
      "%.2g\n",
      dim, checked, through, skipped, worst);
}

TEST(ReachSetConstraintTest, JacobianMatchesCentralDifferences2d) {
  CheckJacobians(2, 31);
}
TEST(ReachSetConstraintTest, JacobianMatchesCentralDifferences3d) {
  CheckJacobians(3, 32);
}

TEST(ReachSetConstraintTest, ProjectionOntoHalfLine) {
  const ReachSetConstraint c("reach", 2, 0, 1, 4, 2.0,
                             {Box2("z", {0, 0}, {1, 1})});
  const double budget = c.budget();  // 6
  std::mt19937 rng(33);
  std::uniform_real_distribution<double> u(-10.0, 20.0);
  for (int i = 0; i < 200; ++i) {
    const double v = u(rng);
    double z = 0.0, zz = 0.0;
    c.ProjectTerm(0, &v, &z);
    EXPECT_GE(z, budget);  // in the set
    c.ProjectTerm(0, &z, &zz);
    EXPECT_EQ(zz, z);  // idempotent
    // Nearest: no point of a fine grid of [budget, budget + 40] is closer.
    double best = INFINITY;
    for (int k = 0; k <= 40000; ++k) {
      best = std::min(best, std::abs(budget + k * 1e-3 - v));
    }
    EXPECT_LE(std::abs(z - v), best + 1e-12);
  }
  // Project() over all rows equals the per-term projection.
  double v = 1.0, z = 0.0;
  c.Project(&v, &z);
  EXPECT_EQ(z, budget);
}

TEST(ReachSetConstraintTest, RejectsBadArguments) {
  const ProtectedZone z = Box2("z", {0, 0}, {1, 1});
  EXPECT_THROW(ReachSetConstraint("r", 2, 0, 3, 3, 1.0, {z}),
               std::invalid_argument);
  EXPECT_THROW(ReachSetConstraint("r", 2, 0, -1, 3, 1.0, {z}),
               std::invalid_argument);
  EXPECT_THROW(ReachSetConstraint("r", 2, 0, 0, 3, 0.0, {z}),
               std::invalid_argument);
  EXPECT_THROW(ReachSetConstraint("r", 2, 0, 0, 3, 1.0, {z}, -0.1),
               std::invalid_argument);
  EXPECT_THROW(ReachSetConstraint("r", 2, 0, 0, 3, 1.0, {z}, NAN),
               std::invalid_argument);
  const ProtectedZone cube{
      "c", ConvexZone::Box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones())};
  EXPECT_THROW(ReachSetConstraint("r", 2, 0, 0, 3, 1.0, {cube}), ProblemError);
  // An empty zone cannot be reached: no term.
  const ProtectedZone empty{
      "e", ConvexZone::Halfspaces({V(1, 0), V(-1, 0)}, {0.0, -1.0})};
  EXPECT_EQ(ReachSetConstraint("r", 2, 0, 0, 3, 1.0, {z, empty}).num_terms(),
            1);

  Problem problem(2, 5, 1.0);
  Agent agent;
  agent.name = "a";
  agent.start = V(0, 0);
  problem.AddAgent(agent);
  EXPECT_THROW(AddReachSetConstraint(&problem, "r", 1, 0, 3, {z}),
               ProblemError);
  EXPECT_THROW(AddReachSetConstraint(&problem, "r", 0, 0, 6, {z}),
               ProblemError);
  EXPECT_EQ(AddReachSetConstraint(&problem, "r", 0, 1, 3, {z}).budget(), 2.0);
}

TEST(ReachSetConstraintTest, VerifierMeasuresTheShortfall) {
  Problem problem(2, 10, 1.5);
  Agent agent;
  agent.name = "a";
  agent.start = V(0, 0);
  problem.AddAgent(agent);
  const std::vector<ProtectedZone> zones = {Box2("near", {4, -3}, {6, -2}),
                                            Box2("far", {4, -30}, {6, -20})};
  AddReachSetConstraint(&problem, "reach/a", 0, 2, 8, zones);
  Trajectory q = problem.NewTrajectory();
  for (int j = 0; j <= 10; ++j) q.position(0, j) = V(j, 0);
  const VerificationReport report = Verify(problem, q);
  const ConstraintViolation* row = nullptr;
  for (const ConstraintViolation& r : report.constraints) {
    if (r.name == "reach/a") row = &r;
  }
  ASSERT_NE(row, nullptr);
  EXPECT_EQ(row->type, "reach");
  EXPECT_NEAR(row->violation, 9.0 - 2.0 * std::sqrt(13.0), 1e-12);
  EXPECT_EQ(row->agent, 0);
  EXPECT_EQ(row->step, 2);
  EXPECT_NE(row->detail.find("'near'"), std::string::npos) << row->detail;
  // Far enough from the zone: satisfied.
  for (int j = 0; j <= 10; ++j) q.position(0, j) = V(j, 20);
  const VerificationReport clear = Verify(problem, q);
  for (const ConstraintViolation& r : clear.constraints) {
    if (r.name == "reach/a") {
      EXPECT_EQ(r.violation, 0.0) << r.detail;
    }
  }
  // Non-finite positions read as infinitely violated.
  q.position(0, 8)[1] = NAN;
  for (const ConstraintViolation& r : Verify(problem, q).constraints) {
    if (r.name == "reach/a") {
      EXPECT_EQ(r.violation, INFINITY);
    }
  }
}

}  // namespace
}  // namespace vigil
