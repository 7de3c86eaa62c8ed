// What every console shares: the decision record and the scripted console's timing (console_core.hpp).
#include "console_core.hpp"

#include <gtest/gtest.h>

namespace groundcell::console {
namespace {

constexpr int64_t kS = 1'000'000'000;

groundcell::ApprovalRequest Request() {
  groundcell::ApprovalRequest r;
  r.id(900);
  r.content_sha256("ab12cd34ef56ab12cd34ef56ab12cd34ef56ab12cd34ef56ab12cd34ef56ab12");
  r.prov().root_id(5);
  r.prov().turn_id(6);
  r.prov().dialogue("case-1");
  return r;
}

TEST(ConsoleCoreTest, ADecisionNamesItsRequestAndTheHashShownAndHasAStableId) {
  const groundcell::ApprovalRequest r = Request();
  const auto a = MakeDecision(r, "web", "shift_lead", DECISION_APPROVE, r.content_sha256().to_string(), "", 10 * kS);
  EXPECT_EQ(a.parent_id(), 900u);
  EXPECT_EQ(a.approver(), "shift_lead");
  EXPECT_EQ(a.console(), "web");
  EXPECT_EQ(a.content_sha256(), r.content_sha256());
  EXPECT_EQ(a.prov().root_id(), 5u);
  EXPECT_EQ(a.prov().turn_id(), 6u);
  EXPECT_EQ(a.prov().dialogue(), "case-1");
  // the same decision later has the same ID; another decision, approver or hash another one
  EXPECT_EQ(MakeDecision(r, "web", "shift_lead", DECISION_APPROVE, r.content_sha256().to_string(), "", 20 * kS).id(),
            a.id());
  EXPECT_NE(MakeDecision(r, "web", "shift_lead", DECISION_DENY, r.content_sha256().to_string(), "", 0).id(), a.id());
  EXPECT_NE(MakeDecision(r, "web", "other", DECISION_APPROVE, r.content_sha256().to_string(), "", 0).id(), a.id());
  EXPECT_NE(MakeDecision(r, "web", "shift_lead", DECISION_APPROVE, OtherHash(r.content_sha256().to_string()), "", 0).id(),
            a.id());
}

TEST(ConsoleCoreTest, ScriptedTimingAndTheOtherHash) {
  ScriptedApproval a;
  EXPECT_EQ(ScriptedDecisionTime(a, 10 * kS, 40 * kS), 10 * kS);
  a.after_s = 1.5;
  EXPECT_EQ(ScriptedDecisionTime(a, 10 * kS, 40 * kS), 10 * kS + 3 * kS / 2);
  a.decision = "late";
  EXPECT_EQ(ScriptedDecisionTime(a, 10 * kS, 40 * kS), 40 * kS + kS / 2);
  a.decision = "timeout";
  EXPECT_FALSE(ScriptedDecisionTime(a, 10 * kS, 40 * kS));
  const std::string h = Request().content_sha256().to_string();
  EXPECT_NE(OtherHash(h), h);
  EXPECT_EQ(OtherHash(h).size(), h.size());
  EXPECT_EQ(OtherHash(h).substr(0, 63), h.substr(0, 63));
}

}  // namespace
}  // namespace groundcell::console
