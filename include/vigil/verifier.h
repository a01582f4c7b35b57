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
  std::vector<ConstraintViolation> constraints;  // one row per constraint
  double worst = 0.0;
  std::string worst_name;
  bool Feasible(double tolerance) const { return worst <= tolerance; }
  // Aligned text table: name, type, violation, where, detail.
  std::string Table(double tolerance) const;
};

// Measures every constraint of `problem` on `q`, segments included where the
// constraint covers segments (zones with segments on, waypoints,
// separation), plus fixed starts and goals.  Constraint types it does not
// know are measured by their D and projection and marked so in `detail`.
VerificationReport Verify(const Problem& problem, const Trajectory& q);

}  // namespace vigil

#endif  // VIGIL_VERIFIER_H_
