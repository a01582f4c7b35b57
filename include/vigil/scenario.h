// Scenario files: a planning problem, its solver options and how to start.
//
// A scenario is a YAML (or JSON, which YAML reads too) document in the
// format documented in docs/scenario-format.md, versioned by its `format`
// field ("vigil-scenario/1").  LoadScenario() checks every field and builds
// a ready-to-solve vigil::Problem.
#ifndef VIGIL_SCENARIO_H_
#define VIGIL_SCENARIO_H_

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "vigil/audit.h"
#include "vigil/problem.h"
#include "vigil/solver.h"

namespace vigil {

// The scenario format this library reads.
inline constexpr const char kScenarioFormat[] = "vigil-scenario/1";

// Sizes a scenario may ask for (docs/robustness.md).  Within them, the
// loader also refuses a scenario whose solve would need more memory than
// LoadOptions allows, before it allocates anything proportional to it.
inline constexpr std::uintmax_t kMaxScenarioFileBytes = 64u << 20;  // 64 MiB
inline constexpr int kMaxAgents = 100000;
inline constexpr int kMaxHorizon = 1000000;
inline constexpr std::int64_t kMaxPositions = 100000000;  // agents x (T + 1)
inline constexpr int kMaxThreads = 256;  // solver.num_threads, --threads

// Thrown for a scenario that cannot be used.  what() is ONE line:
//   "<file>:<line>:<column>: <field path>: <what was expected>"
// (line and column when known), e.g.
//   "test2.yaml:14:14: agents[2].start: expected 2 numbers, got 3".
class ScenarioError : public std::runtime_error {
 public:
  enum class Kind {
    kBadData,      // the file exists but its content is wrong
    kMissingFile,  // the scenario (or a file it names) does not exist
    kMemoryLimit,  // solving it would need more memory than allowed
  };
  ScenarioError(Kind kind, const std::string& message)
      : std::runtime_error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

struct Scenario {
  std::string name;              // `name`, or the file's stem when absent
  std::string description;       // optional free text
  std::filesystem::path source;  // the file it was read from
  double dt = 1.0;               // seconds per step (for output times)
  Problem problem;
  SolverOptions solver;  // defaults with the file's `solver:` overrides
  // `initial.plan`, resolved against the scenario file's folder; unset =
  // straight-line start (Problem::StraightLine()).
  std::optional<std::filesystem::path> initial_plan;
  // `observation:` (when an agent counts as observed); unset = the scenario
  // has no security model and is not audited.
  std::optional<ObservationModel> observation;
  // The obstacles marked `protected: true`, in file order (they are also
  // forbidden zones of `problem`).  Non-empty only with an observation model.
  std::vector<ProtectedZone> protected_zones;
};

struct LoadOptions {
  // Bytes the solve may use: the loader refuses (kMemoryLimit) a scenario
  // whose sizes alone (agents x steps, map locations) need more.  0 = the
  // file's solver.max_memory_bytes when set, else the machine's memory.
  double max_memory_bytes = 0.0;
};

// Reads and checks a scenario file: a regular file of at most
// kMaxScenarioFileBytes.  Throws ScenarioError.
Scenario LoadScenario(const std::filesystem::path& path,
                      const LoadOptions& options = {});

// Parses scenario text; `source` names it in messages and anchors relative
// paths (initial.plan).  Throws ScenarioError.
Scenario ParseScenario(const std::string& text,
                       const std::filesystem::path& source,
                       const LoadOptions& options = {});

}  // namespace vigil

#endif  // VIGIL_SCENARIO_H_
