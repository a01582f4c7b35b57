// The number of constraint terms of generated scenarios grows linearly with
// agents x steps: the zone and waypoint broad phases add terms only near
// each zone or point, so a team four times larger (with four times the
// zones and waypoints, on a map four times the area) has about the same
// number of terms per agent-step.
#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "vigil/constraints.h"
#include "vigil/generator.h"
#include "vigil/scenario.h"

namespace vigil {
namespace {

// Terms per agent-step by constraint type after the broad phases have seen
// the straight-line start, the (feasible) reference trajectory and a noisy
// straight line.
std::map<std::string, double> TermsPerAgentStep(int agents, int steps) {
  GeneratorOptions o;
  o.agents = agents;
  o.steps = steps;
  o.seed = 11;
  o.map = false;
  const GeneratedScenario g = GenerateScenario(o);
  Scenario s = ParseScenario(g.yaml, "generated.yaml");
  Problem& problem = s.problem;
  const Trajectory line = problem.StraightLine();
  // And a wandering one, so that many segments come near zones.
  Trajectory noisy = problem.StraightLine();
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.3);
  for (double& x : noisy.data()) x += noise(rng);
  const std::vector<const Trajectory*> seen = {&line, &g.reference, &noisy};
  std::map<std::string, double> out;
  for (int c = 0; c < problem.num_constraints(); ++c) {
    Constraint& constraint = problem.mutable_constraint(c);
    if (const auto* zone = dynamic_cast<const ZoneConstraint*>(&constraint)) {
      // Small scenes get every term by default: force the broad phase.
      ZoneOptions options = zone->options();
      options.all_terms_up_to = ZoneOptions::kBroadPhase;
      ZoneConstraint lazy(zone->name(), zone->zone(), agents, steps, options);
      for (const Trajectory* q : seen) {
        lazy.UpdateTerms(*q);
      }
      out["zone"] += lazy.num_terms();
      out["zone (every term)"] += zone->num_terms();
      continue;
    }
    if (const auto* w = dynamic_cast<const WaypointConstraint*>(&constraint)) {
      WaypointConstraint lazy(w->name(), w->point(), w->radius(), w->window(),
                              w->agents(), ZoneOptions::kBroadPhase);
      for (const Trajectory* q : seen) lazy.UpdateTerms(*q);
      out["waypoint"] += lazy.num_terms();
      out["waypoint (every term)"] += w->num_terms();
      continue;
    }
    for (const Trajectory* q : seen) {
      constraint.UpdateTerms(*q);
    }
    out[constraint.type()] += constraint.num_terms();
  }
  for (auto& [type, terms] : out) terms /= static_cast<double>(agents) * steps;
  return out;
}

TEST(TermCount, TermsPerAgentStepStayFlatAsTheTeamGrows) {
  const auto small = TermsPerAgentStep(24, 100);
  const auto large = TermsPerAgentStep(96, 100);
  for (const auto& [type, terms] : large) {
    std::cout << type << ": " << small.at(type) << " -> " << terms
              << " terms per agent-step\n";
  }
  // Every term for every zone is one per zone and agent-step.
  EXPECT_GT(large.at("zone (every term)"), 3.0 * small.at("zone (every term)"));
  ASSERT_GT(small.at("zone"), 0.0);
  ASSERT_GT(large.at("zone"), 0.0);
  EXPECT_LT(large.at("zone"), 1.0);
  EXPECT_LT(large.at("zone"), 2.0 * small.at("zone"));
  EXPECT_LT(large.at("travel"), 1.0 + 1e-12);  // one per segment
  // Any-agent waypoints: n x window terms each with every term.
  EXPECT_GT(large.at("waypoint (every term)"),
            3.0 * small.at("waypoint (every term)"));
  EXPECT_LT(large.at("waypoint"), 2.0 * small.at("waypoint"));
}

}  // namespace
}  // namespace vigil
