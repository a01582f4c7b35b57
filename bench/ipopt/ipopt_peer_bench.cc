// Vigil against IPOPT on the same generated problems (issue "Scale and
// speed"): Vigil runs first; IPOPT then solves the smooth formulation of
// trajectory_nlp.h and we record the wall time at which its iterate first
// reaches Vigil's objective at Vigil's feasibility.  See README.md.
#include <benchmark/benchmark.h>

#include <IpIpoptApplication.hpp>
#include <algorithm>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "peer_setup.h"
#include "stopwatch.h"
#include "trajectory_nlp.h"
#include "vigil/generator.h"
#include "vigil/scenario.h"
#include "vigil/solver.h"
#include "vigil/verifier.h"

namespace vigil::bench {
namespace {

// One iterate of either solver.
struct Sample {
  int iteration = 0;
  Elapsed time;
  double objective = 0.0, violation = 0.0;
};

struct VigilRun {
  Elapsed time;
  double objective = 0.0, violation = 0.0;  // final; verifier's violation
  int iterations = 0;
  SolverStatus status = SolverStatus::kInvalidInput;
  std::vector<Sample> history;
};

VigilRun RunVigil(Scenario* scenario, Trajectory* q) {
  VigilRun run;
  Stopwatch clock;
  SolverOptions options = scenario->solver;
  options.callbacks.push_back([&run, &clock](const IterationSummary& s) {
    run.history.push_back(
        {s.iteration, clock.Read(), s.objective, s.worst_violation});
    return CallbackResult::kContinue;
  });
  *q = scenario->problem.StraightLine();
  SolverSummary summary;
  clock.Restart();
  Solve(options, &scenario->problem, q, &summary);
  run.time = clock.Read();
  run.objective = summary.final_objective;
  run.violation = Verify(scenario->problem, *q).worst;
  run.iterations = summary.iterations;
  run.status = summary.status;
  return run;
}

struct IpoptRun {
  Elapsed time;                             // the whole OptimizeTNLP call
  Elapsed time_to_match{-1, -1};            // -1: never matched
  double objective = 0.0, violation = 0.0;  // final; verifier's violation
  double cpu_limit = 0.0;
  int iterations = 0, variables = 0, rows = 0;
  Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
  std::vector<Sample> history;
};

IpoptRun RunIpopt(const Problem& problem, const Trajectory& start,
                  double match_objective, double match_violation,
                  double cpu_limit, const Trajectory* meeting_guide) {
  IpoptRun run;
  run.cpu_limit = cpu_limit;
  auto* nlp = new TrajectoryNlp(problem, start, match_objective,
                                match_violation, meeting_guide);
  Ipopt::SmartPtr<Ipopt::TNLP> owner = nlp;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  SetPeerIpoptOptions(nlp->smallest_radius(), cpu_limit,
                      GetRawPtr(app->Options()));
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    throw std::runtime_error("IPOPT failed to initialise");
  }
  Stopwatch clock;
  nlp->StartClock();
  run.status = app->OptimizeTNLP(owner);
  run.time = clock.Read();
  if (nlp->first_match()) run.time_to_match = nlp->first_match()->time;
  run.objective = nlp->final_objective();
  run.violation = Verify(problem, nlp->solution()).worst;
  run.variables = problem.num_variables();
  run.rows = nlp->num_rows();
  for (const IpoptIterate& it : nlp->history()) {
    run.history.push_back({it.iteration, it.time, it.objective, it.violation});
  }
  run.iterations = run.history.empty() ? 0 : run.history.back().iteration;
  return run;
}

const char* ToString(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "solved";
    case Ipopt::Solved_To_Acceptable_Level:
      return "acceptable";
    case Ipopt::Infeasible_Problem_Detected:
      return "infeasible";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "small_step";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "max_iter";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "cpu_time_limit";
    case Ipopt::Restoration_Failed:
      return "restoration_failed";
    case Ipopt::Error_In_Step_Computation:
      return "step_error";
    default:
      return "other";
  }
}

// Writes "solver,iteration,seconds,cpu_seconds,objective,violation" rows
// to $VIGIL_IPOPT_HISTORY_DIR/peer_<agents>x<steps>_pin<0|1>.csv when that
// is set.
void WriteHistory(int agents, int steps, bool pin_to_vigil,
                  const VigilRun& vigil, const IpoptRun& ipopt) {
  const char* dir = std::getenv("VIGIL_IPOPT_HISTORY_DIR");
  if (dir == nullptr) return;
  std::ofstream out(std::string(dir) + "/peer_" + std::to_string(agents) + "x" +
                    std::to_string(steps) + "_pin" +
                    (pin_to_vigil ? "1" : "0") + ".csv");
  out.precision(12);
  out << "solver,iteration,seconds,cpu_seconds,objective,violation\n";
  for (const auto& [name, history] :
       {std::pair{"vigil", &vigil.history}, {"ipopt", &ipopt.history}}) {
    for (const Sample& s : *history) {
      out << name << ',' << s.iteration << ',' << s.time.wall << ','
          << s.time.cpu << ',' << s.objective << ',' << s.violation << '\n';
    }
  }
}

double Ratio(double ipopt, double vigil) {
  return ipopt >= 0.0 ? ipopt / vigil : -1.0;
}

void ReportCounters(const VigilRun& vigil, const IpoptRun& ipopt,
                    benchmark::State* state) {
  auto& c = state->counters;
  c["vigil_seconds"] = vigil.time.wall;
  c["vigil_cpu_seconds"] = vigil.time.cpu;
  c["vigil_objective"] = vigil.objective;
  c["vigil_violation"] = vigil.violation;
  c["vigil_iterations"] = vigil.iterations;
  c["ipopt_seconds_to_match"] = ipopt.time_to_match.wall;
  c["ipopt_cpu_seconds_to_match"] = ipopt.time_to_match.cpu;
  c["ipopt_seconds"] = ipopt.time.wall;
  c["ipopt_cpu_seconds"] = ipopt.time.cpu;
  c["ipopt_final_objective"] = ipopt.objective;
  c["ipopt_violation"] = ipopt.violation;
  c["ipopt_iterations"] = ipopt.iterations;
  c["ipopt_cpu_limit"] = ipopt.cpu_limit;
  c["ratio"] = Ratio(ipopt.time_to_match.wall, vigil.time.wall);
  c["ratio_cpu"] = Ratio(ipopt.time_to_match.cpu, vigil.time.cpu);
  c["variables"] = ipopt.variables;
  c["rows"] = ipopt.rows;
  state->SetLabel(std::string("vigil=") + vigil::ToString(vigil.status) +
                  " ipopt=" + ToString(ipopt.status));
}

// Arguments: agents, steps, pin (0: each meeting at its window's middle
// step; 1: at the step where Vigil's solution meets, so that Vigil's
// solution is feasible for IPOPT's formulation too).
void BM_IpoptPeer(benchmark::State& state) {
  const int agents = static_cast<int>(state.range(0));
  const int steps = static_cast<int>(state.range(1));
  const bool pin_to_vigil = state.range(2) != 0;
  for (auto _ : state) {
    try {
      Scenario scenario = ParseScenario(
          GenerateScenario(PeerGeneratorOptions(agents, steps)).yaml,
          "generated.yaml");
      const Trajectory start = scenario.problem.StraightLine();
      Trajectory vigil_solution;
      const VigilRun vigil = RunVigil(&scenario, &vigil_solution);
      const IpoptRun ipopt =
          RunIpopt(scenario.problem, start, vigil.objective,
                   std::max(kPeerFeasibility, vigil.violation),
                   PeerCpuLimit(agents, steps),
                   pin_to_vigil ? &vigil_solution : nullptr);
      state.SetIterationTime(vigil.time.wall + ipopt.time.wall);
      ReportCounters(vigil, ipopt, &state);
      WriteHistory(agents, steps, pin_to_vigil, vigil, ipopt);
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      break;
    }
  }
}
BENCHMARK(BM_IpoptPeer)
    ->ArgNames({"agents", "steps", "pin"})
    ->ArgsProduct({{3}, {40}, {0, 1}})
    ->ArgsProduct({{10}, {100}, {0, 1}})
    ->ArgsProduct({{30}, {300}, {0, 1}})
    ->ArgsProduct({{100}, {1000}, {0, 1}})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace vigil::bench
