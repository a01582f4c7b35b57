// `vigil verify SCENARIO PLAN`: measure every constraint on a plan.
#include <iostream>
#include <memory>
#include <optional>

#include "commands.h"
#include "exit_codes.h"
#include "io/printable_text.h"
#include "option_checks.h"
#include "vigil/plan.h"
#include "vigil/scenario.h"
#include "vigil/verifier.h"

namespace vigil::cli {
namespace {

struct VerifyArgs {
  std::string scenario, plan;
  std::optional<double> tolerance;
};

int RunVerify(const VerifyArgs& args) {
  const Scenario scenario = LoadScenario(args.scenario);
  const Plan plan = ReadPlan(args.plan);
  if (!plan.scenario.empty() && plan.scenario != scenario.name) {
    std::cerr << internal::PrintableText("vigil verify: note: " + args.plan +
                                         " was written for '" + plan.scenario +
                                         "', not '" + scenario.name + "'")
              << "\n";
  }
  const Trajectory q =
      PlanTrajectoryFor(plan, scenario.problem, false, args.plan);
  const double tolerance =
      args.tolerance.value_or(scenario.solver.feasibility_tolerance);
  const VerificationReport report = Verify(scenario.problem, q);
  // Names come from the files: escaped so that none can drive the terminal.
  std::cout << internal::PrintableLines(report.Table(tolerance));
  // The table ends with the verdict line ("worst: ... FEASIBLE").
  return report.Feasible(tolerance) ? kExitOk : kExitViolated;
}

}  // namespace

Runner AddVerifyCommand(CLI::App* app) {
  auto args = std::make_shared<VerifyArgs>();
  CLI::App* verify = app->add_subcommand(
      "verify",
      "Measure every constraint of the scenario on the plan (exit 0 when all "
      "hold within the tolerance, 2 when not)");
  verify->add_option("SCENARIO", args->scenario, "Scenario file")->required();
  verify->add_option("PLAN", args->plan, "Plan file (JSON)")->required();
  verify
      ->add_option("--tolerance", args->tolerance,
                   "Metres; default: the scenario's "
                   "solver.feasibility_tolerance (1e-6)")
      ->check(FiniteNumber(true));
  return [args] { return Guarded("verify", [&] { return RunVerify(*args); }); };
}

}  // namespace vigil::cli
