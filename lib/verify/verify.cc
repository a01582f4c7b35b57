// Verify(): one row per fixed position and per constraint, dispatched on the
// built-in constraint classes.
#include <cmath>
#include <limits>

#include "verify/measure_context.h"
#include "verify/measures.h"
#include "vigil/verifier.h"

namespace vigil {
namespace {

using internal::MeasureContext;

ConstraintViolation MeasureConstraint(const MeasureContext& ctx,
                                      const Constraint& c) {
  if (const auto* travel = dynamic_cast<const TravelBoundConstraint*>(&c)) {
    return internal::MeasureTravel(ctx, *travel);
  }
  if (const auto* zone = dynamic_cast<const ZoneConstraint*>(&c)) {
    return internal::MeasureZone(ctx, *zone);
  }
  if (const auto* waypoint = dynamic_cast<const WaypointConstraint*>(&c)) {
    return internal::MeasureWaypoint(ctx, *waypoint);
  }
  if (const auto* meeting = dynamic_cast<const MeetingConstraint*>(&c)) {
    return internal::MeasureMeeting(ctx, *meeting);
  }
  if (const auto* bounds = dynamic_cast<const BoundsConstraint*>(&c)) {
    return internal::MeasureBounds(ctx, *bounds);
  }
  if (const auto* separation = dynamic_cast<const SeparationConstraint*>(&c)) {
    return internal::MeasureSeparation(ctx, *separation);
  }
  if (const auto* reach = dynamic_cast<const ReachSetConstraint*>(&c)) {
    return internal::MeasureReach(ctx, *reach);
  }
  return internal::MeasureByOwnProjection(ctx, c);
}

}  // namespace

VerificationReport Verify(const Problem& problem, const Trajectory& q) {
  const MeasureContext ctx(problem, q);
  VerificationReport report;
  for (int a = 0; a < problem.num_agents(); ++a) {
    report.constraints.push_back(internal::MeasureStart(ctx, a));
    if (problem.agent(a).goal) {
      report.constraints.push_back(internal::MeasureGoal(ctx, a));
    }
  }
  for (int i = 0; i < problem.num_constraints(); ++i) {
    const Constraint& c = problem.constraint(i);
    ConstraintViolation row = MeasureConstraint(ctx, c);
    row.name = c.name();
    row.type = c.type();
    report.constraints.push_back(std::move(row));
  }
  for (ConstraintViolation& row : report.constraints) {
    // Overflow in extreme but finite data must read as violated, not NaN.
    if (std::isnan(row.violation)) {
      row.violation = std::numeric_limits<double>::infinity();
    }
    if (row.violation > report.worst) {
      report.worst = row.violation;
      report.worst_name = row.name;
    }
  }
  return report;
}

}  // namespace vigil
