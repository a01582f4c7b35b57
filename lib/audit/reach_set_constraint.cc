// ReachSetConstraint: D_k = shortest detour through zone k (grown), Z_k =
// [budget, inf).  The Jacobian is autodiff of the path length through the
// minimiser x*, held constant (envelope theorem).
#include "vigil/reach_set_constraint.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>

#include "audit/detour_kernel.h"
#include "vigil/autodiff_constraint.h"

namespace vigil {
namespace {

// |v| with a finite derivative at 0 (value 0, derivative e_0: a
// subgradient), where sqrt's Jet derivative would be NaN.
template <int kDim, typename T>
T SafeNorm(const T* v) {
  T r2 = v[0] * v[0];
  for (int i = 1; i < kDim; ++i) r2 += v[i] * v[i];
  double value;
  if constexpr (std::is_same_v<T, double>) {
    value = r2;
  } else {
    value = r2.a;
  }
  if (value <= 0.0) return v[0];
  using std::sqrt;
  return sqrt(r2);
}

// x = [p1, p2].  |x* - p1| + |x* - p2| with x* fixed, or |p1 - p2| when
// x_star is null (the segment meets the zone: D = |p1 - p2| nearby).
template <int kDim>
struct PathThroughFixedPoint {
  const double* x_star;
  template <typename T>
  void operator()(const T* x, T* d) const {
    std::array<T, kDim> a, b;
    if (x_star == nullptr) {
      for (int i = 0; i < kDim; ++i) a[i] = x[i] - x[kDim + i];
      d[0] = SafeNorm<kDim>(a.data());
      return;
    }
    for (int i = 0; i < kDim; ++i) {
      a[i] = x[i] - x_star[i];
      b[i] = x[kDim + i] - x_star[i];
    }
    d[0] = SafeNorm<kDim>(a.data()) + SafeNorm<kDim>(b.data());
  }
};

template <int kDim>
void EvaluateDetour(const ConvexZone& zone, const double* x, double* d,
                    double* jacobian) {
  using Vec = internal::DetourVector<kDim>;
  const internal::DetourSolution<kDim> detour = internal::SolveDetour<kDim>(
      zone, Eigen::Map<const Vec>(x), Eigen::Map<const Vec>(x + kDim));
  const PathThroughFixedPoint<kDim> path{
      detour.on_segment ? nullptr : detour.point.data()};
  AutoDiffEvaluate<2 * kDim, 1>(path, x, d, jacobian);
}

bool IsEmpty(const ConvexZone& zone) {
  const Eigen::VectorXd origin = Eigen::VectorXd::Zero(zone.dimension());
  return !std::isfinite(ShortestDetourThrough(zone, origin, origin).length);
}

}  // namespace

ReachSetConstraint::ReachSetConstraint(std::string name, int dimension,
                                       int agent, int step_from, int step_to,
                                       double max_step,
                                       std::vector<ProtectedZone> zones,
                                       double margin)
    : BuiltinConstraint(
          std::move(name), dimension,
          ReachSetSpec{agent, step_from, step_to, max_step, zones, margin}) {
  const std::string what = "reach constraint '" + this->name() + "': ";
  if (dimension != 2 && dimension != 3) {
    throw ProblemError(what + "dimension must be 2 or 3");
  }
  const std::array<PositionRef, 2> stencil = {PositionRef{agent, step_from},
                                              PositionRef{agent, step_to}};
  for (ProtectedZone& zone : zones) {
    if (zone.zone.dimension() != dimension) {
      throw ProblemError(what + "zone '" + zone.name +
                         "' has another dimension");
    }
    ConvexZone grown = zone.zone.Inflated(margin);
    if (IsEmpty(grown)) continue;
    zones_.push_back(std::move(zone));
    grown_.push_back(std::move(grown));
    AddTerm(stencil, 1);
  }
}

void ReachSetConstraint::EvaluateTerm(int t, const double* x, double* d,
                                      double* jacobian) const {
  if (dimension() == 2) {
    EvaluateDetour<2>(grown_[t], x, d, jacobian);
  } else {
    EvaluateDetour<3>(grown_[t], x, d, jacobian);
  }
}

void ReachSetConstraint::ProjectTerm(int /*t*/, const double* v,
                                     double* z) const {
  z[0] = std::max(v[0], budget());
}

ReachSetConstraint& AddReachSetConstraint(
    Problem* problem, const std::string& name, int agent, int step_from,
    int step_to, const std::vector<ProtectedZone>& zones, double margin) {
  if (agent < 0 || agent >= problem->num_agents()) {
    throw ProblemError("reach constraint '" + name + "': unknown agent " +
                       std::to_string(agent));
  }
  if (step_to > problem->horizon()) {
    throw ProblemError("reach constraint '" + name + "': step_to " +
                       std::to_string(step_to) +
                       " is beyond T = " + std::to_string(problem->horizon()));
  }
  const std::string rule =
      ReachSetSpec{agent, step_from, step_to, problem->max_step(agent),
                   {},    margin}
          .Validate();
  if (!rule.empty()) {
    throw ProblemError("reach constraint '" + name + "': " + rule);
  }
  auto constraint = std::make_unique<ReachSetConstraint>(
      name, problem->dimension(), agent, step_from, step_to,
      problem->max_step(agent), zones, margin);
  ReachSetConstraint& added = *constraint;
  problem->AddConstraint(std::move(constraint));
  return added;
}

}  // namespace vigil
