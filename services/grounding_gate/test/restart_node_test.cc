// Restarts over the in-memory bus (docs/architecture.md, "Restarts"): the language proposer and
// the schema, grounding and freshness gates, each with its run directory, restarted the way the
// supervisor restarts them (a new process: nothing in memory survives) while the bus keeps its
// transient-local history. A restarted gate does not judge again what it answered; a dialogue
// survives the restart of the proposer and of the grounding gate in the middle of a question.
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "freshness_gate_node.hpp"
#include "gc_records_fast.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/memory_bus.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/topics.hpp"
#include "grounding_gate_node.hpp"
#include "language_proposer_node.hpp"
#include "scene_frames.hpp"
#include "schema_gate_node.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell {
namespace {

/** Session "s1": two blue brackets (left and right of the robot base) and a red cap, seen at `at`. */
groundcell::SceneSnapshot TwoBrackets(double at) {
  groundcell::SceneSnapshot s = testing::EmptyFrame(0x7000, 0, 1, at);
  testing::AddObject(s, 1, "bracket_slotted", "blue", 0.40, 0.12);
  testing::AddObject(s, 2, "bracket_slotted", "blue", 0.40, -0.12);
  testing::AddObject(s, 3, "cap", "red", 0.45, -0.30);
  return s;
}

class RestartTest : public ::testing::Test {
 protected:
  RestartTest() : bus_(QosLibrary::LoadFastDdsXml(DefaultQosFile())) {
    subs_.push_back(bus_.Subscribe(
        topics::kGrounded, [this](const groundcell::GroundedTask& t, const SampleInfo&) { grounded_.push_back(t); }));
    subs_.push_back(bus_.Subscribe(
        topics::kFresh, [this](const groundcell::GroundedTask& t, const SampleInfo&) { fresh_.push_back(t); }));
    subs_.push_back(bus_.Subscribe(topics::kIntent, [this](const groundcell::IntentRecord& r, const SampleInfo&) {
      intents_.push_back(r);
    }));
    subs_.push_back(bus_.Subscribe(topics::kCandidate, [this](const groundcell::ProposerCandidate& c, const SampleInfo&) {
      candidates_.push_back(c);
    }));
    subs_.push_back(bus_.Subscribe(
        topics::kVerdict, [this](const groundcell::GateVerdict& v, const SampleInfo&) { verdicts_.push_back(v); }));
    subs_.push_back(bus_.Subscribe(topics::kSecurity, [this](const groundcell::SecurityEvent& e, const SampleInfo&) {
      security_.push_back(e);
    }));
    // downstream first, so that each gate is listening before its input is published
    for (const char* name : {"freshness_gate", "grounding_gate", "schema_gate", "language_proposer"}) Start(name);
    instructions_ = bus_.Advertise(topics::kInstruction);
    answers_ = bus_.Advertise(topics::kAnswer);
    scenes_ = bus_.Advertise(topics::kScene);
  }
  ~RestartTest() override {
    for (auto& [name, s] : running_) s.node.reset();
  }

  /** Starts service `name` with run directory `run_dir` (the mesh's, unless told otherwise). */
  void Start(const std::string& name, const std::string& run_dir = "") {
    ServiceOptions o;
    o.name = name;
    o.cell = DefaultCellFile();
    o.run_dir = run_dir.empty() ? run_dir_.path() : run_dir;
    Running& r = running_[name];
    r.ctx = std::make_unique<ServiceContext>(o, bus_, MakeStderrJsonLogger(name));
    if (name == "freshness_gate") r.node = std::make_unique<freshness::FreshnessGate>(*r.ctx);
    if (name == "grounding_gate") r.node = std::make_unique<grounding::GroundingGate>(*r.ctx);
    if (name == "schema_gate") r.node = std::make_unique<schema::SchemaGate>(*r.ctx);
    if (name == "language_proposer") r.node = std::make_unique<proposer::LanguageProposer>(*r.ctx);
  }
  /** What the supervisor does after kill -9: a new process, nothing of the old one's memory. */
  void Restart(const std::string& name, const std::string& run_dir = "") {
    running_[name].node.reset();
    running_[name].ctx.reset();
    Start(name, run_dir);
  }
  ServiceContext& Ctx(const std::string& name) { return *running_.at(name).ctx; }

  uint64_t Say(const std::string& dialogue, const std::string& text) {
    const groundcell::Instruction in = MakeInstruction("cli", dialogue, "operator", text, 0.2, "s1");
    EXPECT_TRUE(instructions_.Write(in));
    return in.id();
  }
  void Answer(const std::string& dialogue, uint64_t root, const groundcell::GateVerdict& question,
              const std::string& text) {
    groundcell::ClarificationAnswer a;
    a.id(DeriveRecordId("answer", root, dialogue + "\n" + text));
    a.parent_id(question.id());
    a.prov(MakeProvenance("cli", root, dialogue, {}, 0.2));
    a.prov().turn_id(a.id());
    a.turn(2);
    a.speaker("operator");
    a.text(text);
    a.text_bytes(static_cast<uint32_t>(text.size()));
    a.said_at_s(0.2);
    a.scene_ref("s1");
    EXPECT_TRUE(answers_.Write(a));
  }
  std::string Details() const {
    std::string out;
    for (const auto& v : verdicts_) out += " [" + std::string(idl::ToString(v.reason())) + ": " + v.detail().to_string() + "]";
    return out;
  }

  struct Running {
    std::unique_ptr<ServiceContext> ctx;
    std::unique_ptr<Service> node;
  };
  testing::ScratchDir run_dir_{"gc-restart-"};
  MemoryBus bus_;
  std::map<std::string, Running> running_;
  Writer<groundcell::Instruction> instructions_;
  Writer<groundcell::ClarificationAnswer> answers_;
  Writer<groundcell::SceneSnapshot> scenes_;
  std::vector<groundcell::GroundedTask> grounded_, fresh_;
  std::vector<groundcell::IntentRecord> intents_;
  std::vector<groundcell::ProposerCandidate> candidates_;
  std::vector<groundcell::GateVerdict> verdicts_;
  std::vector<groundcell::SecurityEvent> security_;
  std::vector<Subscription> subs_;
};

TEST_F(RestartTest, RestartedGatesDoNotJudgeAgainWhatTheyAnswered) {
  scenes_.Write(TwoBrackets(0.0));
  Say("d1", "Pick up the blue bracket on the left, from the robot base viewpoint.");
  ASSERT_EQ(fresh_.size(), 1u) << Details();
  Say("d2", "Pick up the red cap and stop 15 above socket A.");  // asks for the unit
  ASSERT_EQ(verdicts_.size(), 1u) << Details();
  ASSERT_EQ(verdicts_[0].reason(), REASON_UNIT_MISSING);
  const size_t intents = intents_.size();
  // every gate restarts while its inputs are still in the bus's transient-local history
  for (const char* name : {"schema_gate", "grounding_gate", "freshness_gate"}) Restart(name);
  EXPECT_EQ(intents_.size(), intents);
  EXPECT_EQ(grounded_.size(), 1u);
  EXPECT_EQ(fresh_.size(), 1u);
  EXPECT_EQ(verdicts_.size(), 1u) << Details();
  EXPECT_TRUE(security_.empty());
  EXPECT_EQ(Ctx("schema_gate").replays_skipped(), 2u);  // both candidates
  EXPECT_EQ(Ctx("grounding_gate").replays_skipped(), 1u);
  EXPECT_EQ(Ctx("freshness_gate").replays_skipped(), 1u);
  // the replay did reach them: a grounding gate started without this mesh's journal does not
  // judge the intent either, because it was published before that process started (its turn is
  // the watchdog's), and it says so
  testing::ScratchDir elsewhere("gc-restart-other-");
  Restart("grounding_gate", elsewhere.path());
  EXPECT_EQ(grounded_.size(), 1u);
  EXPECT_EQ(Ctx("grounding_gate").replays_skipped(), 0u);
  EXPECT_EQ(Ctx("grounding_gate").earlier_inputs_left(), 1u) << "the control: the replayed intent was not delivered";
}

TEST_F(RestartTest, ADialogueSurvivesAProposerRestartDuringASchemaQuestion) {
  scenes_.Write(TwoBrackets(0.0));
  // the same dialogue without a restart, for comparison
  const uint64_t plain = Say("plain", "Grasp the red cap and stop 15 above socket A.");
  ASSERT_EQ(verdicts_.size(), 1u) << Details();
  Answer("plain", plain, verdicts_[0], "millimetres");
  ASSERT_EQ(fresh_.size(), 1u) << Details();

  const uint64_t root = Say("d1", "Grasp the red cap and stop 15 above socket A.");
  ASSERT_EQ(verdicts_.size(), 2u) << Details();
  const groundcell::GateVerdict question = verdicts_[1];
  ASSERT_EQ(question.reason(), REASON_UNIT_MISSING);
  Restart("language_proposer");
  Answer("d1", root, question, "millimetres");
  ASSERT_EQ(fresh_.size(), 2u) << Details();
  EXPECT_EQ(fresh_[1].contract_sha256(), fresh_[0].contract_sha256());
  EXPECT_EQ(verdicts_.size(), 2u) << Details();
  // the restarted proposer counted the question it did not see asked
  EXPECT_EQ(candidates_.back().questions_asked(), 1u);
}

TEST_F(RestartTest, ADialogueSurvivesRestartsOfTheProposerAndTheGroundingGateDuringAnObjectQuestion) {
  scenes_.Write(TwoBrackets(0.0));
  const uint64_t plain = Say("plain", "Pick up the blue bracket.");
  ASSERT_EQ(verdicts_.size(), 1u) << Details();
  ASSERT_EQ(verdicts_[0].reason(), REASON_OBJECT_AMBIGUOUS);
  Answer("plain", plain, verdicts_[0], "the one on the right, from the robot base viewpoint");
  ASSERT_EQ(fresh_.size(), 1u) << Details();

  const uint64_t root = Say("d1", "Pick up the blue bracket.");
  ASSERT_EQ(verdicts_.size(), 2u) << Details();
  const groundcell::GateVerdict question = verdicts_[1];
  ASSERT_EQ(question.reason(), REASON_OBJECT_AMBIGUOUS);
  // a killed service is back after some 300 ms: the instruction's lifespan (250 ms) is over by then,
  // so the restarted grounding gate learns the dialogue's scene from the answer alone
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  Restart("language_proposer");
  Restart("grounding_gate");
  Answer("d1", root, question, "the one on the right, from the robot base viewpoint");
  ASSERT_EQ(fresh_.size(), 2u) << Details();
  EXPECT_EQ(fresh_[1].contract_sha256(), fresh_[0].contract_sha256());
  ASSERT_EQ(fresh_[1].bindings().size(), fresh_[0].bindings().size());
  for (size_t i = 0; i < fresh_[0].bindings().size(); ++i) {
    EXPECT_EQ(fresh_[1].bindings()[i].instance_id(), fresh_[0].bindings()[i].instance_id()) << i;
  }
  EXPECT_EQ(verdicts_.size(), 2u) << Details();
}

TEST_F(RestartTest, AnAnswerToAQuestionNoRunHasSeenSaysSo) {
  scenes_.Write(TwoBrackets(0.0));
  groundcell::GateVerdict unknown;
  unknown.id(0xdead);
  Answer("d9", 0xbeef, unknown, "millimetres");
  // the proposer waits a moment for the question, then says there is none
  for (int i = 0; i < 40 && candidates_.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
    std::lock_guard<std::recursive_mutex> lock(Ctx("language_proposer").mutex());
    running_.at("language_proposer").node->Tick();
  }
  ASSERT_EQ(candidates_.size(), 1u);
  EXPECT_EQ(candidates_[0].status(), PARSE_STATUS_NO_OPEN_QUESTION);
}

}  // namespace
}  // namespace groundcell
