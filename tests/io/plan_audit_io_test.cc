// The plan file's security sections: the audit and the meetings that
// `solve --secure` added, written and read back.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "vigil/plan.h"

namespace vigil {
namespace {

// Three agents on a 6-step horizon with an audit that has a closed and an
// open breach and a never-observed agent.
Plan AuditedPlan() {
  Plan plan;
  plan.scenario.assign("audited");
  plan.horizon = 6;
  plan.agent_names = {"a", "b", "c"};
  plan.trajectory = Trajectory(3, 6, 2);
  for (int a = 0; a < 3; ++a) {
    for (int j = 0; j <= 6; ++j) {
      plan.trajectory.at(a, j)[0] = 0.5 * j;
      plan.trajectory.at(a, j)[1] = a;
    }
  }
  AuditReport audit;
  audit.secure = false;
  audit.observed_steps = {{0, 3, 6}, {3}, {}};
  audit.breaches = {{0, 0, 3, "vault", 1.0 / 3.0}, {1, 3, -1, "pool", 0.25}};
  audit.never_observed = {2};
  plan.audit = audit;
  plan.secure_meetings = {{"secure/1", 1, 0, {2, 4}, 0.9, -1, 3, "vault"}};
  return plan;
}

TEST(PlanAuditIo, RoundTripIsExact) {
  const Plan plan = AuditedPlan();
  const Plan back = PlanFromJson(PlanToJson(plan), "p.json");
  ASSERT_TRUE(back.audit.has_value());
  EXPECT_FALSE(back.audit->secure);
  EXPECT_EQ(back.audit->observed_steps, plan.audit->observed_steps);
  ASSERT_EQ(back.audit->breaches.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    const AuditBreach &x = back.audit->breaches[i],
                      &y = plan.audit->breaches[i];
    EXPECT_EQ(x.agent, y.agent);
    EXPECT_EQ(x.step_from, y.step_from);
    EXPECT_EQ(x.step_to, y.step_to);
    EXPECT_EQ(x.zone, y.zone);
    EXPECT_EQ(x.depth, y.depth);  // bit-exact
  }
  EXPECT_EQ(back.audit->never_observed, plan.audit->never_observed);
  ASSERT_EQ(back.secure_meetings.size(), 1u);
  const SecureMeeting& m = back.secure_meetings[0];
  EXPECT_EQ(m.name, "secure/1");
  EXPECT_EQ(m.agent_a, 1);
  EXPECT_EQ(m.agent_b, 0);
  EXPECT_EQ(m.window, (StepWindow{2, 4}));
  EXPECT_EQ(m.distance, 0.9);
  EXPECT_EQ(m.gap_from, -1);
  EXPECT_EQ(m.gap_to, 3);
  EXPECT_EQ(m.zone, "vault");
}

TEST(PlanAuditIo, SecureVerdictRoundTrips) {
  Plan plan = AuditedPlan();
  plan.audit = AuditReport{};
  plan.audit->observed_steps = {{0, 6}, {0, 6}, {0, 6}};
  plan.secure_meetings.clear();
  const Plan back = PlanFromJson(PlanToJson(plan), "p.json");
  ASSERT_TRUE(back.audit.has_value());
  EXPECT_TRUE(back.audit->secure);
  EXPECT_TRUE(back.audit->breaches.empty());
  EXPECT_TRUE(back.secure_meetings.empty());
}

TEST(PlanAuditIo, JsonNamesAgentsAndWritesOpenEndsAsNull) {
  const auto json = nlohmann::json::parse(PlanToJson(AuditedPlan()));
  const auto& audit = json.at("audit");
  EXPECT_EQ(audit["verdict"], "insecure");
  EXPECT_EQ(audit["observed_steps"][0]["agent"], "a");
  EXPECT_EQ(audit["observed_steps"][0]["steps"],
            nlohmann::json::array({0, 3, 6}));
  EXPECT_EQ(audit["breaches"][1]["agent"], "b");
  EXPECT_TRUE(audit["breaches"][1]["to"].is_null());
  EXPECT_EQ(audit["never_observed"], nlohmann::json::array({"c"}));
  EXPECT_EQ(json["secure_meetings"][0]["agents"],
            nlohmann::json::array({"b", "a"}));
  EXPECT_TRUE(json["secure_meetings"][0]["gap"]["from"].is_null());
  // The standalone section (vigil audit --json) is the same object.
  const Plan plan = AuditedPlan();
  EXPECT_EQ(nlohmann::json::parse(AuditToJson(*plan.audit, plan.agent_names)),
            audit);
}

TEST(PlanAuditIo, PlansWithoutAuditHaveNoSection) {
  Plan plan = AuditedPlan();
  plan.audit.reset();
  plan.secure_meetings.clear();
  const auto json = nlohmann::json::parse(PlanToJson(plan));
  EXPECT_FALSE(json.contains("audit"));
  EXPECT_FALSE(json.contains("secure_meetings"));
  EXPECT_FALSE(PlanFromJson(json.dump(), "p.json").audit.has_value());
}

// The message of reading `json` after `edit`.
std::string Rejection(void (*edit)(nlohmann::json*)) {
  auto json = nlohmann::json::parse(PlanToJson(AuditedPlan()));
  edit(&json);
  try {
    PlanFromJson(json.dump(), "p.json");
  } catch (const PlanError& error) {
    EXPECT_EQ(error.kind(), PlanError::Kind::kBadData);
    return error.what();
  }
  return "accepted";
}

TEST(PlanAuditIo, ReaderRejections) {
  EXPECT_EQ(
      Rejection([](nlohmann::json* j) { (*j)["audit"]["verdict"] = "maybe"; }),
      "p.json: audit.verdict: expected secure or insecure, got 'maybe'");
  EXPECT_EQ(Rejection([](nlohmann::json* j) {
              (*j)["audit"]["breaches"][0]["agent"] = "zed";
            }),
            "p.json: audit.breaches[0].agent: unknown agent 'zed'");
  EXPECT_EQ(Rejection([](nlohmann::json* j) {
              (*j)["audit"]["observed_steps"][1]["steps"][0] = 7;
            }),
            "p.json: audit.observed_steps[1].steps[0]: expected a step in "
            "0..6, got 7");
  EXPECT_EQ(Rejection([](nlohmann::json* j) {
              (*j)["audit"]["breaches"][0].erase("from");
            }),
            "p.json: audit.breaches[0]: from: missing (required; null for an "
            "open end)");
  EXPECT_EQ(Rejection([](nlohmann::json* j) {
              (*j)["audit"].erase("observed_steps");
            }),
            "p.json: audit.observed_steps: missing (required)");
  EXPECT_EQ(Rejection([](nlohmann::json* j) {
              (*j)["secure_meetings"][0]["window"] = {4, 2};
            }),
            "p.json: secure_meetings[0].window: expected first <= last");
  EXPECT_EQ(Rejection([](nlohmann::json* j) {
              (*j)["secure_meetings"][0]["agents"] = {"a"};
            }),
            "p.json: secure_meetings[0].agents: expected two agent names");
}

}  // namespace
}  // namespace vigil
