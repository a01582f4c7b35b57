// The parameters of the built-in constraint kinds as plain values, one
// struct per kind, gathered in the variant ConstraintSpec.
//
// Each spec has one Validate() that holds every rule on its own values; it
// returns "" or "field = value: rule" (the SolverOptions::Validate style).
// The scenario loader reports that message at the field's position, Problem
// throws it as a ProblemError, and the constraint's constructor throws it as
// std::invalid_argument, so a rule is written once.  Rules that need the
// problem (an agent index in range, a window inside the horizon, the
// dimension) belong to Problem.
//
// A built-in constraint returns its spec from Constraint::spec().  The
// verifier and the renderer std::visit it with one overload per spec type,
// so a new alternative makes the compiler name every place that must
// handle it.
#ifndef VIGIL_CONSTRAINT_SPEC_H_
#define VIGIL_CONSTRAINT_SPEC_H_

#include <Eigen/Core>
#include <array>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "vigil/geometry.h"

namespace vigil {

class TravelBoundConstraint;
class ZoneConstraint;
class WaypointConstraint;
class MeetingConstraint;
class BoundsConstraint;
class SeparationConstraint;
class ReachSetConstraint;

// Inclusive range of steps [first, last].
struct StepWindow {
  int first = 0;
  int last = 0;
  int size() const { return last - first + 1; }
  bool operator==(const StepWindow&) const = default;
};

struct ZoneOptions {
  // Values of all_terms_up_to: every term always / the broad phase always.
  static constexpr long long kAllTerms = std::numeric_limits<long long>::max();
  static constexpr long long kBroadPhase = -1;

  double margin = 0.0;   // keep this far outside the zone (m)
  bool segments = true;  // also keep each segment q_j -> q_{j+1} outside
  // With at most this many units (agents x segments, or x positions) every
  // unit has a term from the constructor; with more, only the units that
  // come near the zone get terms (broad phase), appended by UpdateTerms().
  long long all_terms_up_to = 20000;
};

// Agent `agent` moves at most max_step per step.
struct TravelBoundSpec {
  using Class = TravelBoundConstraint;
  int agent = 0;
  double max_step = 1.0;
  // agent >= 0; max_step finite and > 0.
  std::string Validate() const;
};

// No agent inside `zone` grown by options.margin.
struct ZoneSpec {
  using Class = ZoneConstraint;
  ConvexZone zone;
  ZoneOptions options;
  // margin finite and >= 0; all_terms_up_to >= kBroadPhase.
  std::string Validate() const;
};

// One of `agents` passes within `radius` of `point` during `window`.
struct WaypointSpec {
  using Class = WaypointConstraint;
  Eigen::VectorXd point;
  double radius = 0.0;
  StepWindow window;
  std::vector<int> agents;
  long long all_terms_up_to = 20000;
  // point finite; radius finite and >= 0; 0 <= first <= last; agents
  // each >= 0 (none: a set no plan meets).
  std::string Validate() const;
};

// agents[0] and agents[1] within `distance` at some step of `window`.
struct MeetingSpec {
  using Class = MeetingConstraint;
  std::array<int, 2> agents = {0, 1};
  StepWindow window;
  double distance = 0.0;
  // agents distinct, each >= 0; 0 <= first <= last; distance finite and
  // >= 0.
  std::string Validate() const;
};

// Every position of every agent in the box min <= p <= max.
struct BoundsSpec {
  using Class = BoundsConstraint;
  Eigen::VectorXd min, max;
  // min and max finite, of one size, min <= max in every coordinate.
  std::string Validate() const;
};

// Every pair of agents at least `distance` apart, at steps and between.
struct SeparationSpec {
  using Class = SeparationConstraint;
  double distance = 1.0;
  // distance finite and > 0.
  std::string Validate() const;
};

// A named zone that a robot must not reach unseen (it is also forbidden).
struct ProtectedZone {
  std::string name;
  ConvexZone zone;
};

// The reach set of `agent` between observations at step_from < step_to
// misses every zone grown by `margin` (docs/reach-sets.md).
struct ReachSetSpec {
  using Class = ReachSetConstraint;
  int agent = 0;
  int step_from = 0, step_to = 1;
  double max_step = 1.0;
  std::vector<ProtectedZone> zones;
  double margin = 0.0;
  // agent >= 0; 0 <= step_from < step_to; max_step finite and > 0; margin
  // finite and >= 0.
  std::string Validate() const;
};

using ConstraintSpec =
    std::variant<TravelBoundSpec, ZoneSpec, WaypointSpec, MeetingSpec,
                 BoundsSpec, SeparationSpec, ReachSetSpec>;

// The spec's Validate().
std::string Validate(const ConstraintSpec& spec);

}  // namespace vigil

#endif  // VIGIL_CONSTRAINT_SPEC_H_
