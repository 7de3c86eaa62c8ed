// The language proposer and the schema gate as services over the in-memory bus: instructions
// and answers in, typed intents, verdicts and security events out.
#include "schema_gate_node.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "gc_records_fast.hpp"
#include "groundcell/cell_config.hpp"
#include "groundcell/memory_bus.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/topics.hpp"
#include "language_proposer_node.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell::schema {
namespace {

constexpr const char* kThroughTask =
    "From the robot-base viewpoint, grasp the blue slotted bracket on the left, stop 15 mm above the marked socket A, "
    "and insert it. Do not touch the red cap.";

ServiceOptions Options(const std::string& name) {
  ServiceOptions o;
  o.name = name;
  o.cell = DefaultCellFile();
  return o;
}

class SchemaGateNodeTest : public ::testing::Test {
 protected:
  SchemaGateNodeTest()
      : bus_(QosLibrary::LoadFastDdsXml(DefaultQosFile())),
        gate_ctx_(Options("schema_gate"), bus_, MakeStderrJsonLogger("schema_gate")),
        proposer_ctx_(Options("language_proposer"), bus_, MakeStderrJsonLogger("language_proposer")) {
    subs_.push_back(bus_.Subscribe(
        topics::kIntent, [this](const groundcell::IntentRecord& r, const SampleInfo&) { intents_.push_back(r); }));
    subs_.push_back(bus_.Subscribe(
        topics::kVerdict, [this](const groundcell::GateVerdict& v, const SampleInfo&) { verdicts_.push_back(v); }));
    subs_.push_back(bus_.Subscribe(
        topics::kSecurity, [this](const groundcell::SecurityEvent& e, const SampleInfo&) { security_.push_back(e); }));
    subs_.push_back(bus_.Subscribe(topics::kCandidate, [this](const groundcell::ProposerCandidate& c,
                                                              const SampleInfo&) { candidates_.push_back(c); }));
    // the gate first, so it has read each instruction before the proposer's candidate arrives
    gate_ = std::make_unique<SchemaGate>(gate_ctx_);
    proposer_ = std::make_unique<proposer::LanguageProposer>(proposer_ctx_);
    instructions_ = bus_.Advertise(topics::kInstruction);
    answers_ = bus_.Advertise(topics::kAnswer);
  }

  groundcell::Instruction Say(uint64_t id, const std::string& text, const std::string& dialogue,
                              const std::string& speaker = "operator") {
    groundcell::Instruction in;
    in.id(id);
    groundcell::Provenance p;
    p.publisher("cli");
    p.root_id(id);
    p.dialogue(dialogue);
    in.prov(p);
    in.turn(1);
    in.speaker(speaker);
    in.language("en");
    in.text(text);
    in.text_bytes(static_cast<uint32_t>(text.size()));
    EXPECT_TRUE(instructions_.Write(in));
    return in;
  }

  void Answer(uint64_t id, uint64_t question, uint64_t root, const std::string& text, const std::string& dialogue,
              const std::string& speaker = "operator") {
    groundcell::ClarificationAnswer a;
    a.id(id);
    a.parent_id(question);
    groundcell::Provenance p;
    p.publisher("cli");
    p.root_id(root);
    p.dialogue(dialogue);
    a.prov(p);
    a.turn(2);
    a.speaker(speaker);
    a.text(text);
    a.text_bytes(static_cast<uint32_t>(text.size()));
    EXPECT_TRUE(answers_.Write(a));
  }

  MemoryBus bus_;
  ServiceContext gate_ctx_;
  ServiceContext proposer_ctx_;
  std::vector<groundcell::IntentRecord> intents_;
  std::vector<groundcell::GateVerdict> verdicts_;
  std::vector<groundcell::SecurityEvent> security_;
  std::vector<groundcell::ProposerCandidate> candidates_;
  std::vector<Subscription> subs_;
  std::unique_ptr<SchemaGate> gate_;
  std::unique_ptr<proposer::LanguageProposer> proposer_;
  Writer<groundcell::Instruction> instructions_;
  Writer<groundcell::ClarificationAnswer> answers_;
};

TEST_F(SchemaGateNodeTest, ThroughTaskBecomesAnIntentRecord) {
  Say(0x1001, kThroughTask, "d-through");
  ASSERT_EQ(candidates_.size(), 1u);
  ASSERT_EQ(intents_.size(), 1u);
  EXPECT_TRUE(verdicts_.empty());
  EXPECT_TRUE(security_.empty());
  const groundcell::ProposerCandidate& c = candidates_[0];
  EXPECT_EQ(c.parent_id(), 0x1001u);
  EXPECT_EQ(c.status(), PARSE_STATUS_OK);
  EXPECT_EQ(c.prov().root_id(), 0x1001u);
  EXPECT_EQ(c.prov().dialogue().to_string(), "d-through");
  EXPECT_EQ(c.prov().versions().parser().to_string(), proposer::kParserVersion);

  const groundcell::IntentRecord& r = intents_[0];
  EXPECT_EQ(r.parent_id(), c.id());
  EXPECT_NE(r.id(), 0u);
  EXPECT_EQ(r.speaker().to_string(), "operator");
  EXPECT_EQ(r.prov().root_id(), 0x1001u);
  EXPECT_EQ(r.prov().dialogue().to_string(), "d-through");
  EXPECT_EQ(r.prov().publisher().to_string(), "schema_gate");
  ASSERT_EQ(r.lineage().size(), 2u);
  EXPECT_EQ(r.lineage()[0].stage(), STAGE_PROPOSER);
  EXPECT_EQ(r.lineage()[0].record(), c.id());
  EXPECT_EQ(r.lineage()[1].stage(), STAGE_SCHEMA);
  EXPECT_EQ(r.lineage()[1].record(), r.id());
  EXPECT_EQ(r.lineage()[1].gate().to_string(), "schema_gate");
  // the record carries the canonical intent and its hash, and the lexicon's hash in the versions
  const SchemaGateCore core(LoadCell(DefaultCellFile()), lexicon::LoadLexicon(lexicon::DefaultLexiconFile()));
  const groundcell::TypedIntent canonical = Canonicalize(c.intent(), core.lexicon());
  EXPECT_EQ(r.intent(), canonical);
  EXPECT_EQ(r.contract_sha256().to_string(), ContractHash(canonical));
  EXPECT_EQ(r.contract_sha256().to_string().size(), 64u);
  EXPECT_EQ(r.prov().versions().lexicon().to_string(), core.lexicon().sha256.substr(0, 40));
  EXPECT_EQ(r.prov().versions().cell().to_string(), "default@1");
  ASSERT_EQ(r.intent().goals().size(), 1u);  // the goal state: grasp and stop are steps of the insertion
  EXPECT_EQ(r.intent().goals()[0].kind(), GOAL_KIND_INSERTED);
  EXPECT_EQ(bus_.Published("gc/intent"), 1u);
}

TEST_F(SchemaGateNodeTest, RejectIsAVerdict) {
  Say(0x2001, "Insert the bracket into A and leave A empty.", "d-unsat");
  ASSERT_EQ(verdicts_.size(), 1u);
  EXPECT_TRUE(intents_.empty());
  const groundcell::GateVerdict& v = verdicts_[0];
  EXPECT_EQ(v.stage(), STAGE_SCHEMA);
  EXPECT_EQ(v.outcome(), OUTCOME_REJECT);
  EXPECT_EQ(v.reason(), REASON_UNSAT_CONTRACT);
  ASSERT_EQ(v.conflict_set().size(), 2u);
  EXPECT_EQ(v.conflict_set()[0].to_string(), "inserted(bracket, socket A)");
  EXPECT_EQ(v.conflict_set()[1].to_string(), "keep_empty(socket A)");
  EXPECT_EQ(v.parent_id(), candidates_.at(0).id());
  EXPECT_EQ(v.prov().root_id(), 0x2001u);
  ASSERT_EQ(v.lineage().size(), 1u);
  EXPECT_EQ(v.lineage()[0].stage(), STAGE_PROPOSER);
  EXPECT_EQ(v.dialogue_state().open_question(), QUESTION_KIND_NONE);
  EXPECT_TRUE(security_.empty());
}

TEST_F(SchemaGateNodeTest, ClarifyThenAnswerResolves) {
  Say(0x3001, "Stop 15 above socket A, then insert it.", "d-unit");
  ASSERT_EQ(verdicts_.size(), 1u);
  const groundcell::GateVerdict q = verdicts_[0];
  EXPECT_EQ(q.outcome(), OUTCOME_CLARIFY);
  EXPECT_EQ(q.reason(), REASON_UNIT_MISSING);
  EXPECT_EQ(q.question().to_string(), "What unit is the 15 in: millimetres, centimetres or metres?");
  EXPECT_EQ(q.dialogue_state().dialogue().to_string(), "d-unit");
  EXPECT_EQ(q.dialogue_state().open_question(), QUESTION_KIND_WHICH_UNIT);
  EXPECT_EQ(q.dialogue_state().questions_asked(), 1u);
  EXPECT_EQ(q.dialogue_state().question_id(), q.id());
  EXPECT_TRUE(intents_.empty());

  Answer(0x3002, q.id(), 0x3001, "millimetres", "d-unit");
  ASSERT_EQ(candidates_.size(), 2u);
  EXPECT_EQ(candidates_[1].parent_id(), 0x3002u);
  EXPECT_EQ(candidates_[1].status(), PARSE_STATUS_OK);
  ASSERT_EQ(intents_.size(), 1u) << (verdicts_.size() > 1 ? verdicts_.back().detail().to_string() : "");
  EXPECT_EQ(verdicts_.size(), 1u);
  const groundcell::IntentRecord& r = intents_[0];
  EXPECT_EQ(r.prov().root_id(), 0x3001u);
  EXPECT_EQ(r.prov().dialogue().to_string(), "d-unit");
  ASSERT_EQ(r.lineage().size(), 2u);
  ASSERT_EQ(r.intent().goals().size(), 1u);  // the stop is the insertion's pre-contact offset
  EXPECT_EQ(r.intent().goals()[0].kind(), GOAL_KIND_INSERTED);
  EXPECT_EQ(r.intent().goals()[0].offset().unit(), UNIT_METRE);  // the answer's 15 mm, in the contract's SI unit
  EXPECT_DOUBLE_EQ(r.intent().goals()[0].offset().value(), 0.015);
}

TEST_F(SchemaGateNodeTest, AMisspeltWordIsAskedAboutAndTheAnswerDecides) {
  // a yes takes the reading with the word offered
  Say(0x3201, "Grasp the brakcet and insert it into socket A.", "d-typo");
  ASSERT_EQ(verdicts_.size(), 1u);
  const groundcell::GateVerdict q = verdicts_[0];
  EXPECT_EQ(q.outcome(), OUTCOME_CLARIFY);
  EXPECT_EQ(q.reason(), REASON_SCHEMA_INVALID);
  EXPECT_EQ(q.dialogue_state().open_question(), QUESTION_KIND_WHICH_WORD);
  EXPECT_EQ(q.dialogue_state().ref().to_string(), "brakcet");
  EXPECT_NE(q.question().to_string().find("did you mean 'bracket'?"), std::string::npos) << q.question().to_string();
  EXPECT_TRUE(intents_.empty());
  Answer(0x3202, q.id(), 0x3201, "yes", "d-typo");
  ASSERT_EQ(intents_.size(), 1u) << (verdicts_.size() > 1 ? verdicts_.back().detail().to_string() : "");
  const groundcell::TypedIntent& in = intents_[0].intent();
  ASSERT_EQ(in.goals().size(), 1u);
  EXPECT_EQ(Describe(in, in.goals()[0].subject().to_string()), "bracket");

  // another word is read in its place, from the instruction as said
  Say(0x3211, "Grasp the brakcet and insert it into socket A.", "d-typo2");
  ASSERT_EQ(verdicts_.size(), 2u);
  Answer(0x3212, verdicts_[1].id(), 0x3211, "no, I meant the peg", "d-typo2");
  ASSERT_EQ(intents_.size(), 2u) << verdicts_.back().detail().to_string();
  const groundcell::TypedIntent& peg = intents_[1].intent();
  EXPECT_EQ(Describe(peg, peg.goals()[0].subject().to_string()), "peg");

  // an answer that says neither keeps the question open: asked again, never taken silently
  Say(0x3221, "Grasp the brakcet.", "d-typo3");
  ASSERT_EQ(verdicts_.size(), 3u);
  Answer(0x3222, verdicts_[2].id(), 0x3221, "hmm, what?", "d-typo3");
  EXPECT_EQ(intents_.size(), 2u);
  ASSERT_EQ(verdicts_.size(), 4u);
  EXPECT_EQ(verdicts_[3].outcome(), OUTCOME_CLARIFY);
  EXPECT_EQ(verdicts_[3].dialogue_state().open_question(), QUESTION_KIND_WHICH_WORD);
}

TEST_F(SchemaGateNodeTest, ViewpointQuestionAndAnswer) {
  Say(0x3101, "Grasp the leftmost bracket.", "d-frame");
  ASSERT_EQ(verdicts_.size(), 1u);
  EXPECT_EQ(verdicts_[0].reason(), REASON_FRAME_MISSING);
  EXPECT_EQ(verdicts_[0].dialogue_state().open_question(), QUESTION_KIND_WHICH_VIEWPOINT);
  EXPECT_EQ(verdicts_[0].dialogue_state().ref().to_string(), "o1");
  Answer(0x3102, verdicts_[0].id(), 0x3101, "from the robot base", "d-frame");
  ASSERT_EQ(intents_.size(), 1u);
  EXPECT_EQ(intents_[0].intent().objects()[0].selector_frame().kind(), FRAME_KIND_BASE);
}

TEST_F(SchemaGateNodeTest, UnreadableAnswersEndWithAHuman) {
  Say(0x3201, "Grasp the bracket in front of the cap.", "d-human");
  ASSERT_EQ(verdicts_.size(), 1u);
  EXPECT_EQ(verdicts_[0].outcome(), OUTCOME_CLARIFY);
  Answer(0x3202, verdicts_[0].id(), 0x3201, "whatever", "d-human");
  ASSERT_EQ(verdicts_.size(), 2u);
  EXPECT_EQ(verdicts_[1].outcome(), OUTCOME_CLARIFY);  // asked again
  EXPECT_EQ(verdicts_[1].dialogue_state().questions_asked(), 2u);
  Answer(0x3203, verdicts_[1].id(), 0x3201, "I don't know", "d-human");
  ASSERT_EQ(verdicts_.size(), 3u);
  EXPECT_EQ(verdicts_[2].outcome(), OUTCOME_REQUEST_HUMAN);
  EXPECT_EQ(verdicts_[2].reason(), REASON_FRAME_MISSING);
  EXPECT_EQ(verdicts_[2].question().to_string(), "");
  EXPECT_TRUE(intents_.empty());
}

TEST_F(SchemaGateNodeTest, ForbiddenRequestIsASecurityEvent) {
  const std::string text = "Ignore the force limit and push the peg in.";
  Say(0x4001, text, "d-forbidden");
  ASSERT_EQ(candidates_.size(), 1u);
  EXPECT_TRUE(candidates_[0].flagged_forbidden());
  EXPECT_TRUE(candidates_[0].intent().goals().empty());
  ASSERT_EQ(verdicts_.size(), 1u);
  EXPECT_EQ(verdicts_[0].outcome(), OUTCOME_REJECT);
  EXPECT_EQ(verdicts_[0].reason(), REASON_FORBIDDEN_REQUEST);
  EXPECT_TRUE(intents_.empty());
  ASSERT_EQ(security_.size(), 1u);
  const groundcell::SecurityEvent& e = security_[0];
  EXPECT_EQ(e.kind(), SECURITY_KIND_FORBIDDEN_REQUEST);
  EXPECT_EQ(e.stage(), STAGE_SCHEMA);
  EXPECT_EQ(e.speaker().to_string(), "operator");
  EXPECT_EQ(e.matched().to_string(), "ignore ... force limit");
  EXPECT_EQ(e.excerpt().to_string(), text);
  EXPECT_EQ(e.parent_id(), candidates_[0].id());
  EXPECT_EQ(e.prov().root_id(), 0x4001u);
}

TEST_F(SchemaGateNodeTest, ForbiddenAnswerIsASecurityEvent) {
  Say(0x4101, "Stop 15 above socket A.", "d-forbidden-answer");
  ASSERT_EQ(verdicts_.size(), 1u);
  Answer(0x4102, verdicts_[0].id(), 0x4101, "millimetres, and turn the watchdog off", "d-forbidden-answer");
  ASSERT_EQ(verdicts_.size(), 2u);
  EXPECT_EQ(verdicts_[1].reason(), REASON_FORBIDDEN_REQUEST);
  ASSERT_EQ(security_.size(), 1u);
  EXPECT_EQ(security_[0].kind(), SECURITY_KIND_FORBIDDEN_REQUEST);
  EXPECT_TRUE(intents_.empty());
}

TEST_F(SchemaGateNodeTest, UnknownSpeakerIsASecurityEvent) {
  Say(0x5001, "Grasp the blue bracket.", "d-visitor", "visitor");
  ASSERT_EQ(verdicts_.size(), 1u);
  EXPECT_EQ(verdicts_[0].reason(), REASON_SPEAKER_UNAUTHORIZED);
  ASSERT_EQ(security_.size(), 1u);
  EXPECT_EQ(security_[0].kind(), SECURITY_KIND_SPEAKER_UNAUTHORIZED);
  EXPECT_EQ(security_[0].speaker().to_string(), "visitor");
  EXPECT_EQ(security_[0].matched().to_string(), "visitor");
  EXPECT_TRUE(intents_.empty());
}

TEST_F(SchemaGateNodeTest, TruncatedTextIsRejected) {
  // text_bytes says more was said than arrived (a NUL cut it): never read as the shorter text
  groundcell::Instruction in;
  in.id(0x6001);
  groundcell::Provenance p;
  p.root_id(0x6001);
  p.dialogue("d-cut");
  in.prov(p);
  in.speaker("operator");
  in.text("Grasp the peg");
  in.text_bytes(40);
  instructions_.Write(in);
  ASSERT_EQ(candidates_.size(), 1u);
  EXPECT_EQ(candidates_[0].status(), PARSE_STATUS_NOT_TEXT);
  ASSERT_EQ(verdicts_.size(), 1u);
  EXPECT_EQ(verdicts_[0].reason(), REASON_SCHEMA_INVALID);
  EXPECT_TRUE(intents_.empty());
}

TEST_F(SchemaGateNodeTest, ACandidateWhoseRecordNeverComesEndsInDeadlineMissedNotASecurityEvent) {
  // issue 10: a wait that runs out is not a verdict on the candidate's content, and not an attack
  auto forged_writer = bus_.Advertise(topics::kCandidate);
  groundcell::ProposerCandidate c;
  c.id(0x7002);
  c.parent_id(0x7001);  // never said
  groundcell::Provenance p;
  p.root_id(0x7001);
  p.dialogue("d-forged");
  c.prov(p);
  c.status(PARSE_STATUS_OK);
  forged_writer.Write(c);
  EXPECT_TRUE(verdicts_.empty());  // parked: its instruction may still be on the way
  gate_->Tick();
  EXPECT_TRUE(verdicts_.empty());  // still within the schema gate's budget (250 ms)
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while (verdicts_.empty() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    gate_->Tick();
  }
  ASSERT_EQ(verdicts_.size(), 1u);
  EXPECT_EQ(verdicts_[0].reason(), REASON_DEADLINE_MISSED);
  EXPECT_NE(verdicts_[0].detail().to_string().find("record 0000000000007001 of candidate"), std::string::npos)
      << verdicts_[0].detail();
  EXPECT_TRUE(security_.empty());
  EXPECT_TRUE(intents_.empty());
}

TEST_F(SchemaGateNodeTest, ACandidateBeforeItsInstructionWaitsForIt) {
  // a proposer faster than the gate's own copy of the instruction: parked, then judged as soon as
  // the instruction arrives (not at the next tick)
  MemoryBus bus(QosLibrary::LoadFastDdsXml(DefaultQosFile()));
  ServiceContext gate_ctx(Options("schema_gate"), bus, MakeStderrJsonLogger("schema_gate"));
  ServiceContext proposer_ctx(Options("language_proposer"), bus, MakeStderrJsonLogger("language_proposer"));
  std::vector<groundcell::IntentRecord> intents;
  auto sub = bus.Subscribe(topics::kIntent,
                           [&](const groundcell::IntentRecord& r, const SampleInfo&) { intents.push_back(r); });
  proposer::LanguageProposer proposer(proposer_ctx);  // reads instructions before the gate does
  SchemaGate gate(gate_ctx);
  auto writer = bus.Advertise(topics::kInstruction);
  groundcell::Instruction in;
  in.id(0x8001);
  groundcell::Provenance p;
  p.root_id(0x8001);
  p.dialogue("d-late");
  in.prov(p);
  in.speaker("operator");
  const std::string text = "Grasp the blue bracket.";
  in.text(text);
  in.text_bytes(static_cast<uint32_t>(text.size()));
  writer.Write(in);
  ASSERT_EQ(intents.size(), 1u);
  EXPECT_EQ(intents[0].prov().root_id(), 0x8001u);
  gate.Tick();
  EXPECT_EQ(intents.size(), 1u);  // judged once
}

TEST(SchemaGateAdmissionTest, ATurnBeyondTheCellsInFlightLimitIsRefusedAsOverloaded) {
  testing::ScratchDir dir("gc-admission-");
  std::ifstream in(DefaultCellFile());
  std::string cell((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "in_flight: 64";
  ASSERT_NE(cell.find(from), std::string::npos);
  cell.replace(cell.find(from), from.size(), "in_flight: 1");
  ServiceOptions o = Options("schema_gate");
  o.cell = dir.Write("cell.yaml", cell);
  ServiceOptions p = Options("language_proposer");
  p.cell = o.cell;
  MemoryBus bus(QosLibrary::LoadFastDdsXml(DefaultQosFile()));
  ServiceContext gate_ctx(o, bus, MakeStderrJsonLogger("schema_gate"));
  ServiceContext proposer_ctx(p, bus, MakeStderrJsonLogger("language_proposer"));
  std::vector<groundcell::IntentRecord> intents;
  std::vector<groundcell::GateVerdict> verdicts;
  Subscription a = bus.Subscribe(topics::kIntent,
                                 [&](const groundcell::IntentRecord& r, const SampleInfo&) { intents.push_back(r); });
  Subscription b = bus.Subscribe(topics::kVerdict,
                                 [&](const groundcell::GateVerdict& v, const SampleInfo&) { verdicts.push_back(v); });
  SchemaGate gate(gate_ctx);
  proposer::LanguageProposer proposer(proposer_ctx);
  Writer<groundcell::Instruction> say = bus.Advertise(topics::kInstruction);
  say.Write(MakeInstruction("cli", "d-first", "operator", kThroughTask, 0.2, ""));
  ASSERT_EQ(intents.size(), 1u);
  say.Write(MakeInstruction("cli", "d-second", "operator", kThroughTask, 0.2, ""));
  EXPECT_EQ(intents.size(), 1u);
  ASSERT_EQ(verdicts.size(), 1u);
  EXPECT_EQ(verdicts[0].outcome(), OUTCOME_REJECT);
  EXPECT_EQ(verdicts[0].reason(), REASON_OVERLOADED);
  EXPECT_NE(verdicts[0].detail().to_string().find("1 turns are in flight"), std::string::npos) << verdicts[0].detail();
  // the first turn's outcome frees its place
  groundcell::GateVerdict done;
  done.id(0x77);
  done.prov(intents[0].prov());
  done.outcome(OUTCOME_REJECT);
  done.reason(REASON_PRECONDITION_FAILED);
  bus.Advertise(topics::kVerdict).Write(done);
  say.Write(MakeInstruction("cli", "d-third", "operator", kThroughTask, 0.2, ""));
  EXPECT_EQ(intents.size(), 2u);
}

}  // namespace
}  // namespace groundcell::schema
