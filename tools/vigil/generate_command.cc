// `vigil generate --agents N --steps T --seed S -o FILE`: write a scenario of
// the feasible-by-construction family used by the scaling benchmarks.
#include <iostream>
#include <memory>

#include "command_files.h"
#include "commands.h"
#include "exit_codes.h"
#include "vigil/generator.h"
#include "vigil/plan.h"

namespace vigil::cli {
namespace {

struct GenerateArgs {
  GeneratorOptions options;
  std::string output;
  bool no_zones = false, no_meetings = false, no_waypoints = false,
       no_map = false;
};

int RunGenerate(GenerateArgs args) {
  GeneratorOptions& o = args.options;
  o.zones = !args.no_zones;
  o.meetings = !args.no_meetings;
  o.waypoints = !args.no_waypoints;
  o.map = !args.no_map;
  if (const std::string error = o.Validate(); !error.empty()) {
    std::cerr << "vigil generate: " << error << "\n";
    return kExitUsage;
  }
  CommandFiles files;
  files.Output("the scenario (-o)", args.output);
  files.Check();
  WriteFileAtomically(args.output, GenerateScenario(o).yaml);
  return kExitOk;
}

}  // namespace

Runner AddGenerateCommand(CLI::App* app) {
  auto args = std::make_shared<GenerateArgs>();
  CLI::App* cmd = app->add_subcommand(
      "generate",
      "Write a reproducible scenario with random starts, goals, zones, "
      "meetings and waypoints, feasible by construction");
  GeneratorOptions& o = args->options;
  cmd->add_option("--agents", o.agents, "Number of agents")->required();
  cmd->add_option("--steps", o.steps, "Horizon T (steps)")->required();
  cmd->add_option("--seed", o.seed, "Random seed (same seed, same file)")
      ->capture_default_str();
  cmd->add_option("-o,--output", args->output, "Scenario file to write (YAML)")
      ->required();
  cmd->add_option("--area-per-agent", o.area_per_agent,
                  "Map area per agent, m^2")
      ->capture_default_str();
  cmd->add_option("--sensor-range", o.sensor_range, "Sensor range, m")
      ->capture_default_str();
  cmd->add_option("--speed-slack", o.speed_slack,
                  "Travel bound as a multiple of the longest start-goal "
                  "distance / steps")
      ->capture_default_str();
  cmd->add_flag("--no-zones", args->no_zones, "No forbidden zones");
  cmd->add_flag("--no-meetings", args->no_meetings, "No meetings");
  cmd->add_flag("--no-waypoints", args->no_waypoints, "No waypoints");
  cmd->add_flag("--no-map", args->no_map, "No information objective");
  return [args] {
    return Guarded("generate", [&] { return RunGenerate(*args); });
  };
}

}  // namespace vigil::cli
