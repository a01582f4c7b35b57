// Test helpers: a plain dense reference of the information objective (loops
// over every step and location, one prediction step at a time), random
// instances and finite differences.
#ifndef VIGIL_TESTS_OBJECTIVE_INFORMATION_REFERENCE_H_
#define VIGIL_TESTS_OBJECTIVE_INFORMATION_REFERENCE_H_

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "vigil/information_objective.h"
#include "vigil/trajectory.h"

namespace vigil::testing {

// K G(|c - x|^2) as documented in docs/objective.md, written from the
// formula with the distance itself (not the production code's form).
inline double ReferenceFootprint(const InformationOptions& o,
                                 const Eigen::VectorXd& c, const double* x) {
  double d2 = 0.0;
  for (int k = 0; k < c.size(); ++k) d2 += (c[k] - x[k]) * (c[k] - x[k]);
  double taper = 1.0;
  if (o.sensor_range) {
    const double r = *o.sensor_range, d = std::sqrt(d2);
    if (d >= r) return 0.0;
    if (d > 0.8 * r) {
      const double t = (r * r - d * d) / (r * r - 0.64 * r * r);
      taper = t * t * t * (10.0 - 15.0 * t + 6.0 * t * t);
    }
  }
  return o.gain * std::exp(-d2 / (2.0 * o.sigma * o.sigma)) * taper;
}

// Y_T by the recursion Y_j = Y_{j-1} / (1 + q Y_{j-1}) + I_j over every
// measured step j = j0..j1 and every location.
inline std::vector<double> ReferenceMap(
    const InformationOptions& o, const std::vector<Eigen::VectorXd>& locs,
    const Trajectory& q) {
  const int n_loc = static_cast<int>(locs.size());
  const int j0 = o.measure_start ? 0 : 1;
  const int j1 = o.measure_goal ? q.horizon() : q.horizon() - 1;
  std::vector<double> total(n_loc, 0.0);
  const bool joint = o.fusion == Fusion::kJoint;
  const int filters = joint ? 1 : q.num_agents();
  for (int f = 0; f < filters; ++f) {
    std::vector<double> y(n_loc, 0.0);
    for (int j = j0; j <= j1; ++j) {
      for (int l = 0; l < n_loc; ++l) {
        double info = 0.0;
        for (int a = 0; a < q.num_agents(); ++a) {
          if (joint || a == f)
            info += ReferenceFootprint(o, locs[l], q.at(a, j));
        }
        y[l] = y[l] / (1.0 + o.process_noise * y[l]) + info;
      }
    }
    for (int l = 0; l < n_loc; ++l) total[l] += y[l];
  }
  return total;
}

// (weight / beta) log sum exp(-beta Y), computed directly.
inline double ReferenceCost(const InformationOptions& o,
                            const std::vector<double>& y) {
  double sum = 0.0;
  for (double v : y) sum += std::exp(-o.softmin_temperature * v);
  return o.weight / o.softmin_temperature * std::log(sum);
}

struct Instance {
  InformationOptions options;
  Trajectory q;
};

// A random instance: 1-3 agents, short horizon, a small grid or an
// explicit cloud of locations, positions spread over (and beyond) the map.
inline Instance RandomInstance(std::mt19937& rng, int dim, Fusion fusion,
                               bool with_range) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto uniform = [&](double a, double b) { return a + (b - a) * unit(rng); };
  Instance inst;
  InformationOptions& o = inst.options;
  o.fusion = fusion;
  o.sigma = uniform(0.6, 1.5);
  o.gain = uniform(0.5, 2.0);
  o.process_noise = uniform(0.01, 0.3);
  o.softmin_temperature = uniform(0.5, 2.0);
  o.weight = uniform(0.5, 2.0);
  o.measure_start = unit(rng) < 0.5;
  o.measure_goal = unit(rng) < 0.5;
  if (with_range) o.sensor_range = uniform(1.2, 2.5);
  const double side = dim == 2 ? 4.0 : 2.0;
  if (unit(rng) < 0.5) {
    o.grid = MapGrid{Eigen::VectorXd::Zero(dim),
                     Eigen::VectorXd::Constant(dim, side), 1.0};
  } else {
    for (int l = 0; l < 20; ++l) {
      Eigen::VectorXd c(dim);
      for (int d = 0; d < dim; ++d) c[d] = uniform(0.0, side);
      o.locations.push_back(c);
    }
  }
  const int agents = 1 + static_cast<int>(rng() % 3);
  const int horizon = 3 + static_cast<int>(rng() % 6);
  inst.q = Trajectory(agents, horizon, dim);
  for (double& v : inst.q.data()) v = uniform(-0.5, side + 0.5);
  return inst;
}

// Central differences of f at x over every coordinate.
inline std::vector<double> CentralDifferences(
    const std::function<double(const std::vector<double>&)>& f,
    std::vector<double> x, double h) {
  std::vector<double> g(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    const double xi = x[i];
    x[i] = xi + h;
    const double fp = f(x);
    x[i] = xi - h;
    const double fm = f(x);
    x[i] = xi;
    g[i] = (fp - fm) / (2.0 * h);
  }
  return g;
}

}  // namespace vigil::testing

#endif  // VIGIL_TESTS_OBJECTIVE_INFORMATION_REFERENCE_H_
