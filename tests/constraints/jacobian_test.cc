// Every built-in constraint's Jacobian against central finite differences,
// in 2-D and 3-D, on random inputs (points near kinks are skipped and
// counted).
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>

#include "constraint_test_util.h"
#include "vigil/constraints.h"
#include "vigil/trajectory.h"

namespace vigil {
namespace {

using testing::CompareJacobian;
using testing::RandomVector;
using testing::StencilInputs;

// Checks `samples` random inputs in [lo, hi]; at least 80% must be smooth.
void ExpectJacobiansMatch(const StencilFunction& f, double lo, double hi,
                          int samples = 400) {
  ASSERT_GT(f.num_terms(), 0);
  std::mt19937 rng(12345);
  int smooth = 0;
  for (int k = 0; k < samples; ++k) {
    const int t = k % f.num_terms();
    const std::vector<double> x =
        RandomVector(rng, StencilInputs(f, t), lo, hi);
    const testing::JacobianComparison c = CompareJacobian(f, t, x);
    if (!c.smooth) continue;
    ++smooth;
    EXPECT_LT(c.max_error, 1e-6) << "term " << t << " sample " << k;
  }
  EXPECT_GE(smooth, samples * 8 / 10);
}

ConvexZone TestZone(int dim) {
  if (dim == 2) {
    return ConvexZone::Polygon(
        {{1.0, 0.2}, {-0.3, 1.1}, {-1.2, 0.1}, {-0.4, -1.0}, {0.8, -0.9}});
  }
  // A tetrahedron-like zone with one extra slanted face.
  return ConvexZone::Halfspaces(
      {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(-1, 0, 0),
       Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 0, -1),
       Eigen::Vector3d(1, -2, 0.5)},
      {1.5, 1.0, 1.0, 1.0, 2.0});
}

class JacobianTest : public ::testing::TestWithParam<int> {
 protected:
  int dim() const { return GetParam(); }
};

TEST_P(JacobianTest, TravelBound) {
  TravelBoundConstraint c("travel", dim(), 0, 4, 1.0);
  ExpectJacobiansMatch(c, -2.0, 2.0, 40);
}

TEST_P(JacobianTest, ZoneSegments) {
  ZoneConstraint c("zone", TestZone(dim()), 2, 3,
                   {0.1, true, ZoneOptions::kAllTerms});
  ExpectJacobiansMatch(c, -2.0, 2.0, 2000);
}

TEST_P(JacobianTest, ZonePositions) {
  ZoneConstraint c("zone", TestZone(dim()), 2, 3,
                   {0.1, false, ZoneOptions::kAllTerms});
  ExpectJacobiansMatch(c, -2.0, 2.0);
}

TEST_P(JacobianTest, WaypointSegments) {
  WaypointConstraint c("wp", Eigen::VectorXd::Constant(dim(), 0.3), 0.5, {1, 4},
                       {0, 2});
  ExpectJacobiansMatch(c, -2.0, 2.0);
}

TEST_P(JacobianTest, WaypointPosition) {
  WaypointConstraint c("wp", Eigen::VectorXd::Constant(dim(), -0.2), 0.5,
                       {2, 2}, {1});
  ExpectJacobiansMatch(c, -2.0, 2.0);
}

TEST_P(JacobianTest, Meeting) {
  MeetingConstraint c("meet", dim(), 0, 1, {1, 3}, 0.5);
  ExpectJacobiansMatch(c, -2.0, 2.0, 40);
}

TEST_P(JacobianTest, Bounds) {
  BoundsConstraint c("bounds", Eigen::VectorXd::Constant(dim(), -1.0),
                     Eigen::VectorXd::Constant(dim(), 1.0), 2, 2);
  ExpectJacobiansMatch(c, -2.0, 2.0, 40);
}

TEST_P(JacobianTest, Separation) {
  SeparationConstraint c("sep", dim(), 0.5, 3, 4, {1.0, 1.0, 1.0});
  // All agents at the origin: every (pair, segment) is within reach.
  ASSERT_TRUE(c.UpdateTerms(Trajectory(3, 4, dim())));
  ExpectJacobiansMatch(c, -2.0, 2.0);
}

// At distance 0 the distance has no gradient; the Jacobian must stay
// finite (a subgradient), never NaN.
TEST_P(JacobianTest, DistancesAtZeroHaveFiniteJacobians) {
  WaypointConstraint position("wp", Eigen::VectorXd::Zero(dim()), 0.5, {1, 1},
                              {0});
  WaypointConstraint segment("wp2", Eigen::VectorXd::Zero(dim()), 0.5, {1, 2},
                             {0});
  SeparationConstraint separation("sep", dim(), 0.5, 2, 2, {1.0, 1.0});
  ASSERT_TRUE(separation.UpdateTerms(Trajectory(2, 2, dim())));
  for (const StencilFunction* f :
       {static_cast<const StencilFunction*>(&position),
        static_cast<const StencilFunction*>(&segment),
        static_cast<const StencilFunction*>(&separation)}) {
    const std::vector<double> x(StencilInputs(*f, 0), 0.0);
    std::vector<double> d(1), jacobian(x.size());
    f->EvaluateTerm(0, x.data(), d.data(), jacobian.data());
    EXPECT_EQ(d[0], 0.0);
    for (double v : jacobian) EXPECT_TRUE(std::isfinite(v));
  }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, JacobianTest, ::testing::Values(2, 3),
                         [](const auto& info) {
                           return std::to_string(info.param) + "d";
                         });

}  // namespace
}  // namespace vigil
