// `vigil render SCENARIO PLAN -o FIGURE.svg`: draw a plan.
#include <memory>
#include <optional>

#include "command_files.h"
#include "commands.h"
#include "exit_codes.h"
#include "plan_figure.h"
#include "vigil/plan.h"
#include "vigil/scenario.h"
#include "vigil/secure_solve.h"

namespace vigil::cli {
namespace {

struct RenderArgs {
  std::string scenario, plan, output;
  bool animate = false, audit = false;
};

// The meetings `solve --secure` added, so that the figure shows them (the
// plan's agent indices mapped to the scenario's by name).
void AddSecureMeetings(const Plan& plan, Problem* problem) {
  for (const SecureMeeting& m : plan.secure_meetings) {
    const int a = problem->FindAgent(plan.agent_names.at(m.agent_a));
    const int b = problem->FindAgent(plan.agent_names.at(m.agent_b));
    if (a < 0 || b < 0 || problem->FindConstraint(m.name) != nullptr) continue;
    problem->AddMeeting(m.name, a, b, m.window, m.distance);
  }
}

int RunRender(const RenderArgs& args) {
  CommandFiles files;
  files.Input("the scenario", args.scenario);
  files.Input("the plan", args.plan);
  files.Output("the figure (-o)", args.output);
  files.Check();
  Scenario scenario = LoadScenario(args.scenario);
  const Plan plan = ReadPlan(args.plan);
  if (args.audit) RequireObservationModel(scenario, "render --audit");
  const Trajectory q =
      PlanTrajectoryFor(plan, scenario.problem, false, args.plan);
  AddSecureMeetings(plan, &scenario.problem);
  const std::optional<AuditReport> audit =
      args.audit ? AuditScenario(scenario, q) : std::nullopt;
  WritePlanFigure(scenario, plan, q, args.animate, audit ? &*audit : nullptr,
                  args.output);
  return kExitOk;
}

}  // namespace

Runner AddRenderCommand(CLI::App* app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* render = app->add_subcommand(
      "render", "Draw the plan over the final information map (SVG)");
  render->add_option("SCENARIO", args->scenario, "Scenario file")->required();
  render->add_option("PLAN", args->plan, "Plan file (JSON)")->required();
  render->add_option("-o,--output", args->output, "Figure to write (SVG)")
      ->required();
  render->add_flag("--animate", args->animate,
                   "Animate the agents along their paths (SMIL)");
  render->add_flag("--audit", args->audit,
                   "Audit the plan and draw the reach sets of the gaps that "
                   "reach protected zones (needs an observation model)");
  return [args] { return Guarded("render", [&] { return RunRender(*args); }); };
}

}  // namespace vigil::cli
