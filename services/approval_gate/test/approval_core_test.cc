// The approval gate's book of requests: what each decision leads to (approval_core.hpp).
#include "approval_core.hpp"

#include <gtest/gtest.h>

namespace groundcell::approval {
namespace {

constexpr int64_t kS = 1'000'000'000;
const std::string kHash = "3f1a9c0e5b7d2468ace013579bdf2468ace013579bdf2468ace013579bdf2468";

ApprovalBook Book() { return ApprovalBook({"alice", "bob"}, 30.0); }

DecisionIn Decision(const Request& r, const std::string& approver, groundcell::Decision d = DECISION_APPROVE,
                    const std::string& hash = kHash) {
  DecisionIn in;
  in.id = 77;
  in.request_id = r.id;
  in.approver = approver;
  in.decision = d;
  in.content_sha256 = hash;
  return in;
}

TEST(ApprovalBookTest, AnApprovalFromAnAuthorisedApproverForTheShownHashSends) {
  ApprovalBook book = Book();
  const Request r = book.Open(100, 5, kHash, 10 * kS);
  EXPECT_EQ(r.expires_wall_ns, 40 * kS);
  EXPECT_NE(r.id, 0u);
  const Decided d = book.Decide(Decision(r, "alice"), "", 12 * kS);
  EXPECT_EQ(d.kind, Decided::Kind::kSend);
  EXPECT_EQ(d.reason, REASON_NONE);
  EXPECT_TRUE(d.ends_turn);
  EXPECT_FALSE(d.security_event);
  ASSERT_TRUE(d.request);
  EXPECT_EQ(d.request->projected_id, 100u);
  EXPECT_EQ(book.open(), 0u);
}

TEST(ApprovalBookTest, DenyUnknownApproverAndAnotherHashEndTheTurnClosed) {
  ApprovalBook book = Book();
  const Request a = book.Open(1, 1, kHash, 0);
  const Decided denied = book.Decide(Decision(a, "bob", DECISION_DENY), "", kS);
  EXPECT_EQ(denied.kind, Decided::Kind::kDenied);
  EXPECT_EQ(denied.reason, REASON_APPROVAL_DENIED);
  EXPECT_FALSE(denied.security_event);

  const Request b = book.Open(2, 2, kHash, 0);
  const Decided stranger = book.Decide(Decision(b, "mallory"), "", kS);
  EXPECT_EQ(stranger.kind, Decided::Kind::kNotAuthorized);
  EXPECT_EQ(stranger.reason, REASON_NOT_AUTHORIZED);
  EXPECT_TRUE(stranger.security_event);
  EXPECT_TRUE(stranger.ends_turn);

  const Request c = book.Open(3, 3, kHash, 0);
  std::string other = kHash;
  other[0] = '4';
  const Decided wrong = book.Decide(Decision(c, "alice", DECISION_APPROVE, other), "", kS);
  EXPECT_EQ(wrong.kind, Decided::Kind::kNotAuthorized);
  EXPECT_TRUE(wrong.security_event);
  EXPECT_NE(wrong.detail.find("not what was shown"), std::string::npos) << wrong.detail;

  const Request e = book.Open(4, 4, kHash, 0);
  const Decided none = book.Decide(Decision(e, "alice", DECISION_NONE), "", kS);
  EXPECT_EQ(none.reason, REASON_NOT_AUTHORIZED);
}

TEST(ApprovalBookTest, ADecisionFromAConsoleThatMayNotDecideAsItsApproverEndsTheTurnClosed) {
  ApprovalBook book = Book();
  const Request r = book.Open(5, 5, kHash, 0);
  DecisionIn in = Decision(r, "alice");
  in.console_refused = "identity console-bob may not decide as 'alice'";
  const Decided d = book.Decide(in, "", kS);
  EXPECT_EQ(d.kind, Decided::Kind::kNotAuthorized);
  EXPECT_EQ(d.reason, REASON_NOT_AUTHORIZED);
  EXPECT_TRUE(d.security_event);
  EXPECT_EQ(d.detail, "a decision as 'alice': identity console-bob may not decide as 'alice'");
}

TEST(ApprovalBookTest, ApprovedOnEvidenceThatNoLongerHoldsIsStaleNeverSent) {
  ApprovalBook book = Book();
  const Request r = book.Open(9, 9, kHash, 0);
  const Decided d = book.Decide(Decision(r, "alice"), "bracket o1 moved 14 mm in a newer observation", 5 * kS);
  EXPECT_EQ(d.kind, Decided::Kind::kStale);
  EXPECT_EQ(d.reason, REASON_STALE_OBSERVATION);
  EXPECT_NE(d.detail.find("moved 14 mm"), std::string::npos);
}

TEST(ApprovalBookTest, NoDecisionWithinTheTimeoutFailsClosedAndALateOneChangesNothing) {
  ApprovalBook book = Book();
  const Request r = book.Open(1, 1, kHash, 0);
  const Request s = book.Open(2, 2, kHash, 20 * kS);
  EXPECT_TRUE(book.TakeExpired(30 * kS).empty());  // at the timeout itself, still open
  const auto expired = book.TakeExpired(30 * kS + 1);
  ASSERT_EQ(expired.size(), 1u);
  EXPECT_EQ(expired[0].id, r.id);
  EXPECT_EQ(book.open(), 1u);
  const Decided late = book.Decide(Decision(r, "alice"), "", 31 * kS);
  EXPECT_EQ(late.kind, Decided::Kind::kAlreadyEnded);
  EXPECT_FALSE(late.ends_turn);
  EXPECT_EQ(late.reason, REASON_NONE);
  // a decision past the timeout before the gate swept it still fails closed
  const Decided past = book.Decide(Decision(s, "alice"), "", 51 * kS);
  EXPECT_EQ(past.kind, Decided::Kind::kLate);
  EXPECT_EQ(past.reason, REASON_APPROVAL_TIMEOUT);
  EXPECT_TRUE(past.ends_turn);
}

TEST(ApprovalBookTest, ASecondDecisionIsAuditedAndAForgedRequestEndsNothing) {
  ApprovalBook book = Book();
  const Request r = book.Open(1, 1, kHash, 0);
  EXPECT_EQ(book.Decide(Decision(r, "alice"), "", kS).kind, Decided::Kind::kSend);
  const Decided again = book.Decide(Decision(r, "bob", DECISION_DENY), "", 2 * kS);
  EXPECT_EQ(again.kind, Decided::Kind::kAlreadyEnded);
  EXPECT_FALSE(again.ends_turn);
  EXPECT_FALSE(again.security_event);
  Request forged;
  forged.id = 12345;
  const Decided unknown = book.Decide(Decision(forged, "alice"), "", 2 * kS);
  EXPECT_EQ(unknown.kind, Decided::Kind::kUnknownRequest);
  EXPECT_TRUE(unknown.security_event);
  EXPECT_FALSE(unknown.ends_turn);
  EXPECT_FALSE(unknown.request);
}

TEST(ApprovalBookTest, TheSameProjectionAgainOpensNothingNew) {
  ApprovalBook book = Book();
  const Request r = book.Open(1, 1, kHash, 0);
  const Request again = book.Open(1, 1, kHash, 5 * kS);  // a transient-local repeat
  EXPECT_EQ(again.id, r.id);
  EXPECT_EQ(again.expires_wall_ns, r.expires_wall_ns);
  EXPECT_EQ(book.open(), 1u);
  book.Decide(Decision(r, "alice"), "", kS);
  const Request after = book.Open(1, 1, kHash, 6 * kS);  // repeated after its decision
  EXPECT_EQ(after.id, r.id);
  EXPECT_EQ(book.open(), 0u);
}

}  // namespace
}  // namespace groundcell::approval
