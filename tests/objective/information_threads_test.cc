// Results are bit-identical for any number of threads.
#include <gtest/gtest.h>

#include <cstring>

#include "information_reference.h"
#include "vigil/information_objective.h"

namespace vigil {
namespace {

struct Outputs {
  double cost;
  std::vector<double> gradient, blocks, map;
};

Outputs RunAll(const InformationObjective& objective, const Trajectory& q,
               int threads) {
  EvaluateOptions eo;
  eo.num_threads = threads;
  Outputs out;
  const size_t size = q.data().size();
  out.gradient.assign(size, 0.0);
  out.blocks.assign(size * q.dimension(), 0.0);
  out.cost = objective.Evaluate(q, out.gradient.data(), eo);
  objective.AddCurvature(q, out.blocks.data(), eo);
  out.map = objective.FinalInformation(q, eo);
  return out;
}

bool SameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(InformationThreads, BitIdenticalForAnyThreadCount) {
  std::mt19937 rng(2024);
  for (Fusion fusion : {Fusion::kJoint, Fusion::kPerAgent}) {
    for (bool range : {false, true}) {
      for (int dim : {2, 3}) {
        testing::Instance inst =
            testing::RandomInstance(rng, dim, fusion, range);
        // Enough agents, steps and locations for every chunk to get work.
        inst.options.locations.clear();
        inst.options.grid = MapGrid{Eigen::VectorXd::Zero(dim),
                                    Eigen::VectorXd::Constant(dim, 6.0), 0.5};
        Trajectory q(5, 40, dim);
        std::uniform_real_distribution<double> u(0.0, 6.0);
        for (double& v : q.data()) v = u(rng);
        InformationObjective objective(inst.options);
        const Outputs one = RunAll(objective, q, 1);
        for (int threads : {2, 3}) {
          SCOPED_TRACE(::testing::Message()
                       << "threads " << threads << " dim " << dim << " range "
                       << range << " per-agent "
                       << (fusion == Fusion::kPerAgent));
          const Outputs many = RunAll(objective, q, threads);
          EXPECT_EQ(std::memcmp(&one.cost, &many.cost, sizeof(double)), 0);
          EXPECT_TRUE(SameBits(one.gradient, many.gradient));
          EXPECT_TRUE(SameBits(one.blocks, many.blocks));
          EXPECT_TRUE(SameBits(one.map, many.map));
        }
      }
    }
  }
}

}  // namespace
}  // namespace vigil
