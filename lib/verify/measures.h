// One measurement per kind of constraint, each from the constraint's
// parameters only (never its D(q) or projection, except for constraint
// types the verifier does not know).
#ifndef VIGIL_VERIFY_MEASURES_H_
#define VIGIL_VERIFY_MEASURES_H_

#include "verify/measure_context.h"
#include "vigil/constraints.h"
#include "vigil/reach_set_constraint.h"
#include "vigil/verifier.h"

namespace vigil::internal {

// |q_{a,0} - start| and |q_{a,T} - goal| (rows "start/<agent>",
// "goal/<agent>", type "fixed").
ConstraintViolation MeasureStart(const MeasureContext& ctx, int agent);
ConstraintViolation MeasureGoal(const MeasureContext& ctx, int agent);

// The rows below leave name and type to the caller.

// max_j max(0, |q_{a,j} - q_{a,j-1}| - max_step); step = j.
ConstraintViolation MeasureTravel(const MeasureContext& ctx,
                                  const TravelBoundConstraint& c);
// Deepest penetration into the zone grown by the margin, over every agent's
// positions, or segments when the options say so; step = segment start.
ConstraintViolation MeasureZone(const MeasureContext& ctx,
                                const ZoneConstraint& c);
// max(0, min over agents and window segments of dist(point, segment) -
// radius); a single position when the window is one step.
ConstraintViolation MeasureWaypoint(const MeasureContext& ctx,
                                    const WaypointConstraint& c);
// max(0, min over the window of |q_{a,j} - q_{b,j}| - distance).
ConstraintViolation MeasureMeeting(const MeasureContext& ctx,
                                   const MeetingConstraint& c);
// Largest Euclidean distance of a position outside the box.
ConstraintViolation MeasureBounds(const MeasureContext& ctx,
                                  const BoundsConstraint& c);
// max(0, distance - closest approach over all pairs and segments).
ConstraintViolation MeasureSeparation(const MeasureContext& ctx,
                                      const SeparationConstraint& c);
// max over zones of max(0, v (t2 - t1) - shortest detour through the zone
// grown by the margin); step = t1 (measure_reach.cc).
ConstraintViolation MeasureReach(const MeasureContext& ctx,
                                 const ReachSetConstraint& c);
// |D(q) - Project(D(q))| with the constraint's own terms and projection.
ConstraintViolation MeasureByOwnProjection(const MeasureContext& ctx,
                                           const Constraint& c);

}  // namespace vigil::internal

#endif  // VIGIL_VERIFY_MEASURES_H_
