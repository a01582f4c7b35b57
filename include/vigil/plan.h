// Plan files: a solved trajectory with how it was obtained and how good it
// is, as JSON ("vigil-plan/1", documented in docs/scenario-format.md), plus
// CSV export and atomic file output.
#ifndef VIGIL_PLAN_H_
#define VIGIL_PLAN_H_

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "vigil/audit.h"
#include "vigil/information_objective.h"
#include "vigil/problem.h"
#include "vigil/secure_solve.h"
#include "vigil/solver.h"
#include "vigil/trajectory.h"
#include "vigil/verifier.h"

namespace vigil {

inline constexpr const char kPlanFormat[] = "vigil-plan/1";

// Largest plan file ReadPlan() reads (1 GiB: a plan of 1000 agents x 1000
// steps with its solver state is about 100 MB).
inline constexpr std::uintmax_t kMaxPlanFileBytes = 1u << 30;

// Thrown for a plan file that cannot be read or does not fit a problem.
// what() is one line naming the file and the field.
class PlanError : public std::runtime_error {
 public:
  enum class Kind { kBadData, kMissingFile };
  PlanError(Kind kind, const std::string& message)
      : std::runtime_error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

// Thrown when an output file cannot be written; nothing is left behind.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Plan {
  std::string scenario;  // the scenario's name
  int horizon = 0;
  int dimension = 2;
  double dt = 1.0;
  std::vector<std::string> agent_names;  // in trajectory order
  Trajectory trajectory;

  // How it was obtained (empty status for a plan not made by the solver).
  std::string status;  // ToString(SolverStatus)
  std::string message;
  int iterations = 0;
  double objective = 0.0;
  std::optional<InformationStatistics> information;  // when there is a map
  VerificationReport violations;
  std::vector<std::string> infeasible;   // constraints at fault
  std::map<std::string, double> timing;  // seconds per phase; "total"

  // Security: the audit of the trajectory (when the scenario has an
  // observation model), and the meetings `solve --secure` added to the
  // scenario's schedule to pass it (agents as trajectory indices).
  std::optional<AuditReport> audit;
  std::vector<SecureMeeting> secure_meetings;

  // The solver's state at the end of the solve, with its layout (may be
  // empty): `vigil solve --initial PLAN` resumes from it exactly
  // (Solver::WarmStart).
  SolverState state;
};

// Assembles a plan from a solve: verifies q, computes information
// statistics when the problem has a map.  `summary` and `state` may be null.
Plan MakePlan(const std::string& scenario_name, double dt,
              const Problem& problem, const Trajectory& q,
              const SolverSummary* summary, const SolverState* state);

std::string PlanToJson(const Plan& plan);
// The plan file's "audit" section alone (agents by name), as `vigil audit
// --json` prints it.
std::string AuditToJson(const AuditReport& audit,
                        const std::vector<std::string>& agent_names);
// `source` names the text in error messages.  Throws PlanError.
Plan PlanFromJson(const std::string& text, const std::string& source);
// Throws PlanError (kMissingFile when absent).
Plan ReadPlan(const std::filesystem::path& path);
// Atomic.  Throws OutputError.
void WritePlan(const Plan& plan, const std::filesystem::path& path);

// The plan's positions as a trajectory of `problem`: agents matched by
// name, same dimension.  A plan of another horizon is resampled linearly in
// time when `allow_resample` (warm starts), else rejected.  Throws
// PlanError naming `source`.
Trajectory PlanTrajectoryFor(const Plan& plan, const Problem& problem,
                             bool allow_resample, const std::string& source);

// "agent,step,t,x,y[,z]" rows, t = step * dt.
std::string PlanToCsv(const Plan& plan);

// The output rule (docs/robustness.md): an output may be a new file or an
// existing regular file; never a symbolic link, device, FIFO, socket or
// directory, which the rename would replace.  Throws OutputError.
void CheckOutputTarget(const std::filesystem::path& path);

// Writes `contents` to a temporary file in the same folder, flushes it to
// disk and renames it over `path` (CheckOutputTarget first).  On any
// failure the temporary file is removed and OutputError is thrown: `path`
// is either untouched or whole.  Termination signals wait until the rename
// is done.
void WriteFileAtomically(const std::filesystem::path& path,
                         std::string_view contents);

}  // namespace vigil

#endif  // VIGIL_PLAN_H_
