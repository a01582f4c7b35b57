// SVG figures of a plan: trajectories over the final information map.
#ifndef VIGIL_RENDER_H_
#define VIGIL_RENDER_H_

#include <optional>
#include <string>
#include <vector>

#include "vigil/audit.h"
#include "vigil/problem.h"
#include "vigil/trajectory.h"

namespace vigil {

struct RenderOptions {
  std::string title;               // shown above the plot ("" = none)
  double dt = 1.0;                 // seconds per step, for meeting labels
  bool animate = false;            // SMIL: agents move along their paths
  double seconds_per_step = 0.15;  // animation speed
  int plot_size = 560;             // pixels of the longer side of the plot area
  // Zones (by constraint name) drawn as protected: red, labelled so.
  std::vector<std::string> protected_zones;
  // When set, the reach set of every breaching gap is drawn (class
  // "reach-set"): the ellipse with foci at the two observed positions and
  // major axis the agent's budget v (t2 - t1), or the disc of radius v t
  // around the one observed position of an open gap.  In 3-D, the x-y
  // projection of the spheroid (an ellipse too).
  std::optional<AuditReport> audit;
};

// A standalone SVG document: heat map of InformationObjective::
// FinalInformation (when the problem has a map) with a labelled colour bar,
// zones, bounds, waypoints (circles of their radius), meetings (marked at
// the step of closest approach within the window), each agent's path with
// start and goal markers, a legend and axes in metres; protected zones and
// reach sets when the options ask for them.  3-D problems are
// projected onto the x-y plane (the title says so; the map shows the mean
// over z of each x-y column).
std::string RenderSvg(const Problem& problem, const Trajectory& q,
                      const RenderOptions& options);

}  // namespace vigil

#endif  // VIGIL_RENDER_H_
