// The precondition and geometry gates as services over the in-memory bus: a fresh task with its
// whole lineage becomes a proposal and then a projection; a task or proposal that skipped a gate,
// or whose content was changed after it was hashed, is refused with a security event.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "gc_records_fast.hpp"
#include "geometry_gate_node.hpp"
#include "groundcell/memory_bus.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/topics.hpp"
#include "precondition_gate_node.hpp"

namespace groundcell {
namespace {

constexpr uint32_t kBracket = 1, kSocketA = 60001;

ServiceOptions Options(const std::string& name) {
  ServiceOptions o;
  o.name = name;
  o.cell = DefaultCellFile();
  return o;
}

/** One frame of session "s1": a blue bracket, sockets A B C empty, gripper empty, tool ready. */
groundcell::SceneSnapshot Frame() {
  groundcell::SceneSnapshot s;
  s.id(0x5000);
  s.scene("s1");
  s.frame_index(0);
  s.frame_count(1);
  s.event_time_s(0.0);
  s.arrival_time_s(0.05);
  s.calibrated(true);
  s.calibration_generation(1);
  groundcell::SceneInstance in;
  in.instance_id(kBracket);
  in.label("inst-1");
  groundcell::Pose3 p;
  p.valid(true);
  p.frame().kind(FRAME_KIND_BASE);
  p.position({0.40, 0.12, 0.023});
  p.orientation({0, 0, 0, 1});
  in.pose(p);
  in.size({0.08, 0.042, 0.046});
  groundcell::CategoryScore c;
  c.asset("bracket_slotted");
  c.score(0.8);
  in.categories().push_back(c);
  in.visibility(0.9);
  s.instances().push_back(in);
  uint32_t id = 60001;
  for (const char* label : {"A", "B", "C"}) {
    groundcell::FixtureObservation f;
    f.label(label);
    f.instance_id(id++);
    f.occupancy(OCCUPANCY_STATE_EMPTY);
    f.bore_visible_fraction(1.0);
    s.fixtures().push_back(f);
  }
  s.gripper().known(true);
  s.tool().known(true);
  s.tool().ready(true);
  return s;
}

/** "Insert the blue bracket into socket A.", grounded and fresh, with every upstream gate in its lineage. */
groundcell::GroundedTask FreshTask() {
  groundcell::GroundedTask t;
  t.snapshot_id(0x5000);
  t.prov(MakeProvenance("freshness_gate", 0x77, "d1", {}, 0.2));
  groundcell::Binding b;
  b.ref("o1");
  b.instance_id(kBracket);
  b.instance_label("inst-1");
  b.asset("bracket_slotted");
  t.bindings().push_back(b);
  groundcell::Binding s;
  s.ref("o2");
  s.instance_id(kSocketA);
  s.fixture_label("A");
  s.asset("socket_round");
  t.bindings().push_back(s);
  groundcell::BoundGoal g;
  g.kind(GOAL_KIND_INSERTED);
  g.step(1);
  g.subject(kBracket);
  g.target(kSocketA);
  g.target_fixture("A");
  g.tolerance().present(true);
  g.tolerance().axis_error_max_deg(3.0);
  g.text("inserted(inst-1, A)");
  t.goals().push_back(g);
  groundcell::EvidenceLink l;
  l.field("snapshot");
  l.kind(EVIDENCE_KIND_SCENE_SNAPSHOT);
  l.source(0x5000);
  t.evidence().push_back(l);
  t.id(0x99);
  t.lineage({MakePass(STAGE_PROPOSER, 0x91, "language_proposer"), MakePass(STAGE_SCHEMA, 0x92, "schema_gate"),
             MakePass(STAGE_GROUNDING, 0x93, "grounding_gate"), MakePass(STAGE_FRESHNESS, 0x99, "freshness_gate")});
  return t;
}

class SkillsChainTest : public ::testing::Test {
 protected:
  SkillsChainTest()
      : bus_(QosLibrary::LoadFastDdsXml(DefaultQosFile())),
        precondition_ctx_(Options("precondition_gate"), bus_, MakeStderrJsonLogger("precondition_gate")),
        geometry_ctx_(Options("geometry_gate"), bus_, MakeStderrJsonLogger("geometry_gate")) {
    subs_.push_back(bus_.Subscribe(
        topics::kProposal, [this](const groundcell::Proposal& p, const SampleInfo&) { proposals_.push_back(p); }));
    subs_.push_back(bus_.Subscribe(
        topics::kProjected, [this](const groundcell::Projected& p, const SampleInfo&) { projected_.push_back(p); }));
    subs_.push_back(bus_.Subscribe(
        topics::kVerdict, [this](const groundcell::GateVerdict& v, const SampleInfo&) { verdicts_.push_back(v); }));
    subs_.push_back(bus_.Subscribe(
        topics::kSecurity, [this](const groundcell::SecurityEvent& e, const SampleInfo&) { security_.push_back(e); }));
    geometry_ = std::make_unique<geometry::GeometryGate>(geometry_ctx_);
    precondition_ = std::make_unique<precondition::PreconditionGate>(precondition_ctx_);
    fresh_ = bus_.Advertise(topics::kFresh);
    forged_proposals_ = bus_.Advertise(topics::kProposal);
    scenes_ = bus_.Advertise(topics::kScene);
  }

  MemoryBus bus_;
  ServiceContext precondition_ctx_, geometry_ctx_;
  std::unique_ptr<geometry::GeometryGate> geometry_;
  std::unique_ptr<precondition::PreconditionGate> precondition_;
  Writer<groundcell::GroundedTask> fresh_;
  Writer<groundcell::Proposal> forged_proposals_;
  Writer<groundcell::SceneSnapshot> scenes_;
  std::vector<groundcell::Proposal> proposals_;
  std::vector<groundcell::Projected> projected_;
  std::vector<groundcell::GateVerdict> verdicts_;
  std::vector<groundcell::SecurityEvent> security_;
  std::vector<Subscription> subs_;
};

TEST_F(SkillsChainTest, AFreshTaskBecomesAProposalAndAProjectionWithFullLineage) {
  scenes_.Write(Frame());
  fresh_.Write(FreshTask());
  ASSERT_EQ(proposals_.size(), 1u) << (verdicts_.empty() ? "" : verdicts_.back().detail().to_string());
  const groundcell::Proposal& p = proposals_.front();
  EXPECT_EQ(p.parent_id(), 0x99u);
  ASSERT_EQ(p.skills().size(), 4u);
  EXPECT_EQ(p.skills()[3].skill().to_string(), "insert");
  EXPECT_EQ(p.content_sha256().to_string(), ProposalContentHash(p));
  EXPECT_EQ(p.prov().versions().task().to_string().rfind("tabletop@1/", 0), 0u);
  ASSERT_EQ(projected_.size(), 1u) << (verdicts_.empty() ? "" : verdicts_.back().detail().to_string());
  const groundcell::Projected& r = projected_.front();
  EXPECT_EQ(r.parent_id(), p.id());
  EXPECT_EQ(r.proposal_sha256(), p.content_sha256());
  EXPECT_EQ(r.solutions().size(), 4u);
  EXPECT_NEAR(r.precontact_pose().position()[2], 0.045, 1e-9);  // 15 mm above socket A's opening
  std::vector<Stage> stages;
  for (const auto& g : r.lineage()) stages.push_back(g.stage());
  EXPECT_EQ(stages, (std::vector<Stage>{STAGE_PROPOSER, STAGE_SCHEMA, STAGE_GROUNDING, STAGE_FRESHNESS,
                                        STAGE_PRECONDITION, STAGE_GEOMETRY}));
  EXPECT_TRUE(security_.empty());
}

TEST_F(SkillsChainTest, ATaskThatSkippedTheFreshnessGateIsRefused) {
  scenes_.Write(Frame());
  groundcell::GroundedTask t = FreshTask();
  t.lineage().pop_back();  // straight from grounding: no freshness pass
  t.lineage().back().record(t.id());
  fresh_.Write(t);
  EXPECT_TRUE(proposals_.empty());
  ASSERT_EQ(verdicts_.size(), 1u);
  EXPECT_EQ(verdicts_[0].reason(), REASON_NOT_AUTHORIZED);
  EXPECT_EQ(verdicts_[0].detail().to_string(), "input refused: no freshness_gate pass");
  ASSERT_EQ(security_.size(), 1u);
  EXPECT_EQ(security_[0].kind(), SECURITY_KIND_LINEAGE_VIOLATION);
  EXPECT_EQ(security_[0].stage(), STAGE_PRECONDITION);
}

TEST_F(SkillsChainTest, AProposalChangedAfterItWasHashedIsRefused) {
  scenes_.Write(Frame());
  fresh_.Write(FreshTask());
  ASSERT_EQ(proposals_.size(), 1u);
  groundcell::Proposal forged = proposals_.front();
  forged.skills()[3].args()[1].fixture_label("B");  // insert into B instead of A
  forged.id(forged.id() + 1);
  forged.lineage().back().record(forged.id());
  forged_proposals_.Write(forged);
  ASSERT_EQ(verdicts_.size(), 1u);
  EXPECT_EQ(verdicts_[0].stage(), STAGE_GEOMETRY);
  EXPECT_EQ(verdicts_[0].reason(), REASON_NOT_AUTHORIZED);
  EXPECT_EQ(verdicts_[0].detail().to_string(), "input refused: the proposal's content does not match its content hash");
  EXPECT_EQ(projected_.size(), 1u);  // only the genuine one
}

}  // namespace
}  // namespace groundcell
