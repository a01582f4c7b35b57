// Reproducible families of feasible scenarios, for scaling studies.
#ifndef VIGIL_GENERATOR_H_
#define VIGIL_GENERATOR_H_

#include <cstdint>
#include <string>

#include "vigil/trajectory.h"

namespace vigil {

struct GeneratorOptions {
  int agents = 3;
  int steps = 40;  // horizon T
  std::uint64_t seed = 1;
  double area_per_agent = 33.0;  // m^2; the square map grows with agents
  double grid_spacing = 1.0;     // map locations
  double sigma = 1.0;
  double sensor_range = 3.0;
  // Travel bound = speed_slack * (longest start-goal distance) / steps.
  double speed_slack = 2.5;
  bool zones = true;      // about agents / 3 boxes, clear of the paths
  bool meetings = true;   // about `agents` meetings, windows ~ steps / 10
  bool waypoints = true;  // about agents / 3 waypoints
  bool map = true;        // the information objective
  double meeting_distance = 0.5;
  double waypoint_radius = 0.5;

  // Empty when valid; else "field = value: rule".
  std::string Validate() const;
};

struct GeneratedScenario {
  std::string yaml;  // a vigil-scenario/1 document
  // A trajectory that satisfies every constraint of the scenario: the proof
  // of feasibility by construction (tests check it with the verifier).
  Trajectory reference;
  int num_zones = 0, num_meetings = 0, num_waypoints = 0;
};

// Same options (seed included), same text, on every platform.  Throws
// std::invalid_argument when the options are invalid.
GeneratedScenario GenerateScenario(const GeneratorOptions& options);

}  // namespace vigil

#endif  // VIGIL_GENERATOR_H_
