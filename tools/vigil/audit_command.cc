// `vigil audit SCENARIO PLAN`: can a hijacked robot reach a protected zone
// unseen?
#include <iostream>
#include <memory>

#include "commands.h"
#include "exit_codes.h"
#include "io/printable_text.h"
#include "vigil/audit.h"
#include "vigil/plan.h"
#include "vigil/scenario.h"
#include "vigil/secure_solve.h"

namespace vigil::cli {
namespace {

struct AuditArgs {
  std::string scenario, plan;
  bool json = false;
};

std::vector<std::string> AgentNames(const Problem& problem) {
  std::vector<std::string> names;
  for (const Agent& a : problem.agents()) names.push_back(a.name);
  return names;
}

int RunAudit(const AuditArgs& args) {
  const Scenario scenario = LoadScenario(args.scenario);
  RequireObservationModel(scenario, "audit");
  const Plan plan = ReadPlan(args.plan);
  if (!plan.scenario.empty() && plan.scenario != scenario.name) {
    std::cerr << internal::PrintableText("vigil audit: note: " + args.plan +
                                         " was written for '" + plan.scenario +
                                         "', not '" + scenario.name + "'")
              << "\n";
  }
  const Trajectory q =
      PlanTrajectoryFor(plan, scenario.problem, false, args.plan);
  const AuditReport report = *AuditScenario(scenario, q);
  if (args.json) {
    std::cout << AuditToJson(report, AgentNames(scenario.problem));
  } else {
    // Opens with the brief; names escaped as in verify.
    std::cout << internal::PrintableLines(report.FullReport(scenario.problem));
  }
  return report.secure ? kExitOk : kExitInsecure;
}

}  // namespace

void RequireObservationModel(const Scenario& scenario,
                             const std::string& what) {
  if (scenario.observation) return;
  throw ScenarioError(ScenarioError::Kind::kBadData,
                      scenario.source.string() + ": " + what +
                          " needs an observation model (top-level "
                          "observation: {distance: D}; docs/security.md)");
}

Runner AddAuditCommand(CLI::App* app) {
  auto args = std::make_shared<AuditArgs>();
  CLI::App* audit = app->add_subcommand(
      "audit",
      "Check that no agent can reach a protected zone unseen between its "
      "observations (exit 0 when secure, 3 when not)");
  audit
      ->add_option("SCENARIO", args->scenario,
                   "Scenario file with an observation model")
      ->required();
  audit->add_option("PLAN", args->plan, "Plan file (JSON)")->required();
  audit->add_flag("--json", args->json,
                  "Print the report as JSON (the plan file's audit section)");
  return [args] { return Guarded("audit", [&] { return RunAudit(*args); }); };
}

}  // namespace vigil::cli
