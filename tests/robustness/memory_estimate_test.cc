// EstimateMemory against the solver's own counts and against the measured
// peak resident memory of real solves.
//
// Each solve runs in a forked child, which builds the problem, returns
// freed memory to the system (malloc_trim), resets its peak-RSS mark
// (/proc/self/clear_refs "5", when the kernel allows; else the mark left by
// setup stays and the measure is a lower bound), solves a few iterations
// and reports the peak growth from getrusage(ru_maxrss).  The band is
// generous (0.3x - 3x) because the allocator's arenas, page granularity,
// CHOLMOD's supernodal padding and the fill bound all sit between the
// bytes the solver asks for and the pages the kernel counts.
#include "vigil/memory_estimate.h"

#include <gtest/gtest.h>
#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "vigil/generator.h"
#include "vigil/scenario.h"

namespace vigil {
namespace {

Scenario Generated(int agents, int steps) {
  GeneratorOptions g;
  g.agents = agents;
  g.steps = steps;
  g.seed = 3;
  return ParseScenario(GenerateScenario(g).yaml, "generated.yaml");
}

std::int64_t CurrentRssBytes() {
  std::ifstream statm("/proc/self/statm");
  std::int64_t size = 0, resident = 0;
  statm >> size >> resident;
  return resident * sysconf(_SC_PAGESIZE);
}

std::int64_t PeakRssBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::int64_t>(usage.ru_maxrss) * 1024;
}

// Peak RSS growth of a short solve, measured in a child process.
std::int64_t MeasuredSolveBytes(int agents, int steps, int iterations) {
  int fds[2];
  if (pipe(fds) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    Scenario s = Generated(agents, steps);
    s.solver.max_iterations = iterations;
    Trajectory q = s.problem.StraightLine();
    malloc_trim(0);
    std::ofstream("/proc/self/clear_refs") << "5";
    const std::int64_t before = CurrentRssBytes();
    SolverSummary summary;
    Solve(s.solver, &s.problem, &q, &summary);
    const std::int64_t growth = PeakRssBytes() - before;
    (void)!write(fds[1], &growth, sizeof(growth));
    _exit(0);
  }
  close(fds[1]);
  std::int64_t growth = -1;
  if (read(fds[0], &growth, sizeof(growth)) != sizeof(growth)) growth = -1;
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return growth;
}

TEST(MemoryEstimate, PartsAddUpAndDescribeNamesThem) {
  Scenario s = Generated(5, 40);
  const MemoryEstimate e = EstimateMemory(s.problem, s.solver);
  EXPECT_EQ(e.total, e.trajectory + e.admm_vectors + e.jacobian +
                         e.normal_matrix + e.cholesky_factor + e.objective +
                         e.solver_copy);
  for (std::int64_t part : {e.trajectory, e.admm_vectors, e.jacobian,
                            e.normal_matrix, e.cholesky_factor, e.objective}) {
    EXPECT_GT(part, 0);
  }
  EXPECT_EQ(e.num_variables, s.problem.num_variables());
  const std::string text = e.Describe();
  for (const char* part :
       {"about", "Jacobian", "normal matrix", "Cholesky", "objective", "KiB"}) {
    EXPECT_NE(text.find(part), std::string::npos) << text;
  }
}

// One row per step of agent 0 ("kept" at its value); Cloned says that its
// terms change, so that the solver works on a copy of it.
class StepRows : public SeparableConstraint {
 public:
  explicit StepRows(int steps) : SeparableConstraint("steps", 2) {
    for (int j = 0; j <= steps; ++j) {
      const PositionRef stencil[1] = {{0, j}};
      AddTerm(stencil, 1);
    }
  }
  std::string type() const override { return "steps"; }
  void EvaluateTerm(int /*t*/, const double* x, double* d,
                    double* jacobian) const override {
    d[0] = x[0];
    if (jacobian != nullptr) jacobian[0] = 1.0, jacobian[1] = 0.0;
  }
  void ProjectTerm(int /*t*/, const double* v, double* z) const override {
    z[0] = v[0];
  }
};

class ClonedStepRows : public StepRows {
 public:
  using StepRows::StepRows;
  std::unique_ptr<Constraint> Clone() const override {
    return std::make_unique<ClonedStepRows>(*this);
  }
};

template <class Rows>
MemoryEstimate EstimateWith(int steps) {
  Problem problem(2, steps, 1.0);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(5, 0), {}});
  problem.AddConstraint(std::make_unique<Rows>(steps));
  return EstimateMemory(problem, SolverOptions{});
}

// The solver's copy of a constraint that clones its terms is counted: the
// estimate exceeds the shared constraint's by the copy's term lists.
TEST(MemoryEstimate, CountsTheSolversCopyOfClonedConstraints) {
  constexpr int kSteps = 200;
  const MemoryEstimate shared = EstimateWith<StepRows>(kSteps);
  const MemoryEstimate cloned = EstimateWith<ClonedStepRows>(kSteps);
  EXPECT_EQ(shared.solver_copy, 0);
  EXPECT_GE(cloned.solver_copy,
            static_cast<std::int64_t>((kSteps + 1) * sizeof(PositionRef)));
  EXPECT_EQ(cloned.total - shared.total, cloned.solver_copy);
}

// The structure counts agree with what the solver builds.  Zones add
// their terms as the trajectory comes near (broad phase), so the estimate
// is taken after the terms of the straight-line start exist, as the solver
// does first; the terms the iterations add later are the difference.
TEST(MemoryEstimate, CountsMatchTheSolversStructure) {
  for (const auto& [agents, steps] : {std::pair{3, 30}, std::pair{8, 60}}) {
    Scenario s = Generated(agents, steps);
    Trajectory q = s.problem.StraightLine();
    for (int c = 0; c < s.problem.num_constraints(); ++c) {
      s.problem.mutable_constraint(c).UpdateTerms(q);
    }
    const MemoryEstimate e = EstimateMemory(s.problem, s.solver);
    s.solver.max_iterations = 1;
    SolverSummary summary;
    Solve(s.solver, &s.problem, &q, &summary);
    EXPECT_EQ(e.num_variables, summary.num_variables);
    EXPECT_LE(e.jacobian_nonzeros, summary.jacobian_nonzeros);
    EXPECT_GE(e.jacobian_nonzeros, 0.9 * summary.jacobian_nonzeros)
        << agents << "x" << steps;
    EXPECT_GE(e.normal_nonzeros, 0.9 * summary.normal_nonzeros);
    EXPECT_LE(e.normal_nonzeros, 1.5 * summary.normal_nonzeros);
    std::printf(
        "%dx%d: Jacobian non-zeros %lld (solver %d), normal %lld "
        "(solver %d)\n",
        agents, steps, static_cast<long long>(e.jacobian_nonzeros),
        summary.jacobian_nonzeros, static_cast<long long>(e.normal_nonzeros),
        summary.normal_nonzeros);
  }
}

TEST(MemoryEstimate, GrowsLinearlyInAgentsTimesSteps) {
  const MemoryEstimate small =
      EstimateMemory(Generated(10, 100).problem, SolverOptions());
  const MemoryEstimate large =
      EstimateMemory(Generated(10, 400).problem, SolverOptions());
  const double ratio =
      static_cast<double>(large.total) / static_cast<double>(small.total);
  EXPECT_GT(ratio, 2.5);
  EXPECT_LT(ratio, 6.0);
}

// Under `ulimit -v` or `-d` the default memory limit is the process limit,
// not the machine's memory, so a solve too large for it is refused before
// it allocates instead of ending in bad_alloc.  Each limit is set in a
// child process (it only bounds later mappings, so nothing else is hurt).
TEST(MemoryEstimate, MachineMemoryIsCappedByTheProcessLimits) {
  const std::int64_t machine = MachineMemoryBytes();
  ASSERT_GT(machine, std::int64_t{1} << 28);
  const rlim_t cap = static_cast<rlim_t>(machine / 4);
  for (const int resource : {RLIMIT_AS, RLIMIT_DATA}) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      rlimit limit{};
      ::getrlimit(resource, &limit);
      if (limit.rlim_cur == RLIM_INFINITY || limit.rlim_cur > cap) {
        limit.rlim_cur = cap;
        if (::setrlimit(resource, &limit) != 0) ::_exit(2);
      }
      const std::int64_t bytes = MachineMemoryBytes();
      ::_exit(bytes > 0 && bytes <= static_cast<std::int64_t>(limit.rlim_cur)
                  ? 0
                  : 1);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "resource " << resource;
  }
}

TEST(MemoryEstimate, WithinAFactorOfThreeOfMeasuredPeakMemory) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "ASan's shadow memory and quarantine distort the RSS";
#endif
  for (const auto& [agents, steps] :
       {std::pair{20, 100}, std::pair{40, 200}, std::pair{60, 300}}) {
    Scenario s = Generated(agents, steps);
    const double estimate =
        static_cast<double>(EstimateMemory(s.problem, s.solver).total);
    const double measured =
        static_cast<double>(MeasuredSolveBytes(agents, steps, 2));
    ASSERT_GT(measured, 0.0);
    std::printf("%dx%d: estimate %.1f MiB, measured %.1f MiB, ratio %.2f\n",
                agents, steps, estimate / 1048576.0, measured / 1048576.0,
                estimate / measured);
    EXPECT_GT(estimate, 0.3 * measured) << agents << "x" << steps;
    EXPECT_LT(estimate, 3.0 * measured) << agents << "x" << steps;
  }
}

}  // namespace
}  // namespace vigil
