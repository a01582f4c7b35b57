// Every built-in projection: the result lies in the set, projecting twice
// changes nothing, and no sampled point of the set is nearer than the result.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "constraint_test_util.h"
#include "vigil/constraints.h"
#include "vigil/trajectory.h"

namespace vigil {
namespace {

using testing::Distance;
using testing::RandomVector;

using Membership = std::function<bool(const std::vector<double>&)>;
using Sampler = std::function<std::vector<double>(std::mt19937&)>;

// Checks the projection of `trials` random vectors of c's rows.
void ExpectExactProjection(const Constraint& c, const Membership& in_set,
                           const Sampler& sample_set, double spread,
                           int trials = 200, int set_samples = 2000) {
  std::mt19937 rng(99);
  const int rows = c.num_rows();
  ASSERT_GT(rows, 0);
  for (int trial = 0; trial < trials; ++trial) {
    const std::vector<double> v = RandomVector(rng, rows, -spread, spread);
    std::vector<double> z(rows), zz(rows);
    c.Project(v.data(), z.data());
    ASSERT_TRUE(in_set(z)) << "trial " << trial;
    c.Project(z.data(), zz.data());
    EXPECT_LE(Distance(z, zz), 1e-14) << "not idempotent, trial " << trial;
    std::vector<double> in_place = v;
    c.Project(in_place.data(), in_place.data());
    EXPECT_EQ(in_place, z) << "in-place projection differs";
    const double best = Distance(v, z);
    for (int k = 0; k < set_samples; ++k) {
      const std::vector<double> y = sample_set(rng);
      ASSERT_TRUE(in_set(y));
      EXPECT_LE(best, Distance(v, y) + 1e-12) << "trial " << trial;
    }
  }
}

// Points of a ball of radius r in `dim` dimensions, biased to the boundary
// (where nearest points of outside vectors lie).
std::vector<double> SampleBall(std::mt19937& rng, int dim, double r) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> y(dim);
  double norm = 0.0;
  for (double& x : y) x = g(rng), norm += x * x;
  norm = std::sqrt(norm);
  const double scale = (u(rng) < 0.5 ? r : r * u(rng)) / norm;
  for (double& x : y) x *= scale;
  return y;
}

double Norm(const double* x, int dim) {
  double s = 0.0;
  for (int i = 0; i < dim; ++i) s += x[i] * x[i];
  return std::sqrt(s);
}

class ProjectionTest : public ::testing::TestWithParam<int> {
 protected:
  int dim() const { return GetParam(); }
};

TEST_P(ProjectionTest, TravelBoundIsBall) {
  const int dim = this->dim();
  TravelBoundConstraint c("travel", dim, 0, 3, 0.7);
  auto in_set = [&](const std::vector<double>& z) {
    for (int t = 0; t < 3; ++t) {
      if (Norm(z.data() + t * dim, dim) > 0.7 * (1 + 1e-12)) return false;
    }
    return true;
  };
  auto sample = [&](std::mt19937& rng) {
    std::vector<double> y;
    for (int t = 0; t < 3; ++t) {
      const std::vector<double> b = SampleBall(rng, dim, 0.7);
      y.insert(y.end(), b.begin(), b.end());
    }
    return y;
  };
  ExpectExactProjection(c, in_set, sample, 2.0);
}

TEST_P(ProjectionTest, BoundsIsBox) {
  const int dim = this->dim();
  const Eigen::VectorXd lo = Eigen::VectorXd::LinSpaced(dim, -1.0, -0.5);
  const Eigen::VectorXd hi = Eigen::VectorXd::LinSpaced(dim, 0.5, 1.5);
  BoundsConstraint c("bounds", lo, hi, 2, 1);
  auto in_set = [&](const std::vector<double>& z) {
    for (size_t r = 0; r < z.size(); ++r) {
      if (z[r] < lo[r % dim] || z[r] > hi[r % dim]) return false;
    }
    return true;
  };
  auto sample = [&](std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> y(c.num_rows());
    for (size_t r = 0; r < y.size(); ++r) {
      const double s = u(rng) < 0.3 ? std::round(u(rng)) : u(rng);
      y[r] = lo[r % dim] + s * (hi[r % dim] - lo[r % dim]);
    }
    return y;
  };
  ExpectExactProjection(c, in_set, sample, 3.0);
}

TEST_P(ProjectionTest, MeetingIsUnionOfBalls) {
  const int dim = this->dim();
  MeetingConstraint c("meet", dim, 0, 1, {2, 4}, 0.6);
  ASSERT_EQ(c.num_terms(), 3);
  auto in_set = [&](const std::vector<double>& z) {
    for (int t = 0; t < 3; ++t) {
      if (Norm(z.data() + t * dim, dim) <= 0.6 * (1 + 1e-12)) return true;
    }
    return false;
  };
  // Points of Z: one step's difference in its ball, the others anywhere.
  auto sample = [&](std::mt19937& rng) {
    std::vector<double> y = RandomVector(rng, c.num_rows(), -2.0, 2.0);
    const int t = static_cast<int>(rng() % 3);
    const std::vector<double> b = SampleBall(rng, dim, 0.6);
    std::copy(b.begin(), b.end(), y.begin() + t * dim);
    return y;
  };
  ExpectExactProjection(c, in_set, sample, 2.0);
}

TEST_P(ProjectionTest, SeparationIsHalfLine) {
  const int dim = this->dim();
  SeparationConstraint c("sep", dim, 0.8, 2, 3, {0.5, 0.5});
  ASSERT_TRUE(c.UpdateTerms(Trajectory(2, 3, dim)));
  auto in_set = [](const std::vector<double>& z) {
    for (double d : z) {
      if (d < 0.8) return false;
    }
    return true;
  };
  auto sample = [&](std::mt19937& rng) {
    std::vector<double> y = RandomVector(rng, c.num_rows(), 0.8, 3.0);
    y[rng() % y.size()] = 0.8;
    return y;
  };
  ExpectExactProjection(c, in_set, sample, 2.0);
}

TEST_P(ProjectionTest, ZoneIsHalfLine) {
  const int dim = this->dim();
  const ConvexZone zone = ConvexZone::Box(Eigen::VectorXd::Constant(dim, -1),
                                          Eigen::VectorXd::Constant(dim, 1));
  ZoneConstraint c("zone", zone, 2, 2, {0.25, true, ZoneOptions::kAllTerms});
  auto in_set = [](const std::vector<double>& z) {
    for (double d : z) {
      if (d > -0.25) return false;
    }
    return true;
  };
  auto sample = [&](std::mt19937& rng) {
    std::vector<double> y = RandomVector(rng, c.num_rows(), -3.0, -0.25);
    y[rng() % y.size()] = -0.25;
    return y;
  };
  ExpectExactProjection(c, in_set, sample, 2.0);
}

INSTANTIATE_TEST_SUITE_P(Dimensions, ProjectionTest, ::testing::Values(2, 3),
                         [](const auto& info) {
                           return std::to_string(info.param) + "d";
                         });

// Waypoint values are scalars whatever the dimension.
TEST(WaypointProjectionTest, IsUnionOfHalfSpaces) {
  WaypointConstraint c("wp", Eigen::Vector2d(0, 0), 0.5, {1, 5}, {0, 1});
  ASSERT_EQ(c.num_terms(), 8);
  auto in_set = [](const std::vector<double>& z) {
    for (double d : z) {
      if (d <= 0.5) return true;
    }
    return false;
  };
  auto sample = [&](std::mt19937& rng) {
    std::vector<double> y = RandomVector(rng, c.num_rows(), 0.0, 3.0);
    std::uniform_real_distribution<double> u(0.0, 0.5);
    y[rng() % y.size()] = rng() % 2 ? 0.5 : u(rng);
    return y;
  };
  ExpectExactProjection(c, in_set, sample, 3.0);
}

// Direct optimality argument: when no term is within the radius, the
// nearest point of the union moves exactly the smallest term to the radius.
TEST(WaypointProjectionTest, MovesOnlyTheClosestTerm) {
  WaypointConstraint c("wp", Eigen::Vector2d(0, 0), 0.5, {1, 4}, {0});
  const std::vector<double> v = {2.0, 0.9, 1.5};
  std::vector<double> z(3);
  c.Project(v.data(), z.data());
  EXPECT_EQ(z, (std::vector<double>{2.0, 0.5, 1.5}));
  const std::vector<double> inside = {2.0, 0.4, 1.5};
  c.Project(inside.data(), z.data());
  EXPECT_EQ(z, inside);
}

TEST(WaypointProjectionTest, SinglePositionWindow) {
  WaypointConstraint c("wp", Eigen::Vector3d(1, 2, 3), 0.5, {2, 2}, {0, 1, 2});
  ASSERT_EQ(c.num_terms(), 3);
  for (int t = 0; t < 3; ++t) {
    ASSERT_EQ(c.term_stencil(t).size(), 1u);
    EXPECT_EQ(c.term_stencil(t)[0], (PositionRef{t, 2}));
  }
  const std::vector<double> x = {1.0, 2.0, 4.0};
  double d = 0.0;
  c.EvaluateTerm(0, x.data(), &d, nullptr);
  EXPECT_DOUBLE_EQ(d, 1.0);
}

TEST(MeetingProjectionTest, MovesOnlyTheNearestStep) {
  MeetingConstraint c("meet", 2, 0, 1, {0, 1}, 1.0);
  const std::vector<double> v = {3.0, 4.0, 0.0, -2.0};
  std::vector<double> z(4);
  c.Project(v.data(), z.data());
  EXPECT_EQ(z[0], 3.0);
  EXPECT_EQ(z[1], 4.0);
  EXPECT_DOUBLE_EQ(z[2], 0.0);
  EXPECT_DOUBLE_EQ(z[3], -1.0);
}

}  // namespace
}  // namespace vigil
