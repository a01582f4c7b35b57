// `vigil solve SCENARIO -o PLAN`: plan trajectories and write the results.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>

#include "command_clock.h"
#include "command_files.h"
#include "commands.h"
#include "exit_codes.h"
#include "option_checks.h"
#include "plan_figure.h"
#include "progress_line.h"
#include "stop_signal.h"
#include "vigil/memory_estimate.h"
#include "vigil/plan.h"
#include "vigil/scenario.h"
#include "vigil/secure_solve.h"
#include "vigil/solver.h"

namespace vigil::cli {
namespace {

struct SolveArgs {
  std::string scenario, output, initial;
  std::optional<std::string> svg, csv;  // given, even empty, or not
  bool verbose = false, straight_line = false, animate = false;
  bool secure = false;
  std::optional<int> secure_budget;
  std::string secure_method = "both";
  std::optional<std::string> method;  // admm | augmented_lagrangian
  std::optional<int> threads, max_iterations;
  std::optional<double> time_limit;
  std::optional<std::uint64_t> max_memory;
};

// The start: --initial, else the scenario's initial.plan, else straight
// lines.  A plan of another horizon is resampled; the solver resumes from
// its state when the state's layout describes the scenario's constraints
// (and says why not otherwise: WarnIfWarmStartIgnored).
std::optional<std::filesystem::path> InitialPlanPath(const SolveArgs& args,
                                                     const Scenario& scenario) {
  if (!args.initial.empty()) return args.initial;
  if (!args.straight_line) return scenario.initial_plan;
  return std::nullopt;
}

Trajectory InitialTrajectory(const SolveArgs& args, Scenario* scenario,
                             SolverState* state) {
  const std::optional<std::filesystem::path> path =
      InitialPlanPath(args, *scenario);
  if (!path) return scenario->problem.StraightLine();
  Plan plan;
  try {
    plan = ReadPlan(*path);
  } catch (const PlanError& error) {
    if (!args.initial.empty() ||
        error.kind() != PlanError::Kind::kMissingFile) {
      throw;
    }
    throw PlanError(error.kind(),
                    args.scenario + ": initial.plan: " + error.what() +
                        " (solve the scenario that writes it first, or pass "
                        "--initial PLAN or --straight-line)");
  }
  Trajectory q =
      PlanTrajectoryFor(plan, scenario->problem, true, path->string());
  *state = plan.state;
  if (args.verbose) {
    std::cerr << "warm start from " << path->string() << " ("
              << (state->empty() ? "positions only"
                                 : "positions and solver state")
              << ")\n";
  }
  return q;
}

// The time limit counts from the command's start: the solve gets what the
// loading left of it (a positive remainder, so that a limit already spent
// stops the solve at its first check, with the start as the plan).
double SolveTimeLimit(double limit, double elapsed) {
  if (!std::isfinite(limit)) return limit;
  return std::max(limit - elapsed, std::numeric_limits<double>::min());
}

// Plain solve; the plan carries the audit when the scenario has an
// observation model.
int SolvePlain(const SolveArgs& args, const SolverOptions& options,
               Scenario* scenario, Trajectory* q, SolverState* state,
               SolverSummary* summary, Plan* plan, ProgressLine* progress,
               CommandClock* clock) {
  Solve(options, &scenario->problem, q, summary, state);
  if (progress) progress->End();
  clock->Mark("solve");
  if (summary->status == SolverStatus::kInvalidInput) return kExitDataError;
  if (summary->status == SolverStatus::kMemoryLimit) return kExitMemoryLimit;
  *plan = MakePlan(scenario->name, scenario->dt, scenario->problem, *q, summary,
                   state);
  clock->Mark("plan");
  plan->audit = AuditScenario(*scenario, *q);
  clock->Mark("audit");
  if (args.verbose) std::cerr << summary->FullReport() << "\n";
  std::cout << summary->BriefReport() << "\n";
  if (plan->audit) {
    std::cout << "audit: " << plan->audit->BriefReport(scenario->problem)
              << "\n";
  }
  return summary->status == SolverStatus::kConverged ? kExitOk
                                                     : kExitNotConverged;
}

// --secure: solve, audit, add meetings, solve again (SecureSolve).
int SolveSecure(const SolveArgs& args, const SolverOptions& options,
                Scenario* scenario, Trajectory* q, SolverState* state,
                SolverSummary* summary, Plan* plan, ProgressLine* progress,
                CommandClock* clock) {
  SecureSolveOptions secure;
  if (args.secure_budget) secure.budget = *args.secure_budget;
  secure.method = *ParseSecureMethod(args.secure_method);  // CLI11 checked it
  SecureSolveSummary result;
  SecureSolve(options, *scenario->observation, scenario->protected_zones,
              secure, &scenario->problem, q, &result, state);
  if (progress) progress->End();
  clock->Mark("secure solve");
  *summary = result.solver;
  if (summary->status == SolverStatus::kInvalidInput) return kExitDataError;
  if (summary->status == SolverStatus::kMemoryLimit) return kExitMemoryLimit;
  *plan = MakePlan(scenario->name, scenario->dt, scenario->problem, *q, summary,
                   state);
  clock->Mark("plan");
  plan->audit = result.audit;
  plan->secure_meetings = result.meetings;
  if (args.verbose) {
    std::cerr << summary->FullReport() << "\n"
              << (result.audit ? result.audit->FullReport(scenario->problem)
                               : std::string());
  }
  std::cout << result.BriefReport(scenario->problem) << "\n"
            << result.MeetingsReport(scenario->problem);
  if (summary->status != SolverStatus::kConverged) return kExitNotConverged;
  return result.audit && result.audit->secure ? kExitOk : kExitInsecure;
}

// Every file the solve reads or writes (docs/robustness.md, the output
// rule); initial.plan is known once the scenario is loaded.
void CheckFiles(const SolveArgs& args, const Scenario* scenario) {
  CommandFiles files;
  files.Input("the scenario", args.scenario);
  if (scenario != nullptr) {
    if (const auto initial = InitialPlanPath(args, *scenario)) {
      files.Input("the initial plan", initial->string());
    }
  } else if (!args.initial.empty()) {
    files.Input("the initial plan", args.initial);
  }
  files.Output("the plan (-o)", args.output);
  if (args.svg) files.Output("the figure (--svg)", *args.svg);
  if (args.csv) files.Output("the CSV (--csv)", *args.csv);
  files.Check();
}

// A warm start whose state the solver could not use is said, not hidden.
void WarnIfWarmStartIgnored(const SolverSummary& summary) {
  if (summary.warm_start_status != WarmStartStatus::kIgnored) return;
  std::cerr << "vigil solve: warning: warm start " << summary.warm_start
            << " (the solve started from the positions only)\n";
}

int RunSolve(const SolveArgs& args) {
  CommandClock clock;
  CheckFiles(args, nullptr);
  LoadOptions load;
  if (args.max_memory)
    load.max_memory_bytes = static_cast<double>(*args.max_memory);
  Scenario scenario = LoadScenario(args.scenario, load);
  clock.Mark("load");
  CheckFiles(args, &scenario);
  if (args.secure) RequireObservationModel(scenario, "solve --secure");
  SolverOptions options = scenario.solver;
  if (args.method) {
    options.method = *args.method == "admm"
                         ? SolverMethod::kAdmm
                         : SolverMethod::kAugmentedLagrangian;  // CLI11 checked
  }
  if (args.max_iterations) options.max_iterations = *args.max_iterations;
  if (args.threads) options.num_threads = *args.threads;
  if (args.time_limit) options.time_limit_seconds = *args.time_limit;
  if (args.max_memory) {
    options.max_memory_bytes = static_cast<double>(*args.max_memory);
  } else if (options.max_memory_bytes == 0.0) {
    // No limit given: the machine's memory is the limit, so that a solve
    // too large for it is refused before it allocates.
    options.max_memory_bytes = static_cast<double>(MachineMemoryBytes());
  }
  if (args.verbose) options.log = &std::cerr;

  SolverState state;
  Trajectory q = InitialTrajectory(args, &scenario, &state);
  clock.Mark("start");
  options.time_limit_seconds =
      SolveTimeLimit(options.time_limit_seconds, clock.elapsed_seconds());
  const StopOnSignal stop;
  options.stop_flag = stop.flag();
  std::optional<ProgressLine> progress;
  if (ShowProgressLine(::isatty(STDERR_FILENO) == 1, args.verbose)) {
    progress.emplace(&std::cerr, options.time_limit_seconds);
    options.callbacks.push_back(progress->Callback());
  }
  ProgressLine* line = progress ? &*progress : nullptr;
  SolverSummary summary;
  Plan plan;
  const int code = args.secure
                       ? SolveSecure(args, options, &scenario, &q, &state,
                                     &summary, &plan, line, &clock)
                       : SolvePlain(args, options, &scenario, &q, &state,
                                    &summary, &plan, line, &clock);
  if (code == kExitDataError || code == kExitMemoryLimit) {
    std::cerr << "vigil solve: " << args.scenario << ": " << summary.message
              << "\n";
    return code;
  }
  WarnIfWarmStartIgnored(summary);
  WritePlan(plan, args.output);
  clock.Mark("write");
  if (args.csv) {
    WriteFileAtomically(*args.csv, PlanToCsv(plan));
    clock.Mark("csv");
  }
  if (args.svg) {
    const AuditReport* audit =
        args.secure && plan.audit ? &*plan.audit : nullptr;
    WritePlanFigure(scenario, plan, q, args.animate, audit, *args.svg);
    clock.Mark("figure");
  }
  if (args.verbose)
    std::cerr << "vigil solve: time: " << clock.Report() << "\n";
  if (stop.requested()) {
    std::cerr << "vigil solve: stopped by signal " << stop.signal()
              << "; plan written to " << args.output << "\n";
  }
  return code;
}

}  // namespace

Runner AddSolveCommand(CLI::App* app) {
  auto args = std::make_shared<SolveArgs>();
  CLI::App* solve = app->add_subcommand(
      "solve",
      "Plan the scenario's trajectories and write the plan (exit 0 when "
      "converged, 1 when not: the plan is still written and its status "
      "says why; with --secure, 3 when converged but still insecure)");
  solve->add_option("SCENARIO", args->scenario, "Scenario file (YAML or JSON)")
      ->required();
  solve->add_option("-o,--output", args->output, "Plan file to write (JSON)")
      ->required();
  solve->add_option("--svg", args->svg, "Also write the figure (SVG)");
  solve->add_option("--csv", args->csv,
                    "Also write positions as CSV (agent,step,t,x,y[,z])");
  solve->add_flag("--animate", args->animate,
                  "Animate the agents in the --svg figure");
  solve->add_flag("-v,--verbose", args->verbose,
                  "Print the per-iteration table and the full report to "
                  "stderr");
  solve
      ->add_option("--threads", args->threads,
                   "Threads for the solver (at most " +
                       std::to_string(kMaxThreads) + ")")
      ->check(IntegerIn(1, kMaxThreads));
  solve
      ->add_option("--method", args->method,
                   "Override solver.method: admm (the paper's ADMM) or "
                   "augmented_lagrangian (docs/algorithm.md)")
      ->check(CLI::IsMember({"admm", "augmented_lagrangian"}));
  solve
      ->add_option("--max-iterations", args->max_iterations,
                   "Override solver.max_iterations")
      ->check(IntegerIn(1, std::numeric_limits<int>::max()));
  solve
      ->add_option("--time-limit", args->time_limit,
                   "Stop after this many seconds from the command's start "
                   "(status time_limit; the plan is still written)")
      ->check(FiniteNumber(false));
  solve
      ->add_option("--max-memory", args->max_memory,
                   "Refuse (exit 69, nothing written) when the solve is "
                   "estimated to need more memory, e.g. 8GiB or 500MB "
                   "(kb = 1000, kib = 1024); default: the machine's memory")
      ->transform(ByteSize());
  auto* initial = solve->add_option(
      "--initial", args->initial,
      "Start from this plan instead of the scenario's initial.plan");
  solve
      ->add_flag("--straight-line", args->straight_line,
                 "Ignore the scenario's initial.plan; start from straight "
                 "lines")
      ->excludes(initial);
  auto* secure = solve->add_flag(
      "--secure", args->secure,
      "Add meetings until no agent can reach a protected zone unseen "
      "(needs the scenario's observation model; docs/security.md)");
  solve
      ->add_option("--secure-budget", args->secure_budget,
                   "Most meetings --secure may add (default 8)")
      ->check(IntegerIn(0, 10000))
      ->needs(secure);
  solve
      ->add_option("--secure-method", args->secure_method,
                   "meetings: add meetings with 3-step windows; "
                   "reach: keep every gap between scheduled observations "
                   "clear by reach-set constraints, no meetings; both: "
                   "one-step meetings, and reach-set constraints lock the "
                   "gaps the plan keeps clear (default)")
      ->check(CLI::IsMember({"meetings", "reach", "both"}))
      ->needs(secure);
  return [args] { return Guarded("solve", [&] { return RunSolve(*args); }); };
}

}  // namespace vigil::cli
