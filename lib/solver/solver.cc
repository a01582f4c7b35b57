// vigil::Solver: the lifecycle around an Admm solve (vigil/solver.h).
#include "vigil/solver.h"

#include <algorithm>
#include <chrono>
#include <optional>

#include "solver/admm.h"
#include "solver/schedule_restart.h"
#include "solver/state_layout.h"
#include "solver/stop_condition.h"
#include "solver/structure_builder.h"
#include "vigil/memory_estimate.h"

namespace vigil {
namespace {

constexpr char kNotSetUp[] =
    "the solver is not set up (Solver::Setup failed or was not called)";

// The first option on which the structure or the state's meaning depends
// that differs between a and b; null when none.
const char* StructuralChange(const SolverOptions& a, const SolverOptions& b) {
  if (a.method != b.method) return "method";
  if (a.presolve != b.presolve) return "presolve";
  if (a.num_threads != b.num_threads) return "num_threads";
  if (a.quasi_newton_memory != b.quasi_newton_memory) {
    return "quasi_newton_memory";
  }
  if (a.infeasibility_window != b.infeasibility_window) {
    return "infeasibility_window";
  }
  return nullptr;
}

// Constraints append terms for the start (separation pairs, broad phases)
// before the first structure is built; they belong in the estimate.  Bad
// shapes and non-finite starts are left for Admm::Run to report.  `problem`
// is the solver's copy.
void AppendStartTerms(Problem* problem, const Trajectory& trajectory,
                      const TermUpdateOptions& options) {
  if (!trajectory.SameShape(problem->NewTrajectory())) return;
  Trajectory start = trajectory;
  problem->ApplyFixedPositions(&start);
  if (!internal::AllFinite(start.data())) return;
  internal::UpdateConstraintTerms(problem, start, options);
}

// kMemoryLimit before the solver's working set exists, when the estimate
// exceeds options.max_memory_bytes.
bool OverMemoryLimit(const SolverOptions& options, const Problem& problem,
                     SolverSummary* summary) {
  if (!(options.max_memory_bytes > 0.0)) return false;
  const MemoryEstimate need = EstimateMemory(problem, options);
  if (static_cast<double>(need.total) <= options.max_memory_bytes) {
    return false;
  }
  *summary = SolverSummary();
  summary->status = SolverStatus::kMemoryLimit;
  summary->method = options.method;
  std::string& message = summary->message;
  message.append("the solve needs ").append(need.Describe());
  message.append(", more than max_memory_bytes = ");
  message.append(
      std::to_string(static_cast<long long>(options.max_memory_bytes)));
  return true;
}

// The state's iterate, when it has one of q's shape.
void TakeIterate(const SolverState& state, Trajectory* q) {
  const std::vector<double>* iterate = internal::CarriedIterate(state.carry);
  if (iterate != nullptr && iterate->size() == q->data().size()) {
    q->data() = *iterate;
  }
}

}  // namespace

const char* ToString(WarmStartStatus status) {
  switch (status) {
    case WarmStartStatus::kCold:
      return "cold";
    case WarmStartStatus::kResumed:
      return "resumed";
    case WarmStartStatus::kDualsOnly:
      return "duals_only";
    case WarmStartStatus::kIgnored:
      return "ignored";
  }
  return "unknown";
}

struct Solver::Impl {
  struct Warm {
    Trajectory trajectory;
    SolverState state;
  };

  // The copy of the problem that the solves work on.
  Problem& Working() {
    if (!working) working.emplace(problem->CopyForSolving());
    return *working;
  }
  // Before a solve: a new copy when a solve appended terms to the last, so
  // that a cold solve starts from the problem's own terms (a warm one gets
  // the state's back, RestoreTerms).
  void RenewWorking() {
    if (working_used) working.emplace(problem->CopyForSolving());
    working_used = false;
  }

  // Builds the structure of the problem's current terms and analyses it.
  void Prepare() {
    Trajectory q = problem->NewTrajectory();
    SolverSummary times;
    internal::Admm admm(options, &Working(), &q, &times, nullptr, &cache);
    admm.Prepare();
    admm.RecordPhaseTimes();
    prepare_analyses += times.num_analyses;
    prepare_seconds += times.analysis_seconds;
  }
  // appended_from for every constraint (those appended since: their
  // current terms).
  std::vector<int> AppendedFrom() {
    for (int c = static_cast<int>(appended_from.size());
         c < problem->num_constraints(); ++c) {
      appended_from.push_back(problem->constraint(c).num_terms());
    }
    return appended_from;
  }
  // Gives the problem the warm state's terms; the reason when it cannot.
  std::string RestoreTerms(const SolverState& warm) {
    Problem& copy = Working();
    std::string why = internal::RestoreTerms(warm.layout, &copy);
    if (why.empty()) why = internal::LayoutMismatch(warm.layout, copy);
    if (!why.empty()) return why;
    const std::vector<int> from = internal::AppendedFrom(warm.layout, copy);
    AppendedFrom();
    for (size_t c = 0; c < from.size(); ++c) {
      appended_from[c] = std::min(appended_from[c], from[c]);
    }
    return "";
  }

  // New rows for the constraints appended since `state` was taken, with
  // the starting penalty of the solve that wrote it, or, when the state
  // lacks it, the one a solve from q would start from.
  bool ExtendState(const Trajectory& q, SolverState* extended) {
    double rho = internal::CarriedStartingRho(extended->carry);
    if (!(rho > 0.0)) {
      Trajectory start = q;
      SolverSummary unused;
      internal::Admm admm(options, &Working(), &start, &unused, nullptr,
                          &cache);
      rho = admm.StartingPenalty();
    }
    return internal::ExtendState(*working, q, rho, extended);
  }

  SolverOptions options;
  const Problem* problem = nullptr;
  // The copy the solves work on (Problem::CopyForSolving), and whether a
  // solve appended terms to it since it was made.
  std::optional<Problem> working;
  bool working_used = false;
  internal::SymbolicCache cache;
  std::vector<int> appended_from;
  std::optional<Warm> warm;
  SolverState state;
  // Analyses done outside a solve (Setup, AppendConstraints), charged to
  // the next solve's summary.
  int prepare_analyses = 0;
  double prepare_seconds = 0.0;
};

Solver::Solver() : impl_(std::make_unique<Impl>()) {}
Solver::~Solver() = default;

// Setup without its structure and analysis, which the first solve then
// does itself.
std::string Solver::Adopt(const SolverOptions& options,
                          const Problem* problem) {
  impl_ = std::make_unique<Impl>();
  if (problem == nullptr) return "Setup: the problem is null";
  if (std::string error = options.Validate(); !error.empty()) {
    return "invalid options: " + error;
  }
  impl_->options = options;
  impl_->problem = problem;
  impl_->AppendedFrom();
  return "";
}

std::string Solver::Setup(const SolverOptions& options,
                          const Problem* problem) {
  if (std::string error = Adopt(options, problem); !error.empty()) {
    return error;
  }
  // A problem over the memory limit is refused by its first solve, before
  // anything is allocated for it.
  SolverSummary refused;
  if (!OverMemoryLimit(options, *problem, &refused)) impl_->Prepare();
  return "";
}

bool Solver::is_setup() const { return impl_->problem != nullptr; }

const SolverOptions& Solver::options() const { return impl_->options; }

const SolverState& Solver::state() const { return impl_->state; }

std::vector<StateBlock> Solver::layout() const {
  if (!is_setup()) return {};
  const Problem& now = impl_->working ? *impl_->working : *impl_->problem;
  return internal::StateLayoutOf(now, impl_->AppendedFrom());
}

std::string Solver::UpdateOptions(const SolverOptions& options) {
  if (!is_setup()) return kNotSetUp;
  if (std::string error = options.Validate(); !error.empty()) {
    return "invalid options: " + error;
  }
  if (const char* field = StructuralChange(impl_->options, options)) {
    return std::string("UpdateOptions: ") + field +
           " cannot change after Setup (the structure or the state depends "
           "on it); call Setup again";
  }
  impl_->options = options;
  return "";
}

void Solver::WarmStart(const Trajectory& trajectory, SolverState state) {
  impl_->warm = Impl::Warm{trajectory, std::move(state)};
}

void Solver::ColdStart() { impl_->warm.reset(); }

std::string Solver::AppendConstraints(const Trajectory& q) {
  if (!is_setup()) return kNotSetUp;
  Impl& impl = *impl_;
  if (!q.SameShape(impl.problem->NewTrajectory())) {
    return "AppendConstraints: the trajectory's shape does not match the "
           "problem";
  }
  impl.AppendedFrom();
  // The states to extend describe the terms that the earlier constraints
  // have in the solver's copy, so the new copy keeps them (the next solve
  // still starts from a new copy, given back a warm state's terms).
  if (impl.working) {
    impl.working.emplace(impl.problem->CopyForSolving(&*impl.working));
  }
  impl.Prepare();
  if (impl.warm && !impl.warm->state.empty() &&
      !impl.ExtendState(q, &impl.warm->state)) {
    return "AppendConstraints: the warm start's state does not describe the "
           "problem's first constraints";
  }
  if (!impl.state.empty() && !impl.ExtendState(q, &impl.state)) {
    return "AppendConstraints: the solver's state does not describe the "
           "problem's first constraints";
  }
  return "";
}

void Solver::Solve(Trajectory* trajectory, SolverSummary* summary) {
  if (!is_setup()) {
    *summary = SolverSummary();
    summary->status = SolverStatus::kInvalidInput;
    summary->message = kNotSetUp;
    return;
  }
  const auto began = std::chrono::steady_clock::now();
  Impl& impl = *impl_;
  impl.RenewWorking();
  Trajectory start = *trajectory;
  SolverState state;
  std::string ignored;
  if (impl.warm && !impl.warm->state.empty()) {
    start = impl.warm->trajectory;
    ignored = impl.RestoreTerms(impl.warm->state);
    if (ignored.empty()) {
      state = std::move(impl.warm->state);
      if (start.SameShape(impl.problem->NewTrajectory())) {
        TakeIterate(state, &start);
      }
    }
  } else if (impl.warm) {
    start = impl.warm->trajectory;
  }
  impl.warm.reset();
  Problem& copy = impl.Working();
  impl.working_used = true;
  // The start's terms (the estimate's) come under the solve's time limit
  // and stop flag too; the solve's clock starts at `began`, so their time
  // is taken from the limit.
  if (impl.options.max_memory_bytes > 0.0) {
    internal::StopCondition stop(began, impl.options.time_limit_seconds,
                                 impl.options.stop_flag);
    TermUpdateOptions update;
    update.cancel = internal::StopPredicate(&stop);
    AppendStartTerms(&copy, start, update);  // the solve would append them
    if (OverMemoryLimit(impl.options, copy, summary)) return;
  }
  // The guess a verdict is checked from: this solve's, or that of the cold
  // solve whose state it resumes (its chain).
  internal::ScheduleChain chain{start, 0};
  const bool warm = !state.empty();
  const bool continues = warm && internal::ChainOf(state, start, &chain);
  {
    internal::Admm admm(impl.options, &copy, &start, summary, &state,
                        &impl.cache);
    admm.set_appended_from(impl.AppendedFrom());
    admm.set_start(began);
    admm.Run();
    admm.RecordPhaseTimes();
  }
  // A resumed chain is checked as one solve of all its iterations would be.
  const bool chained = !warm || (continues && summary->warm_start_status ==
                                                  WarmStartStatus::kResumed);
  bool overruled = false;
  if (internal::ChecksVerdictFromSchedule(*summary, !chained)) {
    SolverOptions options = impl.options;
    options.max_iterations += chain.iterations_before;
    overruled = internal::CheckVerdictFromSchedule(
        options, began, &copy, chain.guess, impl.AppendedFrom(), &impl.cache,
        &start, summary, &state);
  }
  if (chained && !overruled && !state.empty()) {
    internal::KeepChain(chain.guess, &state);
  }
  summary->method = impl.options.method;
  summary->num_analyses += impl.prepare_analyses;
  summary->analysis_seconds += impl.prepare_seconds;
  summary->total_seconds += impl.prepare_seconds;
  impl.prepare_analyses = 0;
  impl.prepare_seconds = 0.0;
  if (!ignored.empty()) {
    summary->warm_start_status = WarmStartStatus::kIgnored;
    summary->warm_start = "ignored: " + ignored;
    summary->message += "; warm start " + summary->warm_start;
  }
  *trajectory = std::move(start);
  if (summary->status != SolverStatus::kInvalidInput) {
    impl.state = std::move(state);
  }
}

void Solve(const SolverOptions& options, const Problem* problem,
           Trajectory* trajectory, SolverSummary* summary, SolverState* state) {
  // One solve: its own structure and analysis are all it needs, so the
  // set-up's (built, then rebuilt by the solve) would be done twice.
  Solver solver;
  if (std::string error = solver.Adopt(options, problem); !error.empty()) {
    *summary = SolverSummary();
    summary->status = SolverStatus::kInvalidInput;
    summary->method = options.method;
    summary->message = error;
    return;
  }
  if (state != nullptr && !state->empty()) {
    solver.WarmStart(*trajectory, *state);
  }
  solver.Solve(trajectory, summary);
  if (state != nullptr && summary->status != SolverStatus::kInvalidInput &&
      summary->status != SolverStatus::kMemoryLimit) {
    *state = solver.state();
  }
}

}  // namespace vigil
