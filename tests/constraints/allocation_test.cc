// EvaluateTerm and Project allocate nothing, and EvaluateTerm may run on
// several threads at once.  Heap allocations are counted by
// tests/support/heap_counter.cc.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>
#include <random>
#include <thread>
#include <vector>

#include "constraint_test_util.h"
#include "support/heap_counter.h"
#include "vigil/constraints.h"
#include "vigil/trajectory.h"

using vigil::test_support::allocations;
using vigil::test_support::counting;

namespace vigil {
namespace {

// One of each built-in constraint, with terms, in dimension dim.
std::vector<std::unique_ptr<Constraint>> OneOfEach(int dim) {
  std::vector<std::unique_ptr<Constraint>> out;
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(dim, -1.0);
  const Eigen::VectorXd hi = Eigen::VectorXd::Constant(dim, 1.0);
  out.push_back(std::make_unique<TravelBoundConstraint>("t", dim, 0, 3, 1.0));
  out.push_back(std::make_unique<ZoneConstraint>(
      "z", ConvexZone::Box(lo, hi), 2, 3,
      ZoneOptions{0.1, true, ZoneOptions::kAllTerms}));
  out.push_back(std::make_unique<ZoneConstraint>(
      "zp", ConvexZone::Box(lo, hi), 2, 3,
      ZoneOptions{0.1, false, ZoneOptions::kAllTerms}));
  out.push_back(std::make_unique<WaypointConstraint>(
      "w", Eigen::VectorXd::Zero(dim), 0.5, StepWindow{0, 3},
      std::vector<int>{0, 1}));
  out.push_back(std::make_unique<WaypointConstraint>(
      "wp", Eigen::VectorXd::Zero(dim), 0.5, StepWindow{2, 2},
      std::vector<int>{0, 1}));
  out.push_back(std::make_unique<MeetingConstraint>("m", dim, 0, 1,
                                                    StepWindow{1, 3}, 0.5));
  out.push_back(std::make_unique<BoundsConstraint>("b", lo, hi, 2, 3));
  auto separation = std::make_unique<SeparationConstraint>(
      "s", dim, 0.5, 2, 3, std::vector<double>{1.0, 1.0});
  separation->UpdateTerms(Trajectory(2, 3, dim));
  out.push_back(std::move(separation));
  return out;
}

class AllocationTest : public ::testing::TestWithParam<int> {};

TEST_P(AllocationTest, EvaluateAndProjectDoNotAllocate) {
  const int dim = GetParam();
  for (const auto& c : OneOfEach(dim)) {
    ASSERT_GT(c->num_terms(), 0) << c->name();
    std::mt19937 rng(1);
    std::vector<double> x(4 * dim), d(3), jacobian(3 * 4 * dim);
    std::vector<double> values(c->num_rows()), projected(c->num_rows());
    for (double& v : x) v = std::uniform_real_distribution<double>(-2, 2)(rng);
    for (double& v : values)
      v = std::uniform_real_distribution<double>(0, 2)(rng);
    allocations = 0;
    counting = true;
    for (int t = 0; t < c->num_terms(); ++t) {
      c->EvaluateTerm(t, x.data(), d.data(), jacobian.data());
      c->EvaluateTerm(t, x.data(), d.data(), nullptr);
    }
    c->Project(values.data(), projected.data());
    c->Project(values.data(), values.data());
    counting = false;
    EXPECT_EQ(allocations, 0) << c->name();
  }
}

TEST_P(AllocationTest, RepeatedBroadPhaseDoesNotAllocate) {
  const int dim = GetParam();
  Trajectory q(30, 5, dim);
  std::mt19937 rng(2);
  for (double& v : q.data())
    v = std::uniform_real_distribution<double>(0, 3)(rng);
  SeparationConstraint c("s", dim, 0.3, 30, 5, std::vector<double>(30, 0.2));
  ASSERT_TRUE(c.UpdateTerms(q));
  allocations = 0;
  counting = true;
  const bool added = c.UpdateTerms(q);
  counting = false;
  EXPECT_FALSE(added);
  EXPECT_EQ(allocations, 0);
}

TEST_P(AllocationTest, ConcurrentEvaluationMatchesSerial) {
  const int dim = GetParam();
  for (const auto& c : OneOfEach(dim)) {
    const int inputs = 4 * dim, stride = 3 + 3 * inputs;
    std::mt19937 rng(3);
    std::vector<double> x(static_cast<size_t>(c->num_terms()) * inputs);
    for (double& v : x) v = std::uniform_real_distribution<double>(-2, 2)(rng);
    auto evaluate_all = [&](std::vector<double>* out) {
      out->assign(static_cast<size_t>(c->num_terms()) * stride, 0.0);
      for (int repeat = 0; repeat < 50; ++repeat) {
        for (int t = 0; t < c->num_terms(); ++t) {
          double* o = out->data() + static_cast<size_t>(t) * stride;
          c->EvaluateTerm(t, x.data() + static_cast<size_t>(t) * inputs, o,
                          o + 3);
        }
      }
    };
    std::vector<double> serial, parallel_a, parallel_b;
    evaluate_all(&serial);
    std::thread a(evaluate_all, &parallel_a), b(evaluate_all, &parallel_b);
    a.join();
    b.join();
    EXPECT_EQ(parallel_a, serial) << c->name();
    EXPECT_EQ(parallel_b, serial) << c->name();
  }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, AllocationTest, ::testing::Values(2, 3),
                         [](const auto& info) {
                           return std::to_string(info.param) + "d";
                         });

}  // namespace
}  // namespace vigil
