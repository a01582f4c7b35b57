// One measurement per kind of constraint, each from the kind's spec only
// (never its D(q) or projection, except for constraint types the verifier
// does not know).  Verify() picks the measure by overload resolution on
// the spec's type, so a kind without a Measure overload here does not
// compile.
#ifndef VIGIL_VERIFY_MEASURES_H_
#define VIGIL_VERIFY_MEASURES_H_

#include "verify/measure_context.h"
#include "vigil/constraint.h"
#include "vigil/constraint_spec.h"
#include "vigil/verifier.h"

namespace vigil::internal {

// |q_{a,0} - start| and |q_{a,T} - goal| (rows "start/<agent>",
// "goal/<agent>", type "fixed").
ConstraintViolation MeasureStart(const MeasureContext& ctx, int agent);
ConstraintViolation MeasureGoal(const MeasureContext& ctx, int agent);

// The rows below leave name and type to the caller.

// max_j max(0, |q_{a,j} - q_{a,j-1}| - max_step); step = j.
ConstraintViolation Measure(const MeasureContext& ctx,
                            const TravelBoundSpec& c);
// Deepest penetration into the zone grown by the margin, over every agent's
// positions, or segments when the options say so; step = segment start.
ConstraintViolation Measure(const MeasureContext& ctx, const ZoneSpec& c);
// max(0, min over agents and window segments of dist(point, segment) -
// radius); a single position when the window is one step.
ConstraintViolation Measure(const MeasureContext& ctx, const WaypointSpec& c);
// max(0, min over the window of |q_{a,j} - q_{b,j}| - distance).
ConstraintViolation Measure(const MeasureContext& ctx, const MeetingSpec& c);
// Largest Euclidean distance of a position outside the box.
ConstraintViolation Measure(const MeasureContext& ctx, const BoundsSpec& c);
// max(0, distance - closest approach over all pairs and segments).
ConstraintViolation Measure(const MeasureContext& ctx, const SeparationSpec& c);
// max over zones of max(0, v (t2 - t1) - shortest detour through the zone
// grown by the margin); step = t1 (measure_reach.cc).
ConstraintViolation Measure(const MeasureContext& ctx, const ReachSetSpec& c);
// |D(q) - Project(D(q))| with the constraint's own terms and projection.
ConstraintViolation MeasureByOwnProjection(const MeasureContext& ctx,
                                           const Constraint& c);

}  // namespace vigil::internal

#endif  // VIGIL_VERIFY_MEASURES_H_
