#include "trajectory_nlp.h"

#include <Eigen/LU>
#include <IpDenseVector.hpp>
#include <IpIpoptCalculatedQuantities.hpp>
#include <IpIpoptData.hpp>
#include <IpIteratesVector.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "vigil/constraints.h"

namespace vigil::bench {
namespace {

// IPOPT's default nlp_upper_bound_inf: bounds beyond it are "no bound".
constexpr double kNoBound = 1e19;

double SquaredDistance(const double* p, const double* q, int dimension) {
  double sum = 0.0;
  for (int c = 0; c < dimension; ++c) sum += (p[c] - q[c]) * (p[c] - q[c]);
  return sum;
}

double Dot(const double* p, const double* q, int dimension) {
  double sum = 0.0;
  for (int c = 0; c < dimension; ++c) sum += p[c] * q[c];
  return sum;
}

// Closest point to the origin on the segment from p to q (m-vectors).
std::array<double, 3> ClosestToOrigin(const double* p, const double* q,
                                      int dimension) {
  std::array<double, 3> d{}, out{};
  for (int c = 0; c < dimension; ++c) d[c] = q[c] - p[c];
  const double dd = Dot(d.data(), d.data(), dimension);
  const double t =
      dd > 0.0 ? std::clamp(-Dot(p, d.data(), dimension) / dd, 0.0, 1.0) : 0.0;
  for (int c = 0; c < dimension; ++c) out[c] = p[c] + t * d[c];
  return out;
}

// Distance from `point` to the segment p -> q.
double SegmentDistance(const double* p, const double* q, const double* point,
                       int dimension) {
  std::array<double, 3> a{}, b{};
  for (int c = 0; c < dimension; ++c) {
    a[c] = p[c] - point[c];
    b[c] = q[c] - point[c];
  }
  const std::array<double, 3> x =
      ClosestToOrigin(a.data(), b.data(), dimension);
  return std::sqrt(Dot(x.data(), x.data(), dimension));
}

// A ball that contains a bounded zone: the centroid of its vertices and the
// farthest vertex.  Vertices are the points where `dimension` faces meet
// inside every other face; the zone is clipped to a large box first, so a
// vertex on the box means the zone is unbounded (no ball).
struct Ball {
  std::array<double, 3> center{};
  double radius = 0.0;
};

std::optional<Ball> BoundingBall(const ConvexZone& zone) {
  const int m = zone.dimension();
  constexpr double kFar = 1e6;
  std::vector<Eigen::VectorXd> normals = zone.normals();
  std::vector<double> offsets = zone.offsets();
  for (int c = 0; c < m; ++c) {
    for (const double sign : {1.0, -1.0}) {
      normals.push_back(sign * Eigen::VectorXd::Unit(m, c));
      offsets.push_back(kFar);
    }
  }
  const int f = static_cast<int>(normals.size());
  std::vector<Eigen::VectorXd> vertices;
  std::vector<int> pick(m);
  for (pick[0] = 0; pick[0] < f; ++pick[0]) {
    for (pick[1] = pick[0] + 1; pick[1] < f; ++pick[1]) {
      for (int k2 = (m == 3 ? pick[1] + 1 : 0); k2 < (m == 3 ? f : 1); ++k2) {
        if (m == 3) pick[2] = k2;
        Eigen::MatrixXd a(m, m);
        Eigen::VectorXd b(m);
        for (int r = 0; r < m; ++r) {
          a.row(r) = normals[pick[r]].transpose();
          b[r] = offsets[pick[r]];
        }
        Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
        if (!lu.isInvertible()) continue;
        const Eigen::VectorXd v = lu.solve(b);
        bool inside = true;
        for (int k = 0; k < f && inside; ++k) {
          inside = normals[k].dot(v) <= offsets[k] + 1e-9 * (1.0 + kFar);
        }
        if (!inside) continue;
        if (v.cwiseAbs().maxCoeff() > 0.5 * kFar) return std::nullopt;
        vertices.push_back(v);
      }
    }
  }
  if (vertices.empty()) return std::nullopt;
  Eigen::VectorXd center = Eigen::VectorXd::Zero(m);
  for (const Eigen::VectorXd& v : vertices) center += v;
  center /= static_cast<double>(vertices.size());
  Ball ball;
  for (const Eigen::VectorXd& v : vertices) {
    ball.radius = std::max(ball.radius, (v - center).norm());
  }
  for (int c = 0; c < m; ++c) ball.center[c] = center[c];
  return ball;
}

// The step of the window where the guide's two agents are closest
// (earliest on ties), or the window's middle.
int MeetingStep(const MeetingConstraint& meeting, const Trajectory& guide,
                bool pin_closest) {
  const StepWindow w = meeting.window();
  if (!pin_closest) return (w.first + w.last) / 2;
  int best = w.first;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int j = w.first; j <= w.last; ++j) {
    const double d =
        SquaredDistance(guide.at(meeting.agent_a(), j),
                        guide.at(meeting.agent_b(), j), guide.dimension());
    if (d < best_distance) best = j, best_distance = d;
  }
  return best;
}

}  // namespace

double Cost(const Problem& problem, const Trajectory& q) {
  double f = 0.0;
  for (int i = 0; i < problem.num_objective_terms(); ++i) {
    f += problem.objective_term(i).Evaluate(q, nullptr);
  }
  return f;
}

TrajectoryNlp::TrajectoryNlp(const Problem& problem, const Trajectory& start,
                             double match_objective, double match_violation,
                             const Trajectory* guide)
    : problem_(&problem),
      dimension_(problem.dimension()),
      offsets_(problem.num_variables()),
      smallest_radius_(std::numeric_limits<double>::infinity()),
      q_(start),
      match_objective_(match_objective),
      match_violation_(match_violation) {
  if (!q_.SameShape(problem.NewTrajectory())) {
    throw std::invalid_argument("TrajectoryNlp: start has the wrong shape");
  }
  problem.ApplyFixedPositions(&q_);
  iterate_ = q_;
  best_point_ = q_;
  gradient_.assign(q_.data().size(), 0.0);
  for (int a = 0; a < problem.num_agents(); ++a) {
    for (int j = 0; j <= problem.horizon(); ++j) {
      const int k = problem.VariableIndex(a, j);
      for (int c = 0; k >= 0 && c < dimension_; ++c) {
        offsets_[k + c] = q_.Offset(a, j) + c;
      }
    }
  }
  if (guide != nullptr && !guide->SameShape(q_)) {
    throw std::invalid_argument("TrajectoryNlp: guide has the wrong shape");
  }
  Trajectory fixed_guide = guide != nullptr ? *guide : q_;
  problem.ApplyFixedPositions(&fixed_guide);
  BuildVariableBounds();
  BuildRows(fixed_guide, guide != nullptr);
}

void TrajectoryNlp::AddRow(End a, End b, Row row) {
  row.var_a = problem_->VariableIndex(a.agent, a.step);
  row.var_b = problem_->VariableIndex(b.agent, b.step);
  if (row.var_a < 0 && row.var_b < 0) return;  // data, not a constraint
  row.a = q_.Offset(a.agent, a.step);
  row.b = q_.Offset(b.agent, b.step);
  rows_.push_back(row);
  num_jacobian_entries_ += dimension_ * ((row.var_a >= 0) + (row.var_b >= 0));
  if (row.quadratic) {
    const double r2 = row.upper < kNoBound ? row.upper : row.lower;
    smallest_radius_ = std::min(smallest_radius_, std::sqrt(r2));
  }
}

void TrajectoryNlp::AddAnchoredRow(End a, const double* point, Row row) {
  row.var_a = problem_->VariableIndex(a.agent, a.step);
  if (row.var_a < 0) return;  // data, not a constraint
  row.var_b = -1;
  row.a = q_.Offset(a.agent, a.step);
  row.b = anchors_.size();
  row.b_is_anchor = true;
  anchors_.insert(anchors_.end(), point, point + dimension_);
  rows_.push_back(row);
  num_jacobian_entries_ += dimension_;
  if (row.quadratic) {
    const double r2 = row.upper < kNoBound ? row.upper : row.lower;
    smallest_radius_ = std::min(smallest_radius_, std::sqrt(r2));
  }
}

// |a - b| <= radius (b a point when `point` is given); radius 0 as the
// linear equalities a = b, whose constraint gradients do not vanish there.
void TrajectoryNlp::AddWithin(End a, End b, const double* point,
                              double radius) {
  std::vector<Row> rows;
  if (radius > 0.0) {
    rows.push_back({.lower = -kNoBound, .upper = radius * radius});
  } else {
    for (int c = 0; c < dimension_; ++c) {
      Row row{.quadratic = false, .lower = 0.0, .upper = 0.0};
      row.normal[c] = 1.0;
      rows.push_back(row);
    }
  }
  for (const Row& row : rows) {
    if (point != nullptr) {
      AddAnchoredRow(a, point, row);
    } else {
      AddRow(a, b, row);
    }
  }
}

void TrajectoryNlp::BuildRows(const Trajectory& guide, bool pin_closest) {
  for (int i = 0; i < problem_->num_constraints(); ++i) {
    current_constraint_ = i;
    const Constraint& constraint = problem_->constraint(i);
    if (const auto* travel =
            dynamic_cast<const TravelBoundConstraint*>(&constraint)) {
      const int a = travel->agent();
      const double v = travel->max_step();
      for (int j = 1; j <= problem_->horizon(); ++j) {
        AddRow({a, j - 1}, {a, j}, {.lower = -kNoBound, .upper = v * v});
      }
    } else if (const auto* meeting =
                   dynamic_cast<const MeetingConstraint*>(&constraint)) {
      const int step = MeetingStep(*meeting, guide, pin_closest);
      AddWithin({meeting->agent_a(), step}, {meeting->agent_b(), step}, nullptr,
                meeting->distance());
    } else if (const auto* waypoint =
                   dynamic_cast<const WaypointConstraint*>(&constraint)) {
      AddWaypointRows(*waypoint, guide, pin_closest);
    } else if (const auto* zone =
                   dynamic_cast<const ZoneConstraint*>(&constraint)) {
      AddZoneRows(*zone, guide);
    } else if (const auto* separation =
                   dynamic_cast<const SeparationConstraint*>(&constraint)) {
      AddSeparationRows(*separation, guide);
    } else if (dynamic_cast<const BoundsConstraint*>(&constraint) == nullptr) {
      throw std::invalid_argument("TrajectoryNlp: no smooth form for " +
                                  constraint.type() + " constraint " +
                                  constraint.name());
    }
  }
}

// Pinned to the window position closest to the point in the guide, or to
// the middle step and the agent closest there.
void TrajectoryNlp::AddWaypointRows(const WaypointConstraint& waypoint,
                                    const Trajectory& guide, bool pin_closest) {
  const StepWindow w = waypoint.window();
  const double* point = waypoint.point().data();
  const int first = pin_closest ? w.first : (w.first + w.last) / 2;
  const int last = pin_closest ? w.last : first;
  End best{waypoint.agents().front(), first};
  double best_distance = std::numeric_limits<double>::infinity();
  for (const int a : waypoint.agents()) {
    for (int j = first; j <= last; ++j) {
      const double d = SquaredDistance(guide.at(a, j), point, dimension_);
      if (d < best_distance) best = {a, j}, best_distance = d;
    }
  }
  AddWithin(best, best, point, waypoint.radius());
}

// Each unit (segment or position) of an agent either has both ends outside
// a ball round the zone grown by its margin, grown again so that a segment
// of length <= max_step between two points outside it misses the zone
// (R^2 + (v / 2)^2), when the guide keeps the unit a step away from that
// ball; or both ends outside one face of the grown zone.  The faces of a run
// of consecutive such units are a route round the zone: they maximise the
// guide's clearance summed over the run (capped at a step), and consecutive
// faces must be compatible, i.e. their outsides must meet (two parallel
// opposite faces of a slab or box do not), so that the shared position
// has somewhere to be.  A face whose outside misses the keep-in box is no
// way out and is never chosen.
void TrajectoryNlp::AddZoneRows(const ZoneConstraint& constraint,
                                const Trajectory& guide) {
  const ConvexZone zone =
      constraint.zone().Inflated(constraint.options().margin);
  const bool segments = constraint.options().segments;
  const std::optional<Ball> ball = BoundingBall(zone);
  const int units = problem_->horizon() + (segments ? 0 : 1);
  const int faces = zone.num_faces();
  std::vector<bool> usable(faces);
  for (int k = 0; k < faces; ++k) {
    usable[k] = FaceReachable(zone.normals()[k], zone.offsets()[k]);
  }
  auto compatible = [&](int f, int g) {
    const bool opposite =
        zone.normals()[f].dot(zone.normals()[g]) < -1.0 + 1e-9;
    return f == g || !opposite || zone.offsets()[f] + zone.offsets()[g] <= 0;
  };
  for (int a = 0; a < problem_->num_agents(); ++a) {
    const double v = problem_->max_step(a);
    const double cap = std::isfinite(v) ? v : 1.0;
    auto steps = [&](int u) {
      return segments ? std::vector<int>{u, u + 1} : std::vector<int>{u};
    };
    // Far units take the ball form; the others are routed below.
    std::vector<bool> far(units, false);
    if (ball && (!segments || std::isfinite(v))) {
      const double grown =
          std::sqrt(ball->radius * ball->radius + (segments ? v * v / 4 : 0.0));
      for (int u = 0; u < units; ++u) {
        const double distance =
            segments ? SegmentDistance(guide.at(a, u), guide.at(a, u + 1),
                                       ball->center.data(), dimension_)
                     : std::sqrt(SquaredDistance(
                           guide.at(a, u), ball->center.data(), dimension_));
        far[u] = distance >= grown + (std::isfinite(v) ? v : 0.0);
        if (!far[u]) continue;
        for (const int j : steps(u)) {
          if (position_rows_.insert({current_constraint_, a, j, -1}).second) {
            AddAnchoredRow({a, j}, ball->center.data(),
                           {.lower = grown * grown, .upper = kNoBound});
          }
        }
      }
    }
    // value[u][f]: best capped clearance of the run up to unit u ending on
    // face f; from[u][f] the face of unit u - 1 on that best route.
    constexpr double kNone = -std::numeric_limits<double>::infinity();
    std::vector<std::vector<double>> value(units,
                                           std::vector<double>(faces, kNone));
    std::vector<std::vector<int>> from(units, std::vector<int>(faces, -1));
    for (int u = 0; u < units; ++u) {
      if (far[u]) continue;
      for (int f = 0; f < faces; ++f) {
        if (!usable[f]) continue;
        double clearance = kNone;
        for (const int j : steps(u)) {
          const double c =
              Dot(zone.normals()[f].data(), guide.at(a, j), dimension_) -
              zone.offsets()[f];
          clearance = clearance == kNone ? c : std::min(clearance, c);
        }
        double before = 0.0;
        if (u > 0 && !far[u - 1]) {
          before = kNone;
          for (int g = 0; g < faces; ++g) {
            if (value[u - 1][g] > before && compatible(g, f)) {
              before = value[u - 1][g], from[u][f] = g;
            }
          }
        }
        if (before != kNone) value[u][f] = before + std::min(clearance, cap);
      }
    }
    // Back from the end of each run, adding the rows of the chosen faces.
    for (int u = units - 1; u >= 0; --u) {
      if (far[u] || (u + 1 < units && !far[u + 1])) continue;
      int f =
          static_cast<int>(std::max_element(value[u].begin(), value[u].end()) -
                           value[u].begin());
      for (int w = u; w >= 0 && !far[w] && f >= 0; --w) {
        if (value[w][f] != kNone) AddFaceRows(zone, f, a, steps(w));
        f = from[w][f];
      }
    }
  }
}

void TrajectoryNlp::AddFaceRows(const ConvexZone& zone, int face, int agent,
                                const std::vector<int>& steps) {
  const std::array<double, 3> origin{};
  Row row{.quadratic = false, .lower = zone.offsets()[face], .upper = kNoBound};
  for (int c = 0; c < dimension_; ++c) row.normal[c] = zone.normals()[face][c];
  for (const int j : steps) {
    if (position_rows_.insert({current_constraint_, agent, j, face}).second) {
      AddAnchoredRow({agent, j}, origin.data(), row);
    }
  }
}

// Per pair and segment, on d = q_a - q_b: both ends outside the face n . d
// >= s with n the direction of the guide's closest approach on the segment,
// or, for pairs the guide keeps a step farther apart than
// R = sqrt(s^2 + ((v_a + v_b) / 2)^2), |d| >= R at both ends, which keeps
// the segment (|d_j+1 - d_j| <= v_a + v_b) at least s from the origin.
void TrajectoryNlp::AddSeparationRows(const SeparationConstraint& separation,
                                      const Trajectory& guide) {
  const double s = separation.distance();
  const int n = problem_->num_agents();
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      const double reach = problem_->max_step(a) + problem_->max_step(b);
      const double grown = std::sqrt(s * s + reach * reach / 4);
      for (int j = 0; j < problem_->horizon(); ++j) {
        std::array<double, 3> d0{}, d1{};
        for (int c = 0; c < dimension_; ++c) {
          d0[c] = guide.at(a, j)[c] - guide.at(b, j)[c];
          d1[c] = guide.at(a, j + 1)[c] - guide.at(b, j + 1)[c];
        }
        std::array<double, 3> nearest =
            ClosestToOrigin(d0.data(), d1.data(), dimension_);
        const double distance =
            std::sqrt(Dot(nearest.data(), nearest.data(), dimension_));
        if (std::isfinite(reach) && distance >= grown + reach) {
          for (const int step : {j, j + 1}) {
            if (position_rows_
                    .insert({current_constraint_, a * n + b, step, -1})
                    .second) {
              AddRow({a, step}, {b, step},
                     {.lower = grown * grown, .upper = kNoBound});
            }
          }
          continue;
        }
        Row row{.quadratic = false, .lower = s, .upper = kNoBound};
        if (distance > 1e-9) {
          for (int c = 0; c < dimension_; ++c)
            row.normal[c] = nearest[c] / distance;
        } else {
          // The guide's agents collide: pass side by side, across the
          // relative motion (or along x when there is none).
          std::array<double, 3> m{};
          for (int c = 0; c < dimension_; ++c) m[c] = d1[c] - d0[c];
          std::array<double, 3> side{-m[1], m[0], 0.0};
          double len = std::sqrt(Dot(side.data(), side.data(), 2));
          if (len < 1e-12) side = {1.0, 0.0, 0.0}, len = 1.0;
          for (int c = 0; c < 2; ++c) row.normal[c] = side[c] / len;
        }
        for (const int step : {j, j + 1}) AddRow({a, step}, {b, step}, row);
      }
    }
  }
}

// Whether the outside of face n . p >= b meets the keep-in box (the
// variable bounds, set before the rows): a face beyond the box is no way
// out.
bool TrajectoryNlp::FaceReachable(const Eigen::VectorXd& n, double b) const {
  if (x_lower_.size() < static_cast<size_t>(dimension_)) return true;
  double best = 0.0;
  for (int c = 0; c < dimension_; ++c) {
    best += std::max(n[c] * x_lower_[c], n[c] * x_upper_[c]);
  }
  return best >= b;
}

void TrajectoryNlp::BuildVariableBounds() {
  std::vector<double> lower(dimension_, -kNoBound), upper(dimension_, kNoBound);
  for (int i = 0; i < problem_->num_constraints(); ++i) {
    const auto* bounds =
        dynamic_cast<const BoundsConstraint*>(&problem_->constraint(i));
    if (bounds == nullptr) continue;
    for (int c = 0; c < dimension_; ++c) {
      lower[c] = std::max(lower[c], bounds->min()[c]);
      upper[c] = std::min(upper[c], bounds->max()[c]);
    }
  }
  for (int c = 0; c < dimension_; ++c) {
    // Equal bounds would make IPOPT drop variables and renumber the rest.
    if (!(lower[c] < upper[c])) {
      throw std::invalid_argument("TrajectoryNlp: empty keep-in box");
    }
  }
  x_lower_.resize(offsets_.size());
  x_upper_.resize(offsets_.size());
  for (size_t k = 0; k < offsets_.size(); ++k) {
    x_lower_[k] = lower[k % dimension_];
    x_upper_[k] = upper[k % dimension_];
  }
}

void TrajectoryNlp::StartClock() {
  clock_.Restart();
  callback_time_ = {};
  history_.clear();
  first_match_.reset();
  best_feasible_.reset();
}

void TrajectoryNlp::Difference(const Row& row, const double* data,
                               double* d) const {
  const double* b = row.b_is_anchor ? anchors_.data() + row.b : data + row.b;
  for (int c = 0; c < dimension_; ++c) d[c] = data[row.a + c] - b[c];
}

double TrajectoryNlp::RowValue(const Row& row, const double* data) const {
  std::array<double, 3> d{};
  Difference(row, data, d.data());
  return row.quadratic ? Dot(d.data(), d.data(), dimension_)
                       : Dot(row.normal.data(), d.data(), dimension_);
}

// In metres: |d| - r for |d|^2 <= r^2, R - |d| for |d|^2 >= R^2.
double TrajectoryNlp::RowViolation(const Row& row, const double* data) const {
  const double g = RowValue(row, data);
  if (!row.quadratic) return std::max(row.lower - g, g - row.upper);
  if (row.upper < kNoBound) return std::sqrt(g) - std::sqrt(row.upper);
  return std::sqrt(row.lower) - std::sqrt(std::max(g, 0.0));
}

double TrajectoryNlp::Violation(const Trajectory& q) const {
  double worst = 0.0;
  const double* data = q.data().data();
  for (const Row& row : rows_) worst = std::max(worst, RowViolation(row, data));
  for (size_t k = 0; k < offsets_.size(); ++k) {
    const double v = data[offsets_[k]];
    worst = std::max({worst, x_lower_[k] - v, v - x_upper_[k]});
  }
  return worst;
}

void TrajectoryNlp::Scatter(const Ipopt::Number* x, Trajectory* q) const {
  double* data = q->data().data();
  for (size_t k = 0; k < offsets_.size(); ++k) data[offsets_[k]] = x[k];
}

void TrajectoryNlp::Update(const Ipopt::Number* x, bool new_x) {
  if (new_x) {
    Scatter(x, &q_);
    cached_ = false;
  }
  if (cached_) return;
  std::fill(gradient_.begin(), gradient_.end(), 0.0);
  objective_ = 0.0;
  for (int i = 0; i < problem_->num_objective_terms(); ++i) {
    objective_ += problem_->objective_term(i).Evaluate(q_, gradient_.data());
  }
  cached_ = true;
}

bool TrajectoryNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m,
                                 Ipopt::Index& nnz_jac_g,
                                 Ipopt::Index& nnz_h_lag,
                                 IndexStyleEnum& index_style) {
  n = static_cast<Ipopt::Index>(offsets_.size());
  m = static_cast<Ipopt::Index>(rows_.size());
  nnz_jac_g = num_jacobian_entries_;
  nnz_h_lag = 0;  // limited-memory Hessian
  index_style = C_STYLE;
  return true;
}

bool TrajectoryNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l,
                                    Ipopt::Number* x_u, Ipopt::Index m,
                                    Ipopt::Number* g_l, Ipopt::Number* g_u) {
  std::copy_n(x_lower_.begin(), n, x_l);
  std::copy_n(x_upper_.begin(), n, x_u);
  for (Ipopt::Index i = 0; i < m; ++i) {
    g_l[i] = rows_[i].lower;
    g_u[i] = rows_[i].upper;
  }
  return true;
}

bool TrajectoryNlp::get_starting_point(Ipopt::Index n, bool init_x,
                                       Ipopt::Number* x, bool init_z,
                                       Ipopt::Number* /*z_L*/,
                                       Ipopt::Number* /*z_U*/, Ipopt::Index,
                                       bool init_lambda,
                                       Ipopt::Number* /*lambda*/) {
  if (init_z || init_lambda) return false;  // primal start only
  for (Ipopt::Index k = 0; init_x && k < n; ++k) x[k] = q_.data()[offsets_[k]];
  return true;
}

bool TrajectoryNlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool new_x,
                           Ipopt::Number& obj_value) {
  Update(x, new_x);
  obj_value = objective_;
  return std::isfinite(objective_);
}

bool TrajectoryNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x,
                                bool new_x, Ipopt::Number* grad_f) {
  Update(x, new_x);
  for (Ipopt::Index k = 0; k < n; ++k) grad_f[k] = gradient_[offsets_[k]];
  return true;
}

bool TrajectoryNlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool new_x,
                           Ipopt::Index m, Ipopt::Number* g) {
  if (new_x) {
    Scatter(x, &q_);
    cached_ = false;
  }
  const double* data = q_.data().data();
  for (Ipopt::Index i = 0; i < m; ++i) g[i] = RowValue(rows_[i], data);
  return true;
}

bool TrajectoryNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool new_x,
                               Ipopt::Index m, Ipopt::Index, Ipopt::Index* iRow,
                               Ipopt::Index* jCol, Ipopt::Number* values) {
  if (values == nullptr) {  // structure: per row, a's then b's coordinates
    int e = 0;
    for (Ipopt::Index i = 0; i < m; ++i) {
      for (const int var : {rows_[i].var_a, rows_[i].var_b}) {
        for (int c = 0; var >= 0 && c < dimension_; ++c, ++e) {
          iRow[e] = i;
          jCol[e] = var + c;
        }
      }
    }
    return true;
  }
  if (new_x) {
    Scatter(x, &q_);
    cached_ = false;
  }
  const double* data = q_.data().data();
  int e = 0;
  std::array<double, 3> d{};
  for (Ipopt::Index i = 0; i < m; ++i) {
    const Row& row = rows_[i];
    if (row.quadratic) {
      Difference(row, data, d.data());
      for (int c = 0; c < dimension_; ++c) d[c] *= 2.0;
    } else {
      d = row.normal;
    }
    for (int c = 0; row.var_a >= 0 && c < dimension_; ++c) values[e++] = d[c];
    for (int c = 0; row.var_b >= 0 && c < dimension_; ++c) values[e++] = -d[c];
  }
  return true;
}

void TrajectoryNlp::finalize_solution(
    Ipopt::SolverReturn status, Ipopt::Index, const Ipopt::Number* x,
    const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
    const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
    const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  status_ = status;
  solution_ = q_;
  Scatter(x, &solution_);
  // Recomputed: IPOPT 3.11 gave obj_value = 0 after stopping on its time
  // limit.
  final_objective_ = Cost(*problem_, solution_);
}

// Reads the current iterate from IPOPT's internal vector.  With no fixed
// variables (the box is never empty) and no x scaling (IPOPT's
// gradient-based scaling scales f and g only), it is x itself; the first
// call checks that by re-evaluating the objective.
bool TrajectoryNlp::intermediate_callback(
    Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number, Ipopt::Number,
    Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
    Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData* ip_data,
    Ipopt::IpoptCalculatedQuantities* ip_cq) {
  const Elapsed entered = clock_.Read();
  const Elapsed now = entered - callback_time_;
  if (mode == Ipopt::RegularMode && ip_data != nullptr && ip_cq != nullptr) {
    RecordIterate(iter, now, *ip_data, ip_cq);
  }
  callback_time_ += clock_.Read() - entered;
  return true;
}

void TrajectoryNlp::RecordIterate(int iteration, Elapsed time,
                                  const Ipopt::IpoptData& ip_data,
                                  Ipopt::IpoptCalculatedQuantities* ip_cq) {
  const auto* x = dynamic_cast<const Ipopt::DenseVector*>(
      Ipopt::GetRawPtr(ip_data.curr()->x()));
  if (x == nullptr || x->Dim() != static_cast<Ipopt::Index>(offsets_.size())) {
    throw std::logic_error("TrajectoryNlp: unexpected iterate layout");
  }
  if (x->IsHomogeneous()) {
    for (const size_t offset : offsets_) iterate_.data()[offset] = x->Scalar();
  } else {
    Scatter(x->Values(), &iterate_);
  }
  IpoptIterate record;
  record.iteration = iteration;
  record.time = time;
  record.objective = ip_cq->unscaled_curr_f();
  record.violation = Violation(iterate_);
  if (history_.empty()) CheckIterate(record.objective);
  history_.push_back(record);
  if (!first_match_ && record.objective <= match_objective_ &&
      record.violation <= match_violation_) {
    first_match_ = record;
  }
  if (record.violation <= match_violation_ &&
      (!best_feasible_ || record.objective < best_feasible_->objective)) {
    best_feasible_ = record;
    best_point_ = iterate_;
  }
}

void TrajectoryNlp::CheckIterate(double objective) const {
  const double f = Cost(*problem_, iterate_);
  if (!(std::abs(f - objective) <= 1e-9 * (1.0 + std::abs(objective)))) {
    throw std::logic_error(
        "TrajectoryNlp: the iterate read from IPOPT is not x (f = " +
        std::to_string(f) + ", IPOPT's f = " + std::to_string(objective) + ")");
  }
}

}  // namespace vigil::bench
