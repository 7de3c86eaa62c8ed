// Turns in flight: which stage holds each, when it is due to be closed, and that an ended turn
// (a verdict, the path's terminal record) is never closed again.
#include "inflight_core.hpp"

#include <gtest/gtest.h>

namespace groundcell::watchdog {
namespace {

constexpr int64_t kMs = 1000000;

groundcell::Provenance Prov(uint64_t turn, int64_t expires) {
  groundcell::Provenance p;
  p.turn_id(turn);
  p.expires_wall_ns(expires);
  p.deadline_wall_ns(expires + 1000 * kMs);
  return p;
}

TEST(InflightCore, AtMostMaxDueTurnsAreTakenAndTheRestStayFollowed) {
  InflightCore c(STAGE_GEOMETRY);
  for (uint64_t turn = 1; turn <= 5; ++turn) c.OnRecord("gc/instruction", turn, Prov(turn, 100 * kMs), {}, 0);
  EXPECT_EQ(c.TakeDue(500 * kMs, 0, 2).size(), 2U);
  EXPECT_EQ(c.in_flight(), 3U);
  EXPECT_EQ(c.TakeDue(500 * kMs, 0).size(), 3U);
  EXPECT_EQ(c.in_flight(), 0U);
}

TEST(InflightCore, DueAtItsRecordsExpiryPlusGraceWaitingOnTheNextStage) {
  InflightCore c(STAGE_GEOMETRY);
  c.OnRecord("gc/instruction", 1, Prov(1, 100 * kMs), {}, 0);
  c.OnRecord("gc/candidate", 2, Prov(1, 300 * kMs), {}, 0);
  EXPECT_EQ(c.in_flight(), 1U);
  EXPECT_TRUE(c.TakeDue(320 * kMs, 50 * kMs).empty());  // within the grace
  const auto due = c.TakeDue(350 * kMs, 50 * kMs);
  ASSERT_EQ(due.size(), 1U);
  EXPECT_EQ(due[0].waiting_on, STAGE_SCHEMA);
  EXPECT_EQ(due[0].topic, "gc/candidate");
  EXPECT_EQ(due[0].record, 2U);
  EXPECT_EQ(c.in_flight(), 0U);
  EXPECT_TRUE(c.TakeDue(10000 * kMs, 0).empty());  // closed once
  c.OnRecord("gc/intent", 3, Prov(1, 400 * kMs), {}, 0);  // a late record of a closed turn
  EXPECT_EQ(c.in_flight(), 0U);
}

TEST(InflightCore, AnApprovalRequestHoldsTheTurnForThePersonsWindowAndSentEndsIt) {
  InflightCore c(STAGE_APPROVAL);
  c.OnRecord("gc/projected", 1, Prov(1, 100 * kMs), {}, 0);
  // the request has an expiry of its own, far past the projection's (the approval timeout)
  groundcell::Provenance request = Prov(1, 30000 * kMs);
  c.OnRecord("gc/approval_request", 2, request, {}, 50 * kMs);
  EXPECT_TRUE(c.TakeDue(5000 * kMs, 50 * kMs).empty());  // the person may still decide
  c.OnRecord("gc/projected", 1, Prov(1, 100 * kMs), {}, 60 * kMs);  // a repeat of the earlier record
  EXPECT_TRUE(c.TakeDue(5000 * kMs, 50 * kMs).empty());
  const auto due = c.TakeDue(30050 * kMs, 50 * kMs);  // nobody ended it: the approval gate is lost
  ASSERT_EQ(due.size(), 1U);
  EXPECT_EQ(due[0].waiting_on, STAGE_APPROVAL);
  EXPECT_EQ(due[0].topic, "gc/approval_request");
  // another turn's Sent ends it: the controller is not deployed, so Sent is the path's end
  c.OnRecord("gc/projected", 5, Prov(4, 100 * kMs), {}, 0);
  c.OnRecord("gc/approval_request", 6, Prov(4, 30000 * kMs), {}, 0);
  c.OnRecord("gc/sent", 7, Prov(4, 31000 * kMs), {}, 10 * kMs);
  EXPECT_EQ(c.in_flight(), 0U);
}

TEST(InflightCore, ATurnReadLateIsGivenAsLongAgainBeforeItIsClosed) {
  InflightCore c(STAGE_GEOMETRY);
  c.OnRecord("gc/candidate", 2, Prov(1, 100 * kMs), {}, 450 * kMs, 400 * kMs);  // read 400 ms after its write
  c.OnRecord("gc/candidate", 8, Prov(7, 100 * kMs), {}, 450 * kMs, 0);
  const auto first = c.TakeDue(460 * kMs, 50 * kMs);
  ASSERT_EQ(first.size(), 1U);
  EXPECT_EQ(first[0].prov.turn_id(), 7U);
  EXPECT_TRUE(c.TakeDue(549 * kMs, 50 * kMs).empty());  // 100 + 50 + 400
  EXPECT_EQ(c.TakeDue(550 * kMs, 50 * kMs).size(), 1U);
}

TEST(InflightCore, ADueTurnIsHeldWhileItsGateJustJoinedButNotPastItsDeadline) {
  InflightCore c(STAGE_GEOMETRY);
  // the schema gate (which answers gc/candidate) just joined: hold its turns until 400 ms
  const InflightCore::HoldUntil hold = [](Stage s) { return s == STAGE_SCHEMA ? 400 * kMs : 0; };
  c.OnRecord("gc/candidate", 2, Prov(1, 100 * kMs), {}, 0);  // deadline 1100 ms
  c.OnRecord("gc/intent", 6, Prov(5, 100 * kMs), {}, 0);     // grounding's: not held
  const auto grounding = c.TakeDue(200 * kMs, 50 * kMs, SIZE_MAX, hold);
  ASSERT_EQ(grounding.size(), 1U);
  EXPECT_EQ(grounding[0].waiting_on, STAGE_GROUNDING);
  EXPECT_TRUE(c.TakeDue(399 * kMs, 50 * kMs, SIZE_MAX, hold).empty());
  EXPECT_EQ(c.TakeDue(400 * kMs, 50 * kMs, SIZE_MAX, hold).size(), 1U);
  const InflightCore::HoldUntil long_hold = [](Stage) { return 5000 * kMs; };
  c.OnRecord("gc/candidate", 4, Prov(3, 100 * kMs), {}, 0);
  EXPECT_TRUE(c.TakeDue(1149 * kMs, 50 * kMs, SIZE_MAX, long_hold).empty());
  EXPECT_EQ(c.TakeDue(1150 * kMs, 50 * kMs, SIZE_MAX, long_hold).size(), 1U);  // its deadline plus the grace
}

TEST(InflightCore, AnEarlierStagesLateRecordDoesNotMoveTheTurnBack) {
  InflightCore c(STAGE_GEOMETRY);
  c.OnRecord("gc/intent", 3, Prov(1, 500 * kMs), {}, 0);
  c.OnRecord("gc/candidate", 2, Prov(1, 100 * kMs), {}, 0);
  EXPECT_TRUE(c.TakeDue(200 * kMs, 0).empty());
  const auto due = c.TakeDue(500 * kMs, 0);
  ASSERT_EQ(due.size(), 1U);
  EXPECT_EQ(due[0].waiting_on, STAGE_GROUNDING);
}

TEST(InflightCore, AVerdictOrTheTerminalRecordEndsTheTurn) {
  InflightCore c(STAGE_GEOMETRY);
  c.OnRecord("gc/instruction", 1, Prov(1, 100 * kMs), {}, 0);
  c.OnRecord("gc/instruction", 5, Prov(5, 100 * kMs), {}, 0);
  c.OnVerdict(Prov(1, 0), 0);
  c.OnRecord("gc/projected", 9, Prov(5, 100 * kMs), {}, 0);  // geometry is the furthest deployed stage
  EXPECT_EQ(c.in_flight(), 0U);
  EXPECT_TRUE(c.TakeDue(10000 * kMs, 0).empty());
}

TEST(InflightCore, RecordsWithoutATurnAreNotFollowed) {
  InflightCore c(STAGE_GEOMETRY);
  c.OnRecord("gc/instruction", 1, Prov(0, 100 * kMs), {}, 0);
  EXPECT_EQ(c.in_flight(), 0U);
}

TEST(InflightCore, BoundedTurns) {
  InflightCore c(STAGE_GEOMETRY, 2);
  for (uint64_t t = 1; t <= 5; ++t) c.OnRecord("gc/instruction", t, Prov(t, 100 * kMs), {}, 0);
  EXPECT_EQ(c.in_flight(), 2U);
}


}  // namespace
}  // namespace groundcell::watchdog
