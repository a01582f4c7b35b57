#include "audit/observation_schedule.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace vigil::internal {
namespace {

double Distance(const Trajectory& q, int a, int b, int step) {
  const double* pa = q.at(a, step);
  const double* pb = q.at(b, step);
  double sum = 0.0;
  for (int i = 0; i < q.dimension(); ++i) {
    sum += (pa[i] - pb[i]) * (pa[i] - pb[i]);
  }
  return std::sqrt(sum);
}

// Sort key: the first coordinate, +infinity for a non-finite position (so
// the order stays strict-weak and such agents sort last, unobserved).
double SweepKey(const Trajectory& q, int a, int step) {
  const double* p = q.at(a, step);
  for (int i = 0; i < q.dimension(); ++i) {
    if (!std::isfinite(p[i])) return INFINITY;
  }
  return p[0];
}

// Marks seen[a] for every agent with another agent within `distance`.
void MarkObservedAtStep(const Trajectory& q, int step, double distance,
                        std::vector<int>* order, std::vector<double>* keys,
                        std::vector<unsigned char>* seen) {
  const int n = q.num_agents();
  for (int a = 0; a < n; ++a) (*keys)[a] = SweepKey(q, a, step);
  std::iota(order->begin(), order->end(), 0);
  std::sort(order->begin(), order->end(),
            [&](int a, int b) { return (*keys)[a] < (*keys)[b]; });
  std::fill(seen->begin(), seen->end(), 0);
  for (int i = 0; i < n; ++i) {
    const int a = (*order)[i];
    const double xa = (*keys)[a];
    if (!std::isfinite(xa)) break;
    for (int k = i + 1; k < n; ++k) {
      const int b = (*order)[k];
      if (!((*keys)[b] - xa <= distance)) break;
      if (Distance(q, a, b, step) <= distance) (*seen)[a] = (*seen)[b] = 1;
    }
  }
}

}  // namespace

std::vector<std::vector<int>> ObservedSteps(
    const Trajectory& q, const ObservationModel& observation) {
  const int n = q.num_agents(), horizon = q.horizon();
  std::vector<std::vector<int>> steps(n);
  std::vector<int> order(n);
  std::vector<double> keys(n);
  std::vector<unsigned char> seen(n);
  for (int j = 0; j <= horizon; ++j) {
    MarkObservedAtStep(q, j, observation.distance, &order, &keys, &seen);
    const bool checkpoint = (j == 0 && observation.start_checkpoint) ||
                            (j == horizon && observation.goal_checkpoint);
    for (int a = 0; a < n; ++a) {
      if (seen[a] || checkpoint) steps[a].push_back(j);
    }
  }
  return steps;
}

}  // namespace vigil::internal
