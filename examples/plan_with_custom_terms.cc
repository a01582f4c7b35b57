// A complete Vigil program: three agents map a 10 m x 10 m area around a
// forbidden zone, two of them must meet, one agent must keep to the left of
// a line (a custom constraint), and short paths are preferred (a custom
// objective term).  The result is checked by the independent verifier.
#include <vigil/vigil.h>

#include <array>
#include <iostream>
#include <memory>

namespace {

// Custom constraint: x-coordinate of one position at most x_max.
// D(q) = x, Z = {d <= x_max}.
struct KeepLeftOf {
  double x_max;
  template <typename T>
  void operator()(const T* p, T* d) const {
    d[0] = p[0];
  }
  void Project(const double* v, double* z) const {
    z[0] = v[0] < x_max ? v[0] : x_max;
  }
};

// Custom objective residual: the step q_{j+1} - q_j, so the cost is half the
// sum of squared step lengths (a preference for short, smooth paths).
struct StepLength {
  template <typename T>
  void operator()(const T* x, T* r) const {
    r[0] = x[2] - x[0];
    r[1] = x[3] - x[1];
  }
};

}  // namespace

int main() {
  constexpr int kHorizon = 40;
  vigil::Problem problem(/*dimension=*/2, kHorizon, /*max_step=*/0.5);
  problem.AddAgent({"r1", Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 10), {}});
  problem.AddAgent({"r2", Eigen::Vector2d(10, 0), Eigen::Vector2d(4, 5), {}});
  problem.AddAgent({"r3", Eigen::Vector2d(5, 0), Eigen::Vector2d(5, 10), {}});
  problem.AddBounds("map", Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 10));
  problem.AddZone("zone1", vigil::ConvexZone::Box(Eigen::Vector2d(6, -1),
                                                  Eigen::Vector2d(8, 4)));
  problem.AddMeeting("m12", 0, 1, {22, 28}, 0.1);

  // Agent r3 keeps to x <= 7 at every free step.
  auto keep_left = std::make_unique<
      vigil::AutoDiffConstraint<KeepLeftOf, 2, /*stencil=*/1, /*rows=*/1>>(
      "r3-left-of-7", "half-plane", KeepLeftOf{7.0});
  for (int j = 1; j < kHorizon; ++j) keep_left->AddTerm({{{2, j}}});
  problem.AddConstraint(std::move(keep_left));

  // Information objective of the paper (per-agent filters, as the authors').
  vigil::InformationOptions map;
  map.grid =
      vigil::MapGrid{Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 10), 1.0};
  map.fusion = vigil::Fusion::kPerAgent;
  problem.AddObjectiveTerm(std::make_unique<vigil::InformationObjective>(map));

  // A small weight on path length.
  auto smooth = std::make_unique<
      vigil::AutoDiffObjectiveTerm<StepLength, 2, /*stencil=*/2, /*rows=*/2>>(
      "step-length", StepLength{}, /*weight=*/0.01);
  for (int a = 0; a < problem.num_agents(); ++a) {
    for (int j = 0; j < kHorizon; ++j)
      smooth->AddStencil({{{a, j}, {a, j + 1}}});
  }
  problem.AddObjectiveTerm(std::move(smooth));

  vigil::SolverOptions options;
  // Measured: this problem needs about 740 ADMM iterations with the
  // default options (strict convergence), more than the default limit of
  // 500.
  options.max_iterations = 3000;
  if (std::string error = options.Validate(); !error.empty()) {
    std::cerr << error << "\n";
    return 2;
  }
  vigil::Trajectory q = problem.StraightLine();
  vigil::SolverSummary summary;
  vigil::Solve(options, &problem, &q, &summary);
  std::cout << summary.FullReport() << "\n";

  const vigil::VerificationReport report = vigil::Verify(problem, q);
  std::cout << report.Table(options.feasibility_tolerance);
  const auto stats = problem.information()->Statistics(q);
  std::cout << "information min " << stats.min << ", max " << stats.max << "\n";
  const bool feasible = report.Feasible(options.feasibility_tolerance);
  std::cout << "feasible: " << (feasible ? "yes" : "no") << "\n";
  return feasible ? 0 : 1;
}
