// AddCurvature: symmetric PSD blocks equal to the PSD projection of the
// finite-difference Hessian block of each position.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "information_reference.h"
#include "vigil/information_objective.h"

namespace vigil {
namespace {

// d2 cost / dx2 for one position x, by central differences of the gradient.
Eigen::MatrixXd FiniteDifferenceBlock(const InformationObjective& objective,
                                      const Trajectory& q, int agent,
                                      int step) {
  const int dim = q.dimension();
  const size_t offset = q.Offset(agent, step);
  const double h = 1e-5;
  Eigen::MatrixXd block(dim, dim);
  Trajectory probe = q;
  for (int c = 0; c < dim; ++c) {
    std::vector<double> gp(q.data().size(), 0.0), gm(gp.size(), 0.0);
    probe.data()[offset + c] = q.data()[offset + c] + h;
    objective.Evaluate(probe, gp.data());
    probe.data()[offset + c] = q.data()[offset + c] - h;
    objective.Evaluate(probe, gm.data());
    probe.data()[offset + c] = q.data()[offset + c];
    for (int r = 0; r < dim; ++r) {
      block(r, c) = (gp[offset + r] - gm[offset + r]) / (2.0 * h);
    }
  }
  return 0.5 * (block + block.transpose());
}

Eigen::MatrixXd ProjectPsd(const Eigen::MatrixXd& m) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(m);
  return eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).asDiagonal() *
         eig.eigenvectors().transpose();
}

TEST(InformationCurvature, BlocksArePsdProjectionOfTrueBlocks) {
  std::mt19937 rng(31);
  int psd_blocks = 0, indefinite_blocks = 0;
  for (Fusion fusion : {Fusion::kJoint, Fusion::kPerAgent}) {
    for (bool range : {false, true}) {
      for (int dim : {2, 3}) {
        for (int trial = 0; trial < 3; ++trial) {
          testing::Instance inst =
              testing::RandomInstance(rng, dim, fusion, range);
          InformationObjective objective(inst.options);
          const Trajectory& q = inst.q;
          std::vector<double> blocks(q.data().size() * dim, 0.0);
          objective.AddCurvature(q, blocks.data());
          for (int a = 0; a < q.num_agents(); ++a) {
            for (int t = 0; t <= q.horizon(); ++t) {
              const Eigen::Map<const Eigen::MatrixXd> shipped(
                  blocks.data() + q.Offset(a, t) * dim, dim, dim);
              EXPECT_EQ(shipped, shipped.transpose());
              Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(shipped);
              const double scale = std::max(1e-12, shipped.norm());
              EXPECT_GE(eig.eigenvalues().minCoeff(), -1e-12 * scale);

              const Eigen::MatrixXd fd =
                  FiniteDifferenceBlock(objective, q, a, t);
              const double fd_min =
                  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(fd)
                      .eigenvalues()
                      .minCoeff();
              if (fd_min > 1e-6 * fd.norm()) ++psd_blocks;
              if (fd_min < -1e-6 * fd.norm()) ++indefinite_blocks;
              EXPECT_LE((shipped - ProjectPsd(fd)).norm(),
                        1e-6 * std::max(1e-3, fd.norm()))
                  << "agent " << a << " step " << t << "\nshipped\n"
                  << shipped << "\nfd\n"
                  << fd;
            }
          }
        }
      }
    }
  }
  // Both branches of the projection were exercised.
  EXPECT_GT(psd_blocks, 10);
  EXPECT_GT(indefinite_blocks, 10);
}

TEST(InformationCurvature, AddsToExistingBlocks) {
  std::mt19937 rng(3);
  testing::Instance inst =
      testing::RandomInstance(rng, 2, Fusion::kJoint, true);
  InformationObjective objective(inst.options);
  const auto size = static_cast<Eigen::Index>(inst.q.data().size() * 2);
  Eigen::VectorXd b0 = Eigen::VectorXd::Zero(size);
  Eigen::VectorXd b1 = Eigen::VectorXd::Constant(size, 2.0);
  objective.AddCurvature(inst.q, b0.data());
  objective.AddCurvature(inst.q, b1.data());
  for (Eigen::Index i = 0; i < size; ++i) EXPECT_DOUBLE_EQ(b1[i], b0[i] + 2.0);
}

}  // namespace
}  // namespace vigil
