// Builds against the installed package: a two-step problem, checked by the
// verifier.  Prints "consumer: ok" on success.
#include <vigil/vigil.h>

#include <cstdio>

int main() {
  vigil::Problem problem(2, 4, 1.0);
  problem.AddAgent({"r1", Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 0), {}});
  vigil::Trajectory q = problem.StraightLine();
  vigil::VerificationReport report = vigil::Verify(problem, q);
  if (!report.Feasible(1e-9)) return 1;
  std::printf("consumer: ok (vigil %s)\n", vigil::Version());
  return 0;
}
