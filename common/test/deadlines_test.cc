// Wall-clock deadlines: a turn's deadline and each record's expiry, the turn-closing verdict,
// and Pending's refusal of what expired (before it arrived or while it waited).
#include "groundcell/deadlines.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <vector>

#include "gc_records_fast.hpp"
#include "groundcell/pending.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/topics.hpp"

namespace groundcell {
namespace {

constexpr int64_t kMs = 1'000'000;

Budgets TestBudgets() {
  Budgets b;
  b.end_to_end_s = 2.0;
  b.stage_s = {{STAGE_PROPOSER, 0.25}, {STAGE_SCHEMA, 0.25}, {STAGE_GROUNDING, 0.75}};
  return b;
}

TEST(Deadlines, StartTurnSetsTurnDeadlineAndTheProposersExpiry) {
  groundcell::Provenance p;
  StartTurn(p, 42, TestBudgets(), 1000 * kMs);
  EXPECT_EQ(p.turn_id(), 42U);
  EXPECT_EQ(p.deadline_wall_ns(), 3000 * kMs);
  EXPECT_EQ(p.expires_wall_ns(), 1250 * kMs);
}

TEST(Deadlines, ChildCarriesTheTurnAndNeverExpiresPastTheDeadline) {
  groundcell::Provenance in;
  in.root_id(7);
  in.dialogue("d1");
  StartTurn(in, 7, TestBudgets(), 0);
  const groundcell::Provenance c = ChildProvenance("grounding_gate", in, {}, 0.3, 0.75, 100 * kMs);
  EXPECT_EQ(c.publisher(), "grounding_gate");
  EXPECT_EQ(c.root_id(), 7U);
  EXPECT_EQ(c.turn_id(), 7U);
  EXPECT_EQ(c.dialogue(), "d1");
  EXPECT_EQ(c.deadline_wall_ns(), 2000 * kMs);
  EXPECT_EQ(c.expires_wall_ns(), 850 * kMs);
  EXPECT_EQ(c.published_wall_ns(), 100 * kMs);
  // late in the turn the stage's budget is cut at the deadline
  EXPECT_EQ(ChildProvenance("g", in, {}, 0.3, 0.75, 1900 * kMs).expires_wall_ns(), 2000 * kMs);
  // a terminal record (a verdict) has no expiry of its own
  EXPECT_EQ(ChildProvenance("g", in, {}, 0.3, 0, 100 * kMs).expires_wall_ns(), 0);
}

TEST(Deadlines, ExpiredAtTheExpiryAndNeverWithoutOne) {
  groundcell::Provenance p;
  EXPECT_FALSE(Expired(p, INT64_MAX));
  p.expires_wall_ns(500);
  EXPECT_FALSE(Expired(p, 499));
  EXPECT_TRUE(Expired(p, 500));
}

TEST(Deadlines, OneClosingVerdictIdPerTurnWhoeverPublishesIt) {
  groundcell::Provenance in;
  StartTurn(in, 99, TestBudgets(), 0);
  const auto a = MakeDeadlineVerdict("grounding_gate", STAGE_GROUNDING, 5, in, {}, REASON_DEADLINE_MISSED, "late", 1);
  const auto b = MakeDeadlineVerdict("watchdog", STAGE_WATCHDOG, 6, in, {}, REASON_GATE_UNAVAILABLE, "lost", 2);
  EXPECT_EQ(a.id(), b.id());
  EXPECT_EQ(a.outcome(), OUTCOME_REJECT);
  EXPECT_EQ(a.reason(), REASON_DEADLINE_MISSED);
  EXPECT_EQ(b.reason(), REASON_GATE_UNAVAILABLE);
  EXPECT_EQ(a.parent_id(), 5U);
  EXPECT_EQ(a.prov().turn_id(), 99U);
  EXPECT_EQ(a.prov().expires_wall_ns(), 0);
  groundcell::Provenance other;
  StartTurn(other, 100, TestBudgets(), 0);
  EXPECT_NE(MakeDeadlineVerdict("g", STAGE_GROUNDING, 5, other, {}, REASON_DEADLINE_MISSED, "late", 1).id(), a.id());
}

TEST(Deadlines, AfterTheGraceAFollowedTurnIsTheWatchdogsToClose) {
  groundcell::Provenance p;
  p.turn_id(5);
  p.expires_wall_ns(1000 * kMs);
  EXPECT_FALSE(LeftToWatchdog(p, 1000 * kMs + kCloseGraceNs));
  EXPECT_TRUE(LeftToWatchdog(p, 1001 * kMs + kCloseGraceNs));
  // a record the watchdog does not follow (no turn, or no expiry of its own) is always the gate's
  p.turn_id(0);
  EXPECT_FALSE(LeftToWatchdog(p, INT64_MAX));
  p.turn_id(5);
  p.expires_wall_ns(0);
  EXPECT_FALSE(LeftToWatchdog(p, INT64_MAX));
}

TEST(Deadlines, ConsumerOfEachTopic) {
  EXPECT_EQ(ConsumerOf("gc/instruction"), STAGE_PROPOSER);
  EXPECT_EQ(ConsumerOf("gc/answer"), STAGE_PROPOSER);
  EXPECT_EQ(ConsumerOf("gc/candidate"), STAGE_SCHEMA);
  EXPECT_EQ(ConsumerOf("gc/intent"), STAGE_GROUNDING);
  EXPECT_EQ(ConsumerOf("gc/grounded"), STAGE_FRESHNESS);
  EXPECT_EQ(ConsumerOf("gc/fresh"), STAGE_PRECONDITION);
  EXPECT_EQ(ConsumerOf("gc/proposal"), STAGE_GEOMETRY);
  EXPECT_EQ(ConsumerOf("gc/projected"), STAGE_APPROVAL);
  EXPECT_EQ(ConsumerOf("gc/verdict"), STAGE_NONE);
  EXPECT_EQ(ConsumerOf("gc/heartbeat"), STAGE_NONE);
}

TEST(Deadlines, EvidencePastItsWallClockLimitIsNamed) {
  const CellConfig cell = LoadCell(DefaultCellFile());
  const double limit = cell.freshness_s.at(EVIDENCE_KIND_INSTANCE);
  const int64_t observed = 1'000'000'000'000;
  groundcell::EvidenceLink e;
  e.kind(EVIDENCE_KIND_INSTANCE);
  e.entity(3);
  e.field("pose");
  e.observed_wall_ns(observed);
  groundcell::EvidenceLink calibration;  // no observation time: never aged
  calibration.kind(EVIDENCE_KIND_CALIBRATION);
  const std::vector<groundcell::EvidenceLink> evidence{calibration, e};
  const auto at = [&](double s) { return observed + static_cast<int64_t>(s * 1e9); };
  EXPECT_EQ(EvidencePastWallLimit(evidence, cell, at(limit * 0.9)), "");
  const std::string aged = EvidencePastWallLimit(evidence, cell, at(limit + 0.25));
  EXPECT_EQ(aged.rfind("instance 3 (pose) was observed ", 0), 0u) << aged;
  EXPECT_NE(aged.find("past the instance limit"), std::string::npos) << aged;
  e.observed_wall_ns(0);  // a replay judged on the recording clock: no wall-clock age
  EXPECT_EQ(EvidencePastWallLimit({e}, cell, at(100)), "");
}

TEST(Deadlines, PipelineTopicsCarryTheDefaultCellsBudgetsAsDeadlineAndLifespan) {
  const CellConfig cell = LoadCell(DefaultCellFile());
  for (const std::string file : {"groundcell.xml", "groundcell_udpv4.xml"}) {
    const QosLibrary lib = QosLibrary::LoadFastDdsXml(std::string(GC_SOURCE_DIR) + "/qos/fastdds/" + file);
    EXPECT_EQ(BudgetQosMismatches(cell.budgets, lib), std::vector<std::string>{}) << file;
    const QosProfile* intent = lib.Writer("pipeline.intent");
    ASSERT_NE(intent, nullptr);
    EXPECT_EQ(*intent->lifespan, std::chrono::nanoseconds(2'000'000'000));  // the writer keeps it for the turn
    EXPECT_EQ(*lib.Reader("pipeline.intent")->lifespan, std::chrono::nanoseconds(750'000'000));
  }
  // a cell whose grounding budget differs from the profile is named: both deadlines, the reader's lifespan
  Budgets other = cell.budgets;
  other.stage_s[STAGE_GROUNDING] = 0.5;
  const auto m = BudgetQosMismatches(other, QosLibrary::LoadFastDdsXml(DefaultQosFile()));
  ASSERT_EQ(m.size(), 3U);
  EXPECT_EQ(m[0], "gc/intent: writer profile 'pipeline.intent' has deadline 750 ms, the grounding budget is 500 ms");
  EXPECT_EQ(m[1], "gc/intent: reader profile 'pipeline.intent' has lifespan 750 ms, the grounding budget is 500 ms");
  // and one whose turn budget differs, every writer's lifespan
  Budgets longer = cell.budgets;
  longer.end_to_end_s = 3.0;
  const auto w = BudgetQosMismatches(longer, QosLibrary::LoadFastDdsXml(DefaultQosFile()));
  ASSERT_FALSE(w.empty());
  EXPECT_NE(std::find(w.begin(), w.end(),
                      "gc/intent: writer profile 'pipeline.intent' has lifespan 2 s, the end-to-end budget is 3 s"),
            w.end())
      << ::testing::PrintToString(w);
}

TEST(Deadlines, StagesAndTheirServices) {
  EXPECT_EQ(ServiceOfStage(STAGE_GROUNDING), "grounding_gate");
  EXPECT_EQ(ServiceOfStage(STAGE_PROPOSER), "language_proposer");
  EXPECT_EQ(ServiceOfStage(STAGE_WATCHDOG), "");
  EXPECT_EQ(StageOfService("schema_gate"), STAGE_SCHEMA);
  EXPECT_EQ(StageOfService("ledger"), STAGE_NONE);
  EXPECT_EQ(FurthestStage({"watchdog", "schema_gate", "language_proposer", "geometry_gate", "ledger"}), STAGE_GEOMETRY);
  EXPECT_EQ(FurthestStage({"watchdog", "ledger"}), STAGE_NONE);
}

groundcell::IntentRecord Intent(uint64_t id, int64_t expires) {
  groundcell::IntentRecord r;
  r.id(id);
  r.prov().expires_wall_ns(expires);
  return r;
}

TEST(Pending, ExpiredOnArrivalIsRefusedNeverJudged) {
  std::vector<uint64_t> judged, refused;
  Pending<groundcell::IntentRecord> p([&](const auto& r) { judged.push_back(r.id()); return true; },
                                      [&](const auto& r) { refused.push_back(r.id()); }, 1'000'000'000);
  p.Offer(Intent(1, WallNowNs() - 1));
  p.Offer(Intent(2, WallNowNs() + 60'000 * kMs));
  EXPECT_EQ(refused, std::vector<uint64_t>{1});
  EXPECT_EQ(judged, std::vector<uint64_t>{2});
  EXPECT_EQ(p.size(), 0U);
}

TEST(Pending, WaitsForEvidenceUntilItsExpiryThenRefuses) {
  bool evidence = false;
  std::vector<uint64_t> judged, refused;
  Pending<groundcell::IntentRecord> p(
      [&](const auto& r) {
        if (!evidence) return false;
        judged.push_back(r.id());
        return true;
      },
      [&](const auto& r) { refused.push_back(r.id()); }, 1'000'000'000);
  p.Offer(Intent(1, WallNowNs() + 60'000 * kMs));  // a minute to wait
  p.Offer(Intent(2, WallNowNs() + 20 * kMs));      // 20 ms to wait
  EXPECT_EQ(p.size(), 2U);
  EXPECT_GT(p.oldest_since_ns(), 0);
  p.Retry();
  EXPECT_EQ(p.size(), 2U);  // no evidence yet, nothing expired: both still wait
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  p.Retry();
  EXPECT_EQ(refused, std::vector<uint64_t>{2});  // its expiry passed while it waited
  EXPECT_TRUE(judged.empty());
  evidence = true;
  p.Retry();
  EXPECT_EQ(judged, std::vector<uint64_t>{1});
  EXPECT_EQ(p.size(), 0U);
  EXPECT_EQ(p.oldest_since_ns(), 0);
}

TEST(Pending, ARecordWithoutExpiryWaitsTheFallback) {
  std::vector<uint64_t> refused;
  Pending<groundcell::IntentRecord> p([](const auto&) { return false; },
                                      [&](const auto& r) { refused.push_back(r.id()); }, 10 * kMs);
  p.Offer(Intent(3, 0));
  p.Retry();
  EXPECT_TRUE(refused.empty());
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  p.Retry();
  EXPECT_EQ(refused, std::vector<uint64_t>{3});
}

}  // namespace
}  // namespace groundcell
