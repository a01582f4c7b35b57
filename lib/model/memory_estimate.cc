// EstimateMemory: the solver's working set predicted from the problem's
// structure.  The byte counts per item follow the solver's data structures
// (lib/solver: StackedJacobian, NormalMatrix, QStepSolver's two
// PointEvaluations, Admm's vectors) and the information filter's events
// (lib/objective/information_filter.h); keep them in step when those change.
#include "vigil/memory_estimate.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <vector>

#include "vigil/information_objective.h"

namespace vigil {
namespace {

constexpr std::int64_t kDouble = 8, kInt = 4;

// Evaluations alive at once in the q-step: the current one and a trial.
constexpr std::int64_t kEvaluations = 2;

// What the Jacobian and the normal matrix see of the terms.
struct TermCounts {
  std::int64_t rows = 0, terms = 0, stencil_coordinates = 0;
  std::int64_t nonzeros = 0, columns = 0;
  std::int64_t pairs = 0;  // entries k (k + 1) / 2 of the terms' blocks
  // Pairs of distinct free positions that share a term, except an agent's
  // consecutive steps, which every travel bound already couples (counted
  // once per agent and step instead): the normal matrix's off-diagonal
  // blocks, merged where it matters most.
  std::int64_t position_pairs = 0;
};

// Adds f's terms.  `scratch` holds one term's free positions (no
// allocation once it has grown to the widest stencil).
void CountTerms(const Problem& problem, const StencilFunction& f,
                std::vector<std::int64_t>* scratch, TermCounts* counts) {
  const std::int64_t m = problem.dimension();
  const std::int64_t steps = problem.horizon() + 1;
  for (int t = 0; t < f.num_terms(); ++t) {
    scratch->clear();
    for (const PositionRef& p : f.term_stencil(t)) {
      if (!problem.IsFixed(p.agent, p.step)) {
        scratch->push_back(p.agent * steps + p.step);
      }
    }
    std::sort(scratch->begin(), scratch->end());
    scratch->erase(std::unique(scratch->begin(), scratch->end()),
                   scratch->end());
    const std::int64_t k = m * static_cast<std::int64_t>(scratch->size());
    for (size_t i = 0; i < scratch->size(); ++i) {
      for (size_t j = i + 1; j < scratch->size(); ++j) {
        const std::int64_t a = (*scratch)[i], b = (*scratch)[j];
        const bool consecutive = b == a + 1 && a / steps == b / steps;
        counts->position_pairs += consecutive ? 0 : 1;
      }
    }
    const std::int64_t rows = f.term_rows(t);
    counts->rows += rows;
    counts->terms += 1;
    counts->stencil_coordinates +=
        static_cast<std::int64_t>(f.term_stencil(t).size()) * m;
    counts->nonzeros += rows * k;
    counts->columns += k;
    counts->pairs += k * (k + 1) / 2;
  }
}

// The bytes of c's term lists in the solver's copy of the problem: 0 when
// the copy shares c (Clone() is null: its terms never change).
std::int64_t SolverCopyBytes(const Constraint& c) {
  const std::unique_ptr<Constraint> copy = c.Clone();
  if (copy == nullptr) return 0;
  std::int64_t stencil = 0;
  for (int t = 0; t < copy->num_terms(); ++t) {
    stencil += static_cast<std::int64_t>(copy->term_stencil(t).size());
  }
  const std::int64_t offsets = 2 * (copy->num_terms() + 1);  // stencil, rows
  return stencil * static_cast<std::int64_t>(sizeof(PositionRef)) +
         offsets * kInt;
}

// Map locations within the sensor range of a position, on average: all of
// them without a range; else the share of the map's box that the range's
// ball covers (an upper estimate near the map's edges).
double LocationsInRange(const InformationObjective& info) {
  const auto& locations = info.locations();
  const double count = static_cast<double>(locations.size());
  const auto& options = info.options();
  if (!options.sensor_range || locations.empty()) return count;
  const int m = info.dimension();
  Eigen::VectorXd lo = locations[0], hi = locations[0];
  for (const Eigen::VectorXd& c : locations) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  const double cell = options.grid ? options.grid->spacing : 0.0;
  double box = 1.0;
  for (int d = 0; d < m; ++d) box *= hi[d] - lo[d] + cell;
  if (!(box > 0.0)) return count;
  const double r = *options.sensor_range;
  const double ball = m == 2 ? std::numbers::pi * r * r
                             : 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return std::min(count, count * ball / box);
}

std::int64_t ObjectiveBytes(const Problem& problem,
                            const SolverOptions& options,
                            std::int64_t* events) {
  const InformationObjective* info = problem.information();
  *events = 0;
  if (info == nullptr) return 0;
  const auto& o = info->options();
  const std::int64_t steps =
      std::max(0, problem.horizon() - 1 + (o.measure_start ? 1 : 0) +
                      (o.measure_goal ? 1 : 0));
  const std::int64_t positions = problem.num_agents() * steps;
  const std::int64_t locations =
      static_cast<std::int64_t>(info->locations().size());
  *events = static_cast<std::int64_t>(
      std::ceil(static_cast<double>(positions) * LocationsInRange(*info)));
  // loc (int), dinfo, aux and, for the joint reverse with curvature, B.
  const std::int64_t per_event =
      kInt + 2 * kDouble + (o.fusion == Fusion::kJoint ? kDouble : 0);
  // Per chunk of threads: value, slope (double), last, stamp (int).
  const std::int64_t chunks = std::max(1, options.num_threads);
  const std::int64_t m = problem.dimension();
  const std::int64_t curvature = kEvaluations * problem.num_agents() *
                                 (problem.horizon() + 1) * m * m * kDouble;
  return *events * per_event + (positions + 1) * 8 +
         chunks * locations * (2 * kDouble + 2 * kInt) +
         2 * locations * kDouble + curvature;
}

// q, the trial q, the last finite iterate; per variable: the gradients
// of two evaluations, the trajectory-layout gradient, step, H step, x.
std::int64_t TrajectoryBytes(std::int64_t positions, std::int64_t m,
                             std::int64_t n) {
  return 3 * positions * m * kDouble + (2 * kEvaluations + 4) * n * kDouble;
}

// Admm: z, z_prev, u, target, previous primal; per evaluation: values,
// residual, penalty gradient; the detector's and meter's copies.
std::int64_t AdmmBytes(std::int64_t rows) {
  return (5 + 3 * kEvaluations + 3) * rows * kDouble;
}

}  // namespace

MemoryEstimate EstimateMemory(const Problem& problem,
                              const SolverOptions& options) {
  MemoryEstimate e;
  const std::int64_t m = problem.dimension();
  const std::int64_t n = problem.num_variables();
  const std::int64_t positions =
      static_cast<std::int64_t>(problem.num_agents()) * (problem.horizon() + 1);
  e.num_variables = n;

  TermCounts counts;
  std::vector<std::int64_t> scratch;
  for (int c = 0; c < problem.num_constraints(); ++c) {
    const Constraint& constraint = problem.constraint(c);
    CountTerms(problem, constraint, &scratch, &counts);
    e.admm_rows += constraint.separable() ? constraint.num_rows() : 1;
    e.solver_copy += SolverCopyBytes(constraint);
  }
  for (int i = 0; i < problem.num_objective_terms(); ++i) {
    if (const StencilFunction* r = problem.objective_term(i).residuals()) {
      CountTerms(problem, *r, &scratch, &counts);
    }
  }
  e.jacobian_rows = counts.rows;
  e.jacobian_nonzeros = counts.nonzeros;

  e.trajectory = TrajectoryBytes(positions, m, n);
  e.admm_vectors = AdmmBytes(e.admm_rows);
  // Pattern (row_ptr, column_index), values and D per evaluation, terms.
  e.jacobian = (counts.rows + 1) * kInt + counts.nonzeros * kInt +
               kEvaluations * (counts.nonzeros + counts.rows) * kDouble +
               counts.terms * 9 * kInt + counts.columns * kInt +
               counts.stencil_coordinates * kInt;
  // Upper triangle: each free position's own block, the blocks of an
  // agent's consecutive free steps, and the other coupled pairs (not
  // merged: an upper bound), at most dense.
  const std::int64_t free_positions = m > 0 ? n / m : 0;
  const std::int64_t own = free_positions * m * (m + 1) / 2;
  std::int64_t consecutive = 0;
  for (int a = 0; a < problem.num_agents(); ++a) {
    for (int t = 0; t < problem.horizon(); ++t) {
      consecutive += !problem.IsFixed(a, t) && !problem.IsFixed(a, t + 1);
    }
  }
  e.normal_nonzeros = std::min(
      own + (consecutive + counts.position_pairs) * m * m, n * (n + 1) / 2);
  // row_index, base and values; pair and curvature offsets; col_ptr and
  // diagonal; the build's per-column lists (twice: vector growth).
  e.normal_matrix = e.normal_nonzeros * (kInt + 2 * kDouble) +
                    (counts.pairs + own) * kInt + 2 * (n + 1) * kInt +
                    2 * (counts.pairs + own) * kInt + n * 3 * kDouble;
  // L's values and row indices, and CHOLMOD's workspace (a few per column).
  const double factor =
      kCholeskyFillBound * static_cast<double>(e.normal_nonzeros);
  e.cholesky_factor = static_cast<std::int64_t>(factor) * (kDouble + kInt) +
                      n * (6 * kDouble + 8 * kInt);
  e.objective = ObjectiveBytes(problem, options, &e.objective_events);
  e.total = e.trajectory + e.admm_vectors + e.jacobian + e.normal_matrix +
            e.cholesky_factor + e.objective + e.solver_copy;
  return e;
}

std::string DescribeBytes(std::int64_t bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  double value = static_cast<double>(bytes);
  int u = 0;
  while (value >= 1024.0 && u < 4) value /= 1024.0, ++u;
  char text[32];
  std::snprintf(text, sizeof(text), u == 0 ? "%.0f %s" : "%.1f %s", value,
                units[u]);
  return text;
}

std::int64_t MinimumSolveBytes(std::int64_t agents, std::int64_t horizon,
                               int dimension, std::int64_t map_locations) {
  const std::int64_t positions = agents * (horizon + 1);
  // Start and goal may be fixed: the free positions are at least the
  // interior ones.
  const std::int64_t free = agents * std::max<std::int64_t>(0, horizon - 1);
  // The map: its locations (coordinates) and the two per-location vectors
  // of ObjectiveBytes with one thread chunk.
  const std::int64_t map =
      map_locations * (dimension * kDouble + 4 * kDouble + 2 * kInt);
  return TrajectoryBytes(positions, dimension, free * dimension) +
         AdmmBytes(agents * horizon) + map;
}

std::int64_t MachineMemoryBytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return 0;
  std::int64_t bytes = static_cast<std::int64_t>(pages) * page;
  // A process limit (ulimit -v, -d) ends a solve in bad_alloc long before
  // the physical memory would: the smaller of the two is what there is.
  for (const int resource : {RLIMIT_AS, RLIMIT_DATA}) {
    rlimit limit{};
    if (::getrlimit(resource, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
        limit.rlim_cur < static_cast<rlim_t>(bytes)) {
      bytes = static_cast<std::int64_t>(limit.rlim_cur);
    }
  }
  return bytes;
}

std::string MemoryEstimate::Describe() const {
  return "about " + DescribeBytes(total) + " (trajectory " +
         DescribeBytes(trajectory) + ", ADMM vectors " +
         DescribeBytes(admm_vectors) + ", Jacobian " + DescribeBytes(jacobian) +
         ", normal matrix " + DescribeBytes(normal_matrix) +
         ", Cholesky factor " + DescribeBytes(cholesky_factor) +
         ", objective " + DescribeBytes(objective) + ", solver's copy " +
         DescribeBytes(solver_copy) + ")";
}

}  // namespace vigil
