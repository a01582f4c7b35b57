// ReachEllipse: the spheroid is {x : (x-c)^T M^-1 (x-c) <= 1} with
// M = b^2 I + f^2 u u^T (a = budget / 2, f = |p2 - p1| / 2, b^2 = a^2 - f^2,
// u the unit axis); its x-y shadow has matrix P M P^T = b^2 I + f^2 w w^T
// with w = (u_x, u_y), so semi-axes sqrt(b^2 + f^2 |w|^2) along w and b
// across it.
#include "render/reach_ellipse.h"

#include <algorithm>
#include <cmath>

namespace vigil::internal {

Ellipse2 ReachEllipse(const Eigen::VectorXd& p1, const Eigen::VectorXd& p2,
                      double budget) {
  const Eigen::VectorXd axis = p2 - p1;
  const double f = 0.5 * axis.norm();
  const double a = std::max(0.5 * budget, f);
  const double b = std::sqrt(std::max(a * a - f * f, 0.0));
  Ellipse2 e;
  e.centre = 0.5 * (p1 + p2).head<2>();
  const Eigen::Vector2d w = f > 0.0
                                ? Eigen::Vector2d(axis.head<2>() / (2.0 * f))
                                : Eigen::Vector2d::Zero();
  const double s = w.norm();
  e.rx = std::sqrt(b * b + f * f * s * s);
  e.ry = b;
  e.angle = s > 0.0 ? std::atan2(w.y(), w.x()) : 0.0;
  return e;
}

}  // namespace vigil::internal
