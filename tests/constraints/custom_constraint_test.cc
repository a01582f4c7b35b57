// The documented user-defined constraint (speed_limit.h): Jacobian against
// finite differences, projection, and use through Problem.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <memory>
#include <random>
#include <string>

#include "constraint_test_util.h"
#include "speed_limit.h"
#include "vigil/problem.h"

namespace vigil {
namespace {

TEST(CustomConstraintTest, JacobianMatchesFiniteDifferences) {
  SpeedLimitConstraint c("slow", "speed", SpeedLimit{0.5});
  c.AddTerm({PositionRef{0, 1}, PositionRef{0, 2}});
  c.AddTerm({PositionRef{0, 2}, PositionRef{0, 3}});
  ASSERT_EQ(c.num_terms(), 2);
  std::mt19937 rng(17);
  for (int trial = 0; trial < 100; ++trial) {
    const std::vector<double> x = testing::RandomVector(rng, 4, -1, 1);
    const testing::JacobianComparison cmp =
        testing::CompareJacobian(c, trial % 2, x);
    EXPECT_TRUE(cmp.smooth);
    EXPECT_LT(cmp.max_error, 1e-6);
    double d = 0.0;
    c.EvaluateTerm(0, x.data(), &d, nullptr);
    EXPECT_NEAR(d, std::hypot(x[2] - x[0], x[3] - x[1]), 1e-6);
  }
}

TEST(CustomConstraintTest, ProjectionClampsEachTerm) {
  SpeedLimitConstraint c("slow", "speed", SpeedLimit{0.5});
  c.AddTerm({PositionRef{0, 1}, PositionRef{0, 2}});
  c.AddTerm({PositionRef{0, 2}, PositionRef{0, 3}});
  const std::vector<double> v = {0.9, 0.2};
  std::vector<double> z(2), zz(2);
  c.Project(v.data(), z.data());
  EXPECT_EQ(z, (std::vector<double>{0.5, 0.2}));
  c.Project(z.data(), zz.data());
  EXPECT_EQ(zz, z);
  // Nearest point of the set: no sampled point of {d <= 0.5}^2 is nearer.
  std::mt19937 rng(3);
  for (int k = 0; k < 1000; ++k) {
    const std::vector<double> y = testing::RandomVector(rng, 2, -1.0, 0.5);
    EXPECT_LE(testing::Distance(v, z), testing::Distance(v, y));
  }
}

TEST(CustomConstraintTest, AddsToAProblem) {
  Problem problem(2, 4, 1.0);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 0), {}});
  auto slow =
      std::make_unique<SpeedLimitConstraint>("slow", "speed", SpeedLimit{0.3});
  for (int j = 1; j <= 4; ++j)
    slow->AddTerm({PositionRef{0, j - 1}, PositionRef{0, j}});
  const Constraint& added = problem.AddConstraint(std::move(slow));
  EXPECT_EQ(added.type(), "speed");
  EXPECT_EQ(added.num_terms(), 4);
  EXPECT_EQ(problem.FindConstraint("slow"), &added);
}

// docs/custom-constraints.md shows speed_limit.h's code: keep them in step.
TEST(CustomConstraintTest, DocumentationShowsTheTestedCode) {
  auto read = [](const std::string& path) {
    std::ifstream in(std::string(VIGIL_SOURCE_DIR) + "/" + path);
    EXPECT_TRUE(in.good()) << path;
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string header = read("tests/constraints/speed_limit.h");
  const std::string doc = read("docs/custom-constraints.md");
  const size_t begin = header.find("// One term reads");
  const size_t end = header.find("#endif");
  ASSERT_NE(begin, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  const std::string code = header.substr(begin, end - begin - 1);
  EXPECT_NE(doc.find(code), std::string::npos);
}

}  // namespace
}  // namespace vigil
