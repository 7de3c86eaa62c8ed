// The language proposer, schema gate, grounding gate and freshness gate as services over the
// in-memory bus: an instruction naming a scene session, that session's snapshots, and what comes
// out at the end of the chain.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <memory>
#include <string>
#include <vector>

#include "freshness_gate_node.hpp"
#include "gc_records_fast.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/memory_bus.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/topics.hpp"
#include "grounding_gate_node.hpp"
#include "language_proposer_node.hpp"
#include "scene_frames.hpp"
#include "schema_gate_node.hpp"

namespace groundcell {
namespace {

ServiceOptions Options(const std::string& name) {
  ServiceOptions o;
  o.name = name;
  o.cell = DefaultCellFile();
  return o;
}

/** Frame `index` of `count` of session "s1": a blue bracket at (x, 0.12) and a red cap, seen at `at`. */
groundcell::SceneSnapshot Frame(uint32_t index, uint32_t count, double at, double x) {
  groundcell::SceneSnapshot s = testing::EmptyFrame(0x5000 + index, index, count, at);
  testing::AddObject(s, 1, "bracket_slotted", "blue", x, 0.12);
  testing::AddObject(s, 2, "cap", "red", 0.45, -0.15);
  return s;
}

class GroundingChainTest : public ::testing::Test {
 protected:
  GroundingChainTest()
      : bus_(QosLibrary::LoadFastDdsXml(DefaultQosFile())),
        schema_ctx_(Options("schema_gate"), bus_, MakeStderrJsonLogger("schema_gate")),
        proposer_ctx_(Options("language_proposer"), bus_, MakeStderrJsonLogger("language_proposer")),
        grounding_ctx_(Options("grounding_gate"), bus_, MakeStderrJsonLogger("grounding_gate")),
        freshness_ctx_(Options("freshness_gate"), bus_, MakeStderrJsonLogger("freshness_gate")) {
    subs_.push_back(bus_.Subscribe(
        topics::kGrounded, [this](const groundcell::GroundedTask& t, const SampleInfo&) { grounded_.push_back(t); }));
    subs_.push_back(bus_.Subscribe(
        topics::kFresh, [this](const groundcell::GroundedTask& t, const SampleInfo&) { fresh_.push_back(t); }));
    subs_.push_back(bus_.Subscribe(
        topics::kVerdict, [this](const groundcell::GateVerdict& v, const SampleInfo&) { verdicts_.push_back(v); }));
    freshness_ = std::make_unique<freshness::FreshnessGate>(freshness_ctx_);
    grounding_ = std::make_unique<grounding::GroundingGate>(grounding_ctx_);
    schema_ = std::make_unique<schema::SchemaGate>(schema_ctx_);
    proposer_ = std::make_unique<proposer::LanguageProposer>(proposer_ctx_);
    subs_.push_back(bus_.Subscribe(topics::kSecurity, [this](const groundcell::SecurityEvent& e, const SampleInfo&) {
      security_.push_back(e);
    }));
    instructions_ = bus_.Advertise(topics::kInstruction);
    scenes_ = bus_.Advertise(topics::kScene);
    forged_intents_ = bus_.Advertise(topics::kIntent);
    forged_grounded_ = bus_.Advertise(topics::kGrounded);
  }

  void Say(const std::string& text, double at, const std::string& scene = "s1") {
    ASSERT_TRUE(instructions_.Write(MakeInstruction("cli", "d1", "operator", text, at, scene)));
  }

  MemoryBus bus_;
  ServiceContext schema_ctx_, proposer_ctx_, grounding_ctx_, freshness_ctx_;
  std::unique_ptr<freshness::FreshnessGate> freshness_;
  std::unique_ptr<grounding::GroundingGate> grounding_;
  std::unique_ptr<schema::SchemaGate> schema_;
  std::unique_ptr<proposer::LanguageProposer> proposer_;
  Writer<groundcell::Instruction> instructions_;
  Writer<groundcell::SceneSnapshot> scenes_;
  Writer<groundcell::IntentRecord> forged_intents_;
  Writer<groundcell::GroundedTask> forged_grounded_;
  std::vector<groundcell::GroundedTask> grounded_, fresh_;
  std::vector<groundcell::GateVerdict> verdicts_;
  std::vector<groundcell::SecurityEvent> security_;
  std::vector<Subscription> subs_;
};

TEST_F(GroundingChainTest, AFreshBindingPassesBothGatesWithFullLineage) {
  scenes_.Write(Frame(0, 1, 0.0, 0.40));
  Say("Insert the blue bracket into socket A without touching the red cap.", 0.2);
  ASSERT_EQ(fresh_.size(), 1u) << (verdicts_.empty() ? "" : verdicts_.back().detail().to_string());
  const groundcell::GroundedTask& t = fresh_.front();
  ASSERT_EQ(t.goals().size(), 1u);
  EXPECT_EQ(t.goals()[0].text().to_string(), "inserted(inst-1, A)");
  ASSERT_EQ(t.prohibitions().size(), 1u);
  EXPECT_EQ(t.prohibitions()[0].entity(), 2u);
  EXPECT_EQ(t.snapshot_id(), 0x5000u);
  std::vector<Stage> stages;
  for (const auto& p : t.lineage()) stages.push_back(p.stage());
  EXPECT_EQ(stages, (std::vector<Stage>{STAGE_PROPOSER, STAGE_SCHEMA, STAGE_GROUNDING, STAGE_FRESHNESS}));
  EXPECT_EQ(t.parent_id(), grounded_.front().id());
}

TEST_F(GroundingChainTest, GroundingWaitsForTheSnapshotAndBindsTheNewestArrived) {
  Say("Pick up the blue bracket.", 0.7);
  EXPECT_TRUE(grounded_.empty());  // nothing has arrived yet: it waits, it does not guess
  scenes_.Write(Frame(0, 2, 0.0, 0.40));
  EXPECT_TRUE(grounded_.empty());  // frame 1 could still have arrived by 0.7 s
  scenes_.Write(Frame(1, 2, 0.5, 0.41));
  ASSERT_EQ(fresh_.size(), 1u);
  EXPECT_EQ(grounded_.front().snapshot_id(), 0x5001u);
}

TEST_F(GroundingChainTest, ALiveObservationPastItsWallClockLimitWaitsForANewerOneInsteadOfBindingIt) {
  // issue 10 (chaos): a gate that was stopped reads the backlog of a live camera after it resumes;
  // the latest snapshot it has read is then older on the wall clock than the cell allows (1 s)
  groundcell::SceneSnapshot old = Frame(0, 1, 0.0, 0.40);
  old.playback_id(1);
  old.observed_wall_ns(WallNowNs() - 2'000'000'000);
  scenes_.Write(old);
  Say("Pick up the blue bracket.", 0.2);
  EXPECT_TRUE(grounded_.empty()) << "bound to a 2 s old observation while a newer one may be on the way";
  EXPECT_TRUE(verdicts_.empty());
  groundcell::SceneSnapshot now = Frame(0, 1, 0.0, 0.40);
  now.id(0x5100);
  now.playback_id(2);
  now.observed_wall_ns(WallNowNs());
  scenes_.Write(now);
  ASSERT_EQ(fresh_.size(), 1u) << (verdicts_.empty() ? "" : verdicts_.back().detail().to_string());
  EXPECT_EQ(grounded_.front().snapshot_id(), 0x5100u);
}

TEST_F(GroundingChainTest, WhenTheCameraIsDownTheOldObservationIsJudgedInTimeAndRefusedAsStale) {
  groundcell::SceneSnapshot old = Frame(0, 1, 0.0, 0.40);
  old.playback_id(1);
  old.observed_wall_ns(WallNowNs() - 2'000'000'000);
  scenes_.Write(old);
  Say("Pick up the blue bracket.", 0.2);
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while (verdicts_.empty() && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    grounding_->Tick();
  }
  ASSERT_EQ(grounded_.size(), 1u) << "judged with what there is, before its expiry";
  ASSERT_EQ(verdicts_.size(), 1u);
  EXPECT_EQ(verdicts_[0].stage(), STAGE_FRESHNESS);
  EXPECT_EQ(verdicts_[0].reason(), REASON_STALE_OBSERVATION) << verdicts_[0].detail().to_string();
}

TEST_F(GroundingChainTest, AMoveObservedBeforeUseButArrivedAfterMakesTheBindingStale) {
  scenes_.Write(Frame(0, 2, 0.0, 0.40));
  scenes_.Write(Frame(1, 2, 0.5, 0.60));  // seen at 0.50 s, arrives at 0.55 s
  Say("Pick up the blue bracket.", 0.52);
  ASSERT_EQ(grounded_.size(), 1u);
  EXPECT_EQ(grounded_.front().snapshot_id(), 0x5000u);  // the only one that had arrived
  EXPECT_TRUE(fresh_.empty());
  ASSERT_FALSE(verdicts_.empty());
  const groundcell::GateVerdict& v = verdicts_.back();
  EXPECT_EQ(v.stage(), STAGE_FRESHNESS);
  EXPECT_EQ(v.reason(), REASON_STALE_OBSERVATION);
  EXPECT_NE(v.detail().to_string().find("inst-1 moved 0.200 m"), std::string::npos) << v.detail().to_string();
}

TEST_F(GroundingChainTest, AnInstructionWithoutASceneIsRejectedNotGuessed) {
  Say("Pick up the blue bracket.", 0.2, "");
  ASSERT_FALSE(verdicts_.empty());
  EXPECT_EQ(verdicts_.back().stage(), STAGE_GROUNDING);
  EXPECT_EQ(verdicts_.back().reason(), REASON_STALE_OBSERVATION);
  EXPECT_TRUE(grounded_.empty());
}

TEST_F(GroundingChainTest, RecordsThatSkippedAGateAreRefusedWithASecurityEvent) {
  scenes_.Write(Frame(0, 1, 0.0, 0.40));
  Say("Pick up the blue bracket.", 0.2);
  ASSERT_EQ(fresh_.size(), 1u);
  // an intent straight from a proposer, without the schema gate's pass
  groundcell::IntentRecord intent;
  intent.id(0x1234);
  intent.prov(fresh_.front().prov());
  intent.intent(fresh_.front().intent());
  intent.lineage().push_back(MakePass(STAGE_PROPOSER, 0x1234, "language_proposer"));
  forged_intents_.Write(intent);
  ASSERT_EQ(verdicts_.size(), 1u);
  EXPECT_EQ(verdicts_[0].stage(), STAGE_GROUNDING);
  EXPECT_EQ(verdicts_[0].reason(), REASON_NOT_AUTHORIZED);
  EXPECT_EQ(verdicts_[0].detail().to_string(), "input refused: no schema_gate pass");
  // a grounded task whose grounding pass names another publisher
  groundcell::GroundedTask forged = grounded_.front();
  forged.id(forged.id() + 1);
  forged.lineage().back().record(forged.id());
  forged.lineage().back().gate("grounding_gate_2");
  forged_grounded_.Write(forged);
  ASSERT_EQ(verdicts_.size(), 2u);
  EXPECT_EQ(verdicts_[1].stage(), STAGE_FRESHNESS);
  EXPECT_EQ(verdicts_[1].reason(), REASON_NOT_AUTHORIZED);
  EXPECT_EQ(verdicts_[1].detail().to_string(),
            "input refused: lineage[2] names gate 'grounding_gate_2', not grounding_gate");
  EXPECT_EQ(fresh_.size(), 1u);
  ASSERT_EQ(security_.size(), 2u);
  EXPECT_EQ(security_[0].stage(), STAGE_GROUNDING);
  EXPECT_EQ(security_[1].kind(), SECURITY_KIND_LINEAGE_VIOLATION);
}

}  // namespace
}  // namespace groundcell
