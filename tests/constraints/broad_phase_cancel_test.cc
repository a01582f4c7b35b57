// The broad phases (zones, waypoints, separation) poll their cancel between
// chunks of work: cut short after N polls they append only part of the
// terms, and a later update appends exactly the rest.  Copies (Clone) keep
// the terms and parameters and take updates of their own.
#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <utility>
#include <vector>

#include "support/broad_phase_test_util.h"
#include "vigil/vigil.h"

namespace vigil {
namespace {

using testing::RandomWalks;

// A term's stencil as (agent, step) pairs, for comparing term sets.
using Stencil = std::vector<std::pair<int, int>>;

std::set<Stencil> StencilSet(const Constraint& c) {
  std::set<Stencil> out;
  for (int t = 0; t < c.num_terms(); ++t) {
    Stencil s;
    for (const PositionRef& p : c.term_stencil(t))
      s.push_back({p.agent, p.step});
    out.insert(s);
  }
  return out;
}

// Fires after `after` polls; counts them.
struct CountingCancel {
  int after = 0;
  int polls = 0;
  TermUpdateOptions Options() {
    TermUpdateOptions options;
    options.cancel = [this] { return ++polls > after; };
    return options;
  }
};

constexpr int kAgents = 12, kHorizon = 40;

std::unique_ptr<Constraint> NewZone() {
  ZoneOptions options;
  options.all_terms_up_to = ZoneOptions::kBroadPhase;
  return std::make_unique<ZoneConstraint>(
      "zone", ConvexZone::Box(Eigen::Vector2d(-2, -2), Eigen::Vector2d(2, 2)),
      kAgents, kHorizon, options);
}

std::unique_ptr<Constraint> NewWaypoint() {
  std::vector<int> agents;
  for (int a = 0; a < kAgents; ++a) agents.push_back(a);
  return std::make_unique<WaypointConstraint>(
      "waypoint", Eigen::Vector2d(0.5, 0.5), 1.0, StepWindow{0, kHorizon},
      agents, /*all_terms_up_to=*/0);
}

std::unique_ptr<Constraint> NewSeparation() {
  return std::make_unique<SeparationConstraint>(
      "separation", 2, 0.5, kAgents, kHorizon,
      std::vector<double>(kAgents, 0.6));
}

class BroadPhaseCancel
    : public ::testing::TestWithParam<std::unique_ptr<Constraint> (*)()> {};

TEST_P(BroadPhaseCancel, ACancelledUpdateAppendsPartAndALaterOneTheRest) {
  const Trajectory q = RandomWalks(kAgents, kHorizon, 2, 4.0, 0.6, 7);
  const std::unique_ptr<Constraint> whole = GetParam()();
  ASSERT_TRUE(whole->UpdateTerms(q));
  const std::set<Stencil> all = StencilSet(*whole);
  ASSERT_GT(all.size(), 4u);

  const std::unique_ptr<Constraint> cut = GetParam()();
  CountingCancel cancel{2};
  cut->UpdateTerms(q, cancel.Options());
  EXPECT_EQ(cancel.polls, 3);  // the poll that fired ends the update
  EXPECT_LT(cut->num_terms(), whole->num_terms());
  const std::set<Stencil> part = StencilSet(*cut);
  for (const Stencil& s : part) EXPECT_TRUE(all.contains(s));

  cut->UpdateTerms(q);
  EXPECT_EQ(StencilSet(*cut), all);
  EXPECT_EQ(cut->num_terms(), whole->num_terms());
}

TEST_P(BroadPhaseCancel, ACloneKeepsTheTermsAndUpdatesOnItsOwn) {
  const Trajectory q = RandomWalks(kAgents, kHorizon, 2, 4.0, 0.6, 11);
  const std::unique_ptr<Constraint> original = GetParam()();
  const std::unique_ptr<Constraint> clone = original->Clone();
  ASSERT_NE(clone, nullptr);
  ASSERT_NE(clone->spec(), nullptr);
  EXPECT_NE(clone->spec(), original->spec());  // its own parameters
  EXPECT_EQ(clone->spec()->index(), original->spec()->index());
  ASSERT_TRUE(clone->UpdateTerms(q));
  EXPECT_EQ(original->num_terms(), 0);
  const std::unique_ptr<Constraint> again = clone->Clone();
  EXPECT_EQ(StencilSet(*again), StencilSet(*clone));
  EXPECT_FALSE(again->UpdateTerms(q));  // it knows the terms it has
}

INSTANTIATE_TEST_SUITE_P(Kinds, BroadPhaseCancel,
                         ::testing::Values(&NewZone, &NewWaypoint,
                                           &NewSeparation));

// Kinds whose terms never change are shared by solvers, not copied.
TEST(BroadPhaseCancel, FixedTermKindsHaveNoClone) {
  const MeetingConstraint meeting("m", 2, 0, 1, StepWindow{1, 3}, 0.5);
  const TravelBoundConstraint travel("t", 2, 0, 5, 1.0);
  EXPECT_EQ(meeting.Clone(), nullptr);
  EXPECT_EQ(travel.Clone(), nullptr);
}

}  // namespace
}  // namespace vigil
