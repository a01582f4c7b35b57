// `vigil render SCENARIO PLAN -o FIGURE.svg`: draw a plan.
#include <memory>

#include "commands.h"
#include "exit_codes.h"
#include "plan_figure.h"
#include "vigil/plan.h"
#include "vigil/scenario.h"

namespace vigil::cli {
namespace {

struct RenderArgs {
  std::string scenario, plan, output;
  bool animate = false;
};

int RunRender(const RenderArgs& args) {
  CheckWritable(args.output);
  const Scenario scenario = LoadScenario(args.scenario);
  const Plan plan = ReadPlan(args.plan);
  const Trajectory q =
      PlanTrajectoryFor(plan, scenario.problem, false, args.plan);
  WritePlanFigure(scenario, plan, q, args.animate, args.output);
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
  return [args] { return Guarded("render", [&] { return RunRender(*args); }); };
}

}  // namespace vigil::cli
