// The independent verifier: true violations measured on a trajectory.
// It reads constraint parameters only, never the solver's residuals or the
// constraints' own D(q) and projections.
#ifndef VIGIL_VERIFIER_H_
#define VIGIL_VERIFIER_H_

#include <string>
#include <vector>

#include "vigil/problem.h"
#include "vigil/trajectory.h"

namespace vigil {

struct ConstraintViolation {
  std::string name;  // constraint name ("start/<agent>", "goal/<agent>" too)
  std::string type;
  double violation = 0.0;  // metres; 0 when satisfied
  // Where the worst violation happens (-1 when not applicable).
  int agent = -1;
  int step = -1;
  std::string detail;  // short human-readable explanation
};

struct VerificationReport {
  // "start/<agent>" (and "goal/<agent>") rows for every agent first, then
  // one row per constraint in the problem's order.
  std::vector<ConstraintViolation> constraints;
  double worst = 0.0;      // largest violation (+infinity, never NaN)
  std::string worst_name;  // first row attaining it; empty when worst == 0
  bool Feasible(double tolerance) const { return worst <= tolerance; }
  // Aligned text table: name, type, violation, status (OK when violation <=
  // tolerance, else VIOLATED), where, detail; then a "worst:" summary line.
  std::string Table(double tolerance) const;
};

// Measures every constraint of `problem` on `q`, segments included where the
// constraint covers segments (zones with segments on, waypoints,
// separation), plus fixed starts and goals.  Exact (no sampling); see
// docs/verifier.md for each measure.  Constraint types it does not know are
// measured by their D and projection and marked so in `detail`.  A
// non-finite position read by a constraint makes its violation +infinity.
// Throws ProblemError when q's shape does not match the problem.
VerificationReport Verify(const Problem& problem, const Trajectory& q);

}  // namespace vigil

#endif  // VIGIL_VERIFIER_H_
