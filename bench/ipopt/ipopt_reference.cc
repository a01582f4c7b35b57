// IPOPT's best feasible objective on one scenario: the reference of the
// solver benchmark suite (bench/suite/compute_references.py runs it on
// every problem).  See README.md beside this file.
//
//   ipopt_reference SCENARIO [--witness PLAN] [--cpu-limit S] [--pins P]
//   ipopt_reference --generate AGENTS STEPS SEED [--no-zones] [--no-meetings]
//                   [--no-waypoints] [--cpu-limit S] [--pins P]
//
// Starts: the straight line routed round the zones (the solver's initial
// repair), Vigil's own plan from the straight line, the generator's
// reference trajectory (generated problems) and the witness plan (when
// given).  From each start, two pinnings: every
// meeting and waypoint at the step (and agent) where the start is closest,
// with zone faces and separation forms chosen on the start; and every one
// at its window's middle step (`--pins closest`: the first only).  Each
// IPOPT run is capped at --cpu-limit seconds of CPU.  Each IPOPT run's best
// iterate feasible for its formulation and its final point are checked by the
// verifier; the reference is the lowest verified objective.  Prints one JSON
// object.
#include <IpIpoptApplication.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "peer_setup.h"
#include "solver/initial_repair.h"
#include "trajectory_nlp.h"
#include "vigil/constraints.h"
#include "vigil/generator.h"
#include "vigil/plan.h"
#include "vigil/scenario.h"
#include "vigil/solver.h"
#include "vigil/verifier.h"

namespace vigil::bench {
namespace {

// A run's point counts when the verifier accepts it at this tolerance.
constexpr double kVerifyTolerance = 1e-6;
// IPOPT's iterates count as feasible at half of it (the forms imply the
// constraints; the margin absorbs rounding in the verifier's geometry).
constexpr double kFormulationTolerance = 0.5e-6;
// "Reference quality": within 1 % of the reference objective.
constexpr double kNearReference = 0.01;

struct Start {
  std::string name;
  Trajectory q;
  double cpu = 0.0;  // CPU seconds spent making it (Vigil's solve)
};

struct Run {
  std::string start, pins, status;
  int iterations = 0;
  double cpu = 0.0;
  std::optional<double> objective;  // best verified objective
  std::vector<IpoptIterate> history;
  double start_cpu = 0.0;  // CPU seconds spent making the start
};

struct Arguments {
  std::string scenario, witness;
  std::optional<GeneratorOptions> generate;
  double cpu_limit = 60.0;
  bool both_pinnings = true;  // --pins closest: the closest pinning only
};

[[noreturn]] void Usage(const std::string& why) {
  std::fprintf(stderr,
               "ipopt_reference: %s\nusage: ipopt_reference SCENARIO "
               "[--witness PLAN] [--cpu-limit S] [--pins closest|both]\n"
               "       ipopt_reference --generate AGENTS STEPS SEED "
               "[--no-zones] [--no-meetings] [--no-waypoints] [--cpu-limit S] "
               "[--pins closest|both]\n",
               why.c_str());
  std::exit(64);
}

Arguments Parse(int argc, char** argv) {
  Arguments args;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) Usage(a + " needs a value");
      return argv[++i];
    };
    if (a == "--witness") {
      args.witness = next();
    } else if (a == "--cpu-limit") {
      args.cpu_limit = std::atof(next().c_str());
    } else if (a == "--pins") {
      const std::string pins = next();
      if (pins != "closest" && pins != "both") Usage("--pins closest|both");
      args.both_pinnings = pins == "both";
    } else if (a == "--generate") {
      GeneratorOptions g;
      g.agents = std::atoi(next().c_str());
      g.steps = std::atoi(next().c_str());
      g.seed = std::strtoull(next().c_str(), nullptr, 10);
      args.generate = g;
    } else if (a == "--no-zones" && args.generate) {
      args.generate->zones = false;
    } else if (a == "--no-meetings" && args.generate) {
      args.generate->meetings = false;
    } else if (a == "--no-waypoints" && args.generate) {
      args.generate->waypoints = false;
    } else if (!a.empty() && a[0] != '-' && args.scenario.empty()) {
      args.scenario = a;
    } else {
      Usage("unknown argument " + a);
    }
  }
  if (args.scenario.empty() == !args.generate) {
    Usage("give a scenario or --generate");
  }
  if (!(args.cpu_limit > 0)) Usage("--cpu-limit must be > 0");
  return args;
}

const char* StatusName(Ipopt::SolverReturn s) {
  switch (s) {
    case Ipopt::SUCCESS:
      return "solved";
    case Ipopt::MAXITER_EXCEEDED:
      return "max_iter";
    case Ipopt::CPUTIME_EXCEEDED:
      return "cpu_time_limit";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT:
      return "acceptable";
    case Ipopt::LOCAL_INFEASIBILITY:
      return "local_infeasibility";
    case Ipopt::RESTORATION_FAILURE:
      return "restoration_failure";
    case Ipopt::ERROR_IN_STEP_COMPUTATION:
      return "step_failure";
    default:
      return "other";
  }
}

// The lower verified objective of the run's best feasible iterate and its
// final point.
std::optional<double> VerifiedObjective(const Problem& problem,
                                        const TrajectoryNlp& nlp) {
  std::optional<double> best;
  auto consider = [&](const Trajectory& q) {
    if (Verify(problem, q).worst > kVerifyTolerance) return;
    const double f = Cost(problem, q);
    if (!best || f < *best) best = f;
  };
  if (nlp.best_feasible()) consider(nlp.best_feasible_point());
  consider(nlp.solution());
  return best;
}

Run RunIpopt(const Problem& problem, const Start& start, bool pin_closest,
             double cpu_limit) {
  Run run{start.name, pin_closest ? "closest" : "middle", "", 0, 0.0, {}, {},
          start.cpu};
  TrajectoryNlp* nlp = nullptr;
  try {
    nlp = new TrajectoryNlp(
        problem, start.q, -std::numeric_limits<double>::infinity(),
        kFormulationTolerance, pin_closest ? &start.q : nullptr);
  } catch (const std::exception& e) {
    run.status = std::string("refused: ") + e.what();
    for (char& c : run.status) c = c == '"' ? '\'' : c;
    return run;
  }
  Ipopt::SmartPtr<Ipopt::TNLP> owner = nlp;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  SetPeerIpoptOptions(nlp->smallest_radius(), cpu_limit,
                      GetRawPtr(app->Options()));
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    run.status = "initialize_failed";
    return run;
  }
  const Stopwatch clock;
  nlp->StartClock();
  app->OptimizeTNLP(owner);
  run.cpu = clock.Read().cpu;  // the whole solve, restoration included
  run.status = StatusName(nlp->status());
  run.history = nlp->history();
  run.iterations = run.history.empty() ? 0 : run.history.back().iteration;
  run.objective = VerifiedObjective(problem, *nlp);
  return run;
}

std::string Number(std::optional<double> x) {
  if (!x || !std::isfinite(*x)) return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", *x);
  return buffer;
}

// CPU seconds of a run to its first formulation-feasible iterate within 1 %
// of the reference, the making of its start included (a run from Vigil's
// plan is charged Vigil's solve); unset when it never got there.
std::optional<double> CpuToReference(const Run& run, double reference) {
  if (!run.objective) return std::nullopt;
  const double target = reference + kNearReference * std::abs(reference);
  for (const IpoptIterate& it : run.history) {
    if (it.violation <= kFormulationTolerance && it.objective <= target) {
      return run.start_cpu + it.time.cpu;
    }
  }
  return std::nullopt;
}

// Whether pinning at the middle step differs from pinning where the start
// is closest: some meeting or waypoint has a choice of step or agent.
bool HasChoices(const Problem& problem) {
  for (int i = 0; i < problem.num_constraints(); ++i) {
    const Constraint& c = problem.constraint(i);
    if (const auto* m = dynamic_cast<const MeetingConstraint*>(&c)) {
      if (m->window().size() > 1) return true;
    } else if (const auto* w = dynamic_cast<const WaypointConstraint*>(&c)) {
      if (w->window().size() > 1 || w->agents().size() > 1) return true;
    }
  }
  return false;
}

// Vigil's own solve from the straight line (the scenario's options, one
// thread): a start whose route round the zones and past the other agents
// IPOPT's faces then follow.
Start VigilPlan(Scenario* scenario) {
  SolverOptions options = scenario->solver;
  options.num_threads = 1;
  Start start{"vigil", scenario->problem.StraightLine()};
  SolverSummary summary;
  const Stopwatch clock;
  Solve(options, &scenario->problem, &start.q, &summary);
  start.cpu = clock.Read().cpu;
  return start;
}

// The scenario, and the generator's reference trajectory when generated.
Scenario Load(const Arguments& args, std::optional<Trajectory>* reference) {
  if (!args.generate) return LoadScenario(args.scenario);
  const GeneratedScenario g = GenerateScenario(*args.generate);
  *reference = g.reference;
  return ParseScenario(g.yaml, "generated.yaml");
}

int Main(int argc, char** argv) {
  const Arguments args = Parse(argc, argv);
  std::optional<Trajectory> generator_reference;
  Scenario scenario = Load(args, &generator_reference);
  const Problem& problem = scenario.problem;
  std::vector<Start> starts = {{"straight", problem.StraightLine()}};
  starts.push_back(VigilPlan(&scenario));
  if (generator_reference)
    starts.push_back({"generator", *generator_reference});
  const double start_objective = Cost(problem, starts.front().q);
  internal::RepairInitialGuess(problem, &starts.front().q);
  if (!args.witness.empty()) {
    starts.push_back(
        {"witness", PlanTrajectoryFor(ReadPlan(args.witness), problem, false,
                                      args.witness)});
  }
  std::vector<Run> runs;
  for (const Start& start : starts) {
    runs.push_back(RunIpopt(problem, start, true, args.cpu_limit));
    if (args.both_pinnings && HasChoices(problem)) {
      runs.push_back(RunIpopt(problem, start, false, args.cpu_limit));
    }
  }
  std::optional<double> reference;
  for (const Run& run : runs) {
    if (run.objective && (!reference || *run.objective < *reference)) {
      reference = run.objective;
    }
  }
  std::optional<double> cpu_to_reference;
  for (const Run& run : runs) {
    const std::optional<double> t =
        reference ? CpuToReference(run, *reference) : std::nullopt;
    if (t && (!cpu_to_reference || *t < *cpu_to_reference)) {
      cpu_to_reference = t;
    }
  }
  std::printf(
      "{\"objective\": %s, \"start_objective\": %s, "
      "\"ipopt_cpu_to_reference\": %s, \"cpu_limit\": %g, \"runs\": [",
      Number(reference).c_str(), Number(start_objective).c_str(),
      Number(cpu_to_reference).c_str(), args.cpu_limit);
  for (size_t i = 0; i < runs.size(); ++i) {
    const Run& r = runs[i];
    const std::optional<double> t =
        reference ? CpuToReference(r, *reference) : std::nullopt;
    std::printf(
        "%s{\"start\": \"%s\", \"pins\": \"%s\", \"status\": \"%s\", "
        "\"iterations\": %d, \"cpu\": %.3f, \"start_cpu\": %.3f, "
        "\"objective\": %s, \"cpu_to_reference\": %s}",
        i ? ", " : "", r.start.c_str(), r.pins.c_str(), r.status.c_str(),
        r.iterations, r.cpu, r.start_cpu, Number(r.objective).c_str(),
        Number(t).c_str());
  }
  std::printf("]}\n");
  return 0;
}

}  // namespace
}  // namespace vigil::bench

int main(int argc, char** argv) {
  try {
    return vigil::bench::Main(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ipopt_reference: %s\n", e.what());
    return 65;
  }
}
