// Writes seed plans for fuzz_plan: each scenario given is solved briefly
// (a plan with solver state and violations) and written as
// <out>/<scenario name>.plan.json; the straight-line start too, as a plan
// without solver state.  A scenario with an observation model is also
// solved with --secure's SecureSolve, so that the seeds carry the plan
// file's `audit` and `secure_meetings` sections.
// Usage: fuzz_seed_plans OUT_DIR SCENARIO...
#include <exception>
#include <filesystem>
#include <iostream>

#include "vigil/plan.h"
#include "vigil/scenario.h"
#include "vigil/secure_solve.h"

namespace {

void WriteSecurePlan(const char* path, const std::filesystem::path& out) {
  vigil::Scenario s = vigil::LoadScenario(path);
  vigil::Trajectory q = s.problem.StraightLine();
  vigil::SecureSolveOptions secure;
  secure.budget = 2;
  vigil::SecureSolveSummary result;
  vigil::SolverState state;
  vigil::SecureSolve(s.solver, *s.observation, s.protected_zones, secure,
                     &s.problem, &q, &result, &state);
  vigil::Plan plan =
      vigil::MakePlan(s.name, s.dt, s.problem, q, &result.solver, &state);
  plan.audit = result.audit;
  plan.secure_meetings = result.meetings;
  vigil::WritePlan(plan, out / (s.name + ".secure.plan.json"));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: fuzz_seed_plans OUT_DIR SCENARIO...\n";
    return 64;
  }
  const std::filesystem::path out = argv[1];
  for (int i = 2; i < argc; ++i) {
    try {
      vigil::Scenario s = vigil::LoadScenario(argv[i]);
      if (s.observation) WriteSecurePlan(argv[i], out);
      vigil::Trajectory q = s.problem.StraightLine();
      vigil::WritePlan(
          vigil::MakePlan(s.name, s.dt, s.problem, q, nullptr, nullptr),
          out / (s.name + ".start.plan.json"));
      s.solver.max_iterations = 20;
      vigil::SolverSummary summary;
      vigil::SolverState state;
      vigil::Solve(s.solver, &s.problem, &q, &summary, &state);
      vigil::WritePlan(
          vigil::MakePlan(s.name, s.dt, s.problem, q, &summary, &state),
          out / (s.name + ".plan.json"));
    } catch (const std::exception& e) {
      std::cerr << argv[i] << ": " << e.what() << "\n";
      return 1;
    }
  }
  return 0;
}
