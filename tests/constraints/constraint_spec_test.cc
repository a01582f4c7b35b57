// Every Validate() rule of the built-in specs fails on the obvious bad
// value and names its field; Problem and the constructors report the
// spec's own message.
#include "vigil/constraint_spec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "vigil/constraints.h"
#include "vigil/problem.h"
#include "vigil/reach_set_constraint.h"

namespace vigil {
namespace {

Eigen::VectorXd V(double x, double y) { return Eigen::Vector2d(x, y); }

ConvexZone UnitBox() { return ConvexZone::Box(V(0, 0), V(1, 1)); }

// Whether `message` is a broken rule of `field` ("field = value: rule").
bool NamesField(const std::string& message, const std::string& field) {
  return message.rfind(field + " = ", 0) == 0;
}

struct BadSpec {
  const char* label;
  ConstraintSpec spec;
  std::string field;
};

std::vector<BadSpec> BadSpecs() {
  const double nan = std::nan("");
  return {
      {"TravelNegativeAgent", TravelBoundSpec{-1, 1.0}, "agent"},
      {"TravelZeroStep", TravelBoundSpec{0, 0.0}, "max_step"},
      {"TravelNanStep", TravelBoundSpec{0, nan}, "max_step"},
      {"ZoneNegativeMargin", ZoneSpec{UnitBox(), {.margin = -0.1}}, "margin"},
      {"ZoneInfiniteMargin", ZoneSpec{UnitBox(), {.margin = INFINITY}},
       "margin"},
      {"ZoneBadTermLimit", ZoneSpec{UnitBox(), {.all_terms_up_to = -2}},
       "all_terms_up_to"},
      {"WaypointNanPoint", WaypointSpec{V(nan, 0), 1.0, {0, 1}, {0}}, "point"},
      {"WaypointNegativeRadius", WaypointSpec{V(0, 0), -1.0, {0, 1}, {0}},
       "radius"},
      {"WaypointReversedWindow", WaypointSpec{V(0, 0), 1.0, {2, 1}, {0}},
       "window"},
      {"WaypointNegativeWindow", WaypointSpec{V(0, 0), 1.0, {-1, 1}, {0}},
       "window"},
      {"WaypointNegativeAgent", WaypointSpec{V(0, 0), 1.0, {0, 1}, {0, -3}},
       "agents"},
      {"MeetingItself", MeetingSpec{{1, 1}, {0, 1}, 1.0}, "agents"},
      {"MeetingNegativeAgent", MeetingSpec{{0, -1}, {0, 1}, 1.0}, "agents"},
      {"MeetingReversedWindow", MeetingSpec{{0, 1}, {3, 2}, 1.0}, "window"},
      {"MeetingNegativeDistance", MeetingSpec{{0, 1}, {0, 1}, -0.5},
       "distance"},
      {"BoundsNanMin", BoundsSpec{V(nan, 0), V(1, 1)}, "min"},
      {"BoundsNanMax", BoundsSpec{V(0, 0), V(1, nan)}, "max"},
      {"BoundsSizes", BoundsSpec{V(0, 0), Eigen::Vector3d(1, 1, 1)}, "max"},
      {"BoundsReversed", BoundsSpec{V(0, 2), V(1, 1)}, "max"},
      {"SeparationZero", SeparationSpec{0.0}, "distance"},
      {"SeparationInfinite", SeparationSpec{INFINITY}, "distance"},
      {"ReachNegativeAgent", ReachSetSpec{-1, 0, 2, 1.0, {}, 0.0}, "agent"},
      {"ReachNegativeFrom", ReachSetSpec{0, -1, 2, 1.0, {}, 0.0}, "step_from"},
      {"ReachEmptyGap", ReachSetSpec{0, 2, 2, 1.0, {}, 0.0}, "step_to"},
      {"ReachZeroStep", ReachSetSpec{0, 0, 2, 0.0, {}, 0.0}, "max_step"},
      {"ReachNegativeMargin", ReachSetSpec{0, 0, 2, 1.0, {}, -1.0}, "margin"},
  };
}

TEST(ConstraintSpec, EachRuleNamesItsField) {
  for (const BadSpec& bad : BadSpecs()) {
    SCOPED_TRACE(bad.label);
    const std::string message = Validate(bad.spec);
    EXPECT_TRUE(NamesField(message, bad.field)) << message;
  }
}

TEST(ConstraintSpec, ValidSpecsPass) {
  const std::vector<ConstraintSpec> good = {
      TravelBoundSpec{0, 1.0},
      ZoneSpec{UnitBox(), {.margin = 0.0}},
      WaypointSpec{V(0, 0), 0.0, {3, 3}, {0, 1}},
      MeetingSpec{{0, 1}, {0, 0}, 0.0},
      BoundsSpec{V(0, 1), V(0, 2)},  // flat in x: min == max is allowed
      SeparationSpec{1e-3},
      ReachSetSpec{0, 0, 1, 1.0, {}, 0.0},
  };
  for (const ConstraintSpec& spec : good) EXPECT_EQ(Validate(spec), "");
}

// Two agents, T = 6.
Problem TwoAgents() {
  Problem p(2, 6, 1.0);
  p.AddAgent({"a", V(0, 0), V(3, 0), std::nullopt});
  p.AddAgent({"b", V(0, 3), V(3, 3), std::nullopt});
  return p;
}

// The message of the ProblemError that `add` throws, or "" when none.
std::string ProblemMessage(const std::function<void(Problem&)>& add) {
  Problem p = TwoAgents();
  try {
    add(p);
  } catch (const ProblemError& error) {
    return error.what();
  }
  return "";
}

bool EndsWith(const std::string& text, const std::string& tail) {
  return !tail.empty() && text.size() >= tail.size() &&
         text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

TEST(ConstraintSpec, ProblemReportsTheSpecsRule) {
  struct Add {
    const char* label;
    ConstraintSpec spec;
    std::function<void(Problem&)> add;
  };
  const std::vector<Add> adds = {
      {"Zone", ZoneSpec{UnitBox(), {.margin = -1.0}},
       [](Problem& p) { p.AddZone("z", UnitBox(), {.margin = -1.0}); }},
      {"Waypoint", WaypointSpec{V(1, 1), -2.0, {0, 6}, {0}},
       [](Problem& p) {
         p.AddWaypoint("w", V(1, 1), -2.0, {0, 6}, 0);
       }},
      {"Meeting", MeetingSpec{{1, 1}, {2, 3}, 0.5},
       [](Problem& p) {
         p.AddMeeting("m", 1, 1, {2, 3}, 0.5);
       }},
      {"MeetingWindow", MeetingSpec{{0, 1}, {4, 3}, 0.5},
       [](Problem& p) {
         p.AddMeeting("m", 0, 1, {4, 3}, 0.5);
       }},
      {"Bounds", BoundsSpec{V(0, 5), V(4, 4)},
       [](Problem& p) { p.AddBounds("b", V(0, 5), V(4, 4)); }},
      {"Separation", SeparationSpec{-1.0},
       [](Problem& p) { p.AddSeparation("s", -1.0); }},
      {"Travel", TravelBoundSpec{2, 0.0},
       [](Problem& p) {
         p.AddAgent({"c", V(5, 5), std::nullopt, 0.0});
       }},
      {"Reach", ReachSetSpec{0, 4, 2, 1.0, {}, 0.0},
       [](Problem& p) { AddReachSetConstraint(&p, "r", 0, 4, 2, {}, 0.0); }},
  };
  for (const Add& a : adds) {
    SCOPED_TRACE(a.label);
    const std::string rule = Validate(a.spec);
    ASSERT_FALSE(rule.empty());
    EXPECT_TRUE(EndsWith(ProblemMessage(a.add), rule))
        << ProblemMessage(a.add) << " vs " << rule;
  }
}

// The problem's own rules (an agent, a window end, a dimension that the
// spec cannot know) still throw ProblemError.
TEST(ConstraintSpec, ProblemChecksWhatTheSpecCannotKnow) {
  EXPECT_NE(ProblemMessage([](Problem& p) {
              p.AddMeeting("m", 0, 2, {0, 1}, 0.1);
            }),
            "");
  EXPECT_NE(ProblemMessage([](Problem& p) {
              p.AddMeeting("m", 0, 1, {0, 7}, 0.1);
            }),
            "");
  EXPECT_NE(ProblemMessage([](Problem& p) {
              p.AddWaypoint("w", Eigen::Vector3d(0, 0, 0), 1.0, {0, 1});
            }),
            "");
  EXPECT_NE(ProblemMessage([](Problem& p) {
              p.AddBounds("b", Eigen::Vector3d(0, 0, 0),
                          Eigen::Vector3d(1, 1, 1));
            }),
            "");
}

TEST(ConstraintSpec, ConstructorsReportTheSpecsRule) {
  const MeetingSpec meeting{{0, 1}, {0, 2}, -1.0};
  try {
    MeetingConstraint("m", 2, 0, 1, {0, 2}, -1.0);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& error) {
    EXPECT_TRUE(EndsWith(error.what(), meeting.Validate())) << error.what();
  }
}

// Each built-in class holds the spec it was built from, as the
// alternative of its kind.
TEST(ConstraintSpec, ClassesExposeTheirSpec) {
  Problem p = TwoAgents();
  p.AddZone("z", ConvexZone::Box(V(1, 1), V(2, 2)), {.margin = 0.25});
  p.AddWaypoint("w", V(1, 2), 0.5, {1, 4});
  p.AddMeeting("m", 0, 1, {2, 3}, 0.75);
  p.AddBounds("b", V(-1, -1), V(5, 5));
  p.AddSeparation("s", 0.3);
  AddReachSetConstraint(&p, "r", 0, 0, 6, {}, 0.0);
  const auto spec = [&](const std::string& name) {
    return p.FindConstraint(name)->spec();
  };
  ASSERT_TRUE(std::holds_alternative<TravelBoundSpec>(*spec("travel/b")));
  EXPECT_EQ(std::get<TravelBoundSpec>(*spec("travel/b")).agent, 1);
  ASSERT_TRUE(std::holds_alternative<ZoneSpec>(*spec("z")));
  EXPECT_EQ(std::get<ZoneSpec>(*spec("z")).options.margin, 0.25);
  ASSERT_TRUE(std::holds_alternative<WaypointSpec>(*spec("w")));
  EXPECT_EQ(std::get<WaypointSpec>(*spec("w")).agents,
            (std::vector<int>{0, 1}));
  ASSERT_TRUE(std::holds_alternative<MeetingSpec>(*spec("m")));
  EXPECT_EQ(std::get<MeetingSpec>(*spec("m")).window, (StepWindow{2, 3}));
  ASSERT_TRUE(std::holds_alternative<BoundsSpec>(*spec("b")));
  EXPECT_EQ(std::get<BoundsSpec>(*spec("b")).max, V(5, 5));
  ASSERT_TRUE(std::holds_alternative<SeparationSpec>(*spec("s")));
  EXPECT_EQ(std::get<SeparationSpec>(*spec("s")).distance, 0.3);
  ASSERT_TRUE(std::holds_alternative<ReachSetSpec>(*spec("r")));
  EXPECT_EQ(std::get<ReachSetSpec>(*spec("r")).step_to, 6);
}

}  // namespace
}  // namespace vigil
