// The x-y outline of an audit reach set, for figures.
#ifndef VIGIL_RENDER_REACH_ELLIPSE_H_
#define VIGIL_RENDER_REACH_ELLIPSE_H_

#include <Eigen/Core>

namespace vigil::internal {

// An ellipse in the x-y plane: centre, semi-axes and the angle (radians,
// from +x, counter-clockwise) of the first axis.
struct Ellipse2 {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double rx = 0.0, ry = 0.0, angle = 0.0;
};

// {x : |x - p1| + |x - p2| <= budget} projected onto x-y: an ellipse with
// foci p1, p2 and major axis `budget` in 2-D; in 3-D the shadow of the
// prolate spheroid.  A budget below |p2 - p1| (an infeasible gap) is
// raised to it (the segment).
Ellipse2 ReachEllipse(const Eigen::VectorXd& p1, const Eigen::VectorXd& p2,
                      double budget);

}  // namespace vigil::internal

#endif  // VIGIL_RENDER_REACH_ELLIPSE_H_
