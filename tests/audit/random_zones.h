// Random convex zones and brute-force samples of their closures, for the
// audit tests: the reference the exact geometry is checked against.
#ifndef VIGIL_TESTS_AUDIT_RANDOM_ZONES_H_
#define VIGIL_TESTS_AUDIT_RANDOM_ZONES_H_

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "vigil/geometry.h"

namespace vigil::testing {

inline Eigen::VectorXd RandomPoint(std::mt19937& rng, int dim, double lo,
                                   double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  Eigen::VectorXd p(dim);
  for (int i = 0; i < dim; ++i) p[i] = u(rng);
  return p;
}

inline Eigen::VectorXd RandomDirection(std::mt19937& rng, int dim) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::VectorXd d(dim);
  do {
    for (int i = 0; i < dim; ++i) d[i] = g(rng);
  } while (d.norm() < 1e-3);
  return d.normalized();
}

// A bounded convex polygon (2-D) or polytope (3-D) around `centre`: tangent
// half-spaces to a sphere of radius in [0.5, 3] at random directions, plus
// a simplex's directions (rotated at random) so that it is bounded.
inline ConvexZone RandomBoundedZone(std::mt19937& rng, int dim,
                                    const Eigen::VectorXd& centre) {
  std::uniform_real_distribution<double> radius(0.5, 3.0);
  std::uniform_int_distribution<int> extra(0, dim == 2 ? 5 : 9);
  std::vector<Eigen::VectorXd> normals;
  // Simplex directions: sum to zero, so they positively span the space.
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(dim);
  for (int i = 0; i < dim; ++i) {
    normals.push_back(RandomDirection(rng, dim));
    sum += normals.back();
  }
  normals.push_back(-sum.normalized());
  if (sum.norm() < 1e-3) normals.back() = RandomDirection(rng, dim);
  for (int i = extra(rng); i > 0; --i) {
    normals.push_back(RandomDirection(rng, dim));
  }
  std::vector<double> offsets;
  for (auto& n : normals) {
    n.normalize();
    offsets.push_back(n.dot(centre) + radius(rng));
  }
  return ConvexZone::Halfspaces(normals, offsets);
}

// An unbounded zone through a point near `centre`: 1 to dim + 1 random
// half-spaces whose planes pass within 1 m of it (a half-space, a wedge, a
// strip, a trihedral cone, ...), nonempty since `centre` is inside.
inline ConvexZone RandomUnboundedZone(std::mt19937& rng, int dim,
                                      const Eigen::VectorXd& centre) {
  std::uniform_int_distribution<int> count(1, dim);
  std::uniform_real_distribution<double> slack(0.05, 1.0);
  std::vector<Eigen::VectorXd> normals;
  std::vector<double> offsets;
  const int faces = count(rng);
  const Eigen::VectorXd axis = RandomDirection(rng, dim);
  for (int k = 0; k < faces; ++k) {
    // Normals within 80 degrees of `axis`: a pointed or flat cone, never
    // bounded (every normal has a positive component along `axis`).
    Eigen::VectorXd n = axis + 0.8 * RandomDirection(rng, dim);
    n.normalize();
    normals.push_back(n);
    offsets.push_back(n.dot(centre) + slack(rng));
  }
  return ConvexZone::Halfspaces(normals, offsets);
}

// Distance along the ray c + t dir (dir unit) to the zone's boundary, for
// c inside; +infinity when the ray never leaves.
inline double RayExit(const ConvexZone& zone, const Eigen::VectorXd& c,
                      const Eigen::VectorXd& dir) {
  double t = std::numeric_limits<double>::infinity();
  for (int k = 0; k < zone.num_faces(); ++k) {
    const double along = zone.normals()[k].dot(dir);
    if (along > 0.0) {
      t = std::min(t, (zone.offsets()[k] - zone.normals()[k].dot(c)) / along);
    }
  }
  return t;
}

// Brute-force min over samples of the closed zone of |x - p1| + |x - p2|:
// points of the boundary hit by `rays` rays cast from `inside` (uniform
// directions; capped at `reach`), `interior` uniform points of the box
// inside +- reach that lie in the zone, rays zooming in on the best
// boundary sample, and 1001 points of the segment p1p2
// that lie in the zone.
inline double SampledDetour(const ConvexZone& zone, const Eigen::VectorXd& p1,
                            const Eigen::VectorXd& p2,
                            const Eigen::VectorXd& inside, double reach,
                            int rays, int interior, std::mt19937& rng) {
  const int dim = zone.dimension();
  auto f = [&](const Eigen::VectorXd& x) {
    return (x - p1).norm() + (x - p2).norm();
  };
  double best = std::numeric_limits<double>::infinity();
  Eigen::VectorXd dir(dim), x(dim), best_dir;
  for (int r = 0; r < rays; ++r) {
    if (dim == 2) {
      const double angle = 2.0 * std::numbers::pi * (r + 0.5) / rays;
      dir << std::cos(angle), std::sin(angle);
    } else {
      // Fibonacci sphere: near-uniform directions.
      const double z = 1.0 - 2.0 * (r + 0.5) / rays;
      const double phi = r * std::numbers::pi * (3.0 - std::sqrt(5.0));
      const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
      dir << s * std::cos(phi), s * std::sin(phi), z;
    }
    const double t = RayExit(zone, inside, dir);
    if (t <= reach && f(inside + t * dir) < best) {
      best = f(inside + t * dir);
      best_dir = dir;
    }
  }
  // Zoom: rays in ever narrower cones around the best direction so far.
  std::normal_distribution<double> g(0.0, 1.0);
  for (double width = 0.05; width > 1e-4 && best_dir.size() > 0;
       width *= 0.25) {
    const Eigen::VectorXd centre_dir = best_dir;
    for (int r = 0; r < 3000; ++r) {
      for (int i = 0; i < dim; ++i) dir[i] = centre_dir[i] + width * g(rng);
      dir.normalize();
      const double t = RayExit(zone, inside, dir);
      if (t <= reach && f(inside + t * dir) < best) {
        best = f(inside + t * dir);
        best_dir = dir;
      }
    }
  }
  for (int i = 0; i < interior; ++i) {
    x = inside + RandomPoint(rng, dim, -reach, reach);
    if (zone.Depth(x) >= 0.0) best = std::min(best, f(x));
  }
  for (int i = 0; i <= 1000; ++i) {
    x = p1 + (i / 1000.0) * (p2 - p1);
    if (zone.Depth(x) >= 0.0) best = std::min(best, f(x));
  }
  return best;
}

}  // namespace vigil::testing

#endif  // VIGIL_TESTS_AUDIT_RANDOM_ZONES_H_
