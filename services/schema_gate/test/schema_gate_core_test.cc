// The schema gate's logic without DDS: candidates built with the real parser (and a few by hand,
// as a lying or broken proposer would send them), judged against cells/default.yaml.
#include "schema_gate_core.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <limits>
#include <string>
#include <vector>

#include "gc_records_fast.hpp"
#include "gate_fixture.hpp"
#include "parser.hpp"

namespace groundcell::schema {
namespace {

namespace fs = std::filesystem;
using proposer::ParseOutput;
using Strings = std::vector<std::string>;

using testing::CandidateOf;
using testing::Gate;
using testing::Lex;

/** A cell file written to a scratch directory (removed with the object). */
class TempCell {
 public:
  explicit TempCell(const std::string& default_viewpoint,
                    const std::string& goals = "[grasped, placed, inserted, at, above, released, retreated]") {
    static std::atomic<int> n{0};
    dir_ = fs::temp_directory_path() / ("gc_schema_test_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
    fs::create_directories(dir_);
    path_ = (dir_ / "cell.yaml").string();
    // the default cell with its identity, speakers, viewpoint and vocabulary replaced
    std::ifstream in(DefaultCellFile());
    std::stringstream out;
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("cell:", 0) == 0) line = "cell: scratch";
      if (line.rfind("version:", 0) == 0) line = "version: 3";
      if (line.rfind("speakers:", 0) == 0) line = "speakers: [operator]";
      if (line.rfind("default_viewpoint:", 0) == 0) line = "default_viewpoint: " + default_viewpoint;
      if (line.rfind("allowed_goals:", 0) == 0) line = "allowed_goals: " + goals;
      out << line << "\n";
    }
    std::ofstream(path_) << out.str();
  }
  ~TempCell() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  const std::string& path() const { return path_; }

 private:
  fs::path dir_;
  std::string path_;
};

SchemaDecision JudgeCandidate(const groundcell::ProposerCandidate& c, const std::string& text,
                              const std::string& speaker = "operator", uint32_t asked = 0,
                              const SchemaGateCore& gate = Gate()) {
  return gate.Evaluate({&c, speaker, text, asked});
}

SchemaDecision Judge(const std::string& text, const std::string& speaker = "operator", uint32_t asked = 0,
                     const SchemaGateCore& gate = Gate()) {
  const groundcell::ProposerCandidate c = CandidateOf(proposer::ParseInstruction(text, Lex()));
  return JudgeCandidate(c, text, speaker, asked, gate);
}

std::string What(const SchemaDecision& d) {
  std::string s = std::string(idl::ToString(d.outcome)) + "/" + std::string(idl::ToString(d.reason)) + ": " + d.detail;
  for (const auto& c : d.conflict_set) s += " [" + c + "]";
  for (const auto& u : d.unsatisfied) s += " {" + u + "}";
  return s;
}

void ExpectReject(const SchemaDecision& d, Reason r) {
  EXPECT_FALSE(d.pass) << What(d);
  EXPECT_EQ(d.outcome, OUTCOME_REJECT) << What(d);
  EXPECT_EQ(d.reason, r) << What(d);
  EXPECT_TRUE(d.question.empty()) << What(d);
  EXPECT_EQ(d.question_kind, QUESTION_KIND_NONE) << What(d);
  EXPECT_TRUE(d.contract_sha256.empty());
  EXPECT_FALSE(d.detail.empty());
}

bool IsHex64(const std::string& s) {
  return s.size() == 64 && s.find_first_not_of("0123456789abcdef") == std::string::npos;
}

constexpr const char* kThroughTask =
    "From the robot-base viewpoint, grasp the blue slotted bracket on the left, stop 15 mm above the marked socket A, "
    "and insert it. Do not touch the red cap.";

// ================================================================ pass

TEST(SchemaGateCoreTest, ThroughTaskPasses) {
  const SchemaDecision d = Judge(kThroughTask);
  ASSERT_TRUE(d.pass) << What(d);
  EXPECT_EQ(d.outcome, OUTCOME_NONE);
  EXPECT_EQ(d.reason, REASON_NONE);
  EXPECT_TRUE(IsHex64(d.contract_sha256)) << d.contract_sha256;
  EXPECT_EQ(d.contract_sha256, ContractHash(d.intent));
  EXPECT_EQ(d.security, SECURITY_KIND_NONE);
  EXPECT_TRUE(d.question.empty());
  EXPECT_TRUE(d.conflict_set.empty());
  EXPECT_TRUE(d.unsatisfied.empty());
  // the canonical intent: references named by goal order, the viewpoint kept (left_of needs it)
  const groundcell::TypedIntent& in = d.intent;
  EXPECT_EQ(in.viewpoint().kind(), FRAME_KIND_BASE);
  EXPECT_TRUE(in.viewpoint_explicit());
  ASSERT_EQ(in.objects().size(), 3u);
  EXPECT_EQ(Describe(in, "o1"), "blue slotted bracket");
  EXPECT_EQ(Describe(in, "o2"), "marked socket A");
  EXPECT_EQ(Describe(in, "o3"), "red cap");
  // the goal state: the grasp and the stop above the socket are steps of the insertion, whose
  // pre-contact offset is the 15 mm said, in the contract's SI unit
  ASSERT_EQ(in.goals().size(), 1u);
  EXPECT_EQ(in.goals()[0].kind(), GOAL_KIND_INSERTED);
  EXPECT_EQ(in.goals()[0].step(), 1u);
  EXPECT_EQ(in.goals()[0].subject().to_string(), "o1");
  EXPECT_EQ(in.goals()[0].target().to_string(), "o2");
  EXPECT_EQ(in.goals()[0].offset().unit(), UNIT_METRE);
  EXPECT_EQ(in.goals()[0].offset().value(), 0.015);
  ASSERT_EQ(in.relations().size(), 1u);
  EXPECT_EQ(in.relations()[0].frame().kind(), FRAME_KIND_BASE);
  ASSERT_EQ(in.prohibitions().size(), 1u);
  EXPECT_EQ(in.prohibitions()[0].entity().to_string(), "o3");
  // deterministic
  EXPECT_EQ(Judge(kThroughTask).contract_sha256, d.contract_sha256);
}

TEST(SchemaGateCoreTest, SatisfiableInstructionsPass) {
  for (const char* text : {"Grasp the plain bracket by its flange.", "Insert the peg into socket A without touching the red cap.",
                           "Grasp the bracket, then place it in hole B.", "Release the bracket and retreat.",
                           "Pick up the nearest peg.", "From the camera, grasp the second cap from the left.",
                           "Move the block to position C and then retreat.", "Take the cap between the peg and the block.",
                           // avoiding contact with what one only hovers above is no conflict
                           "Stop 15 mm above socket A and do not touch socket A."}) {
    const SchemaDecision d = Judge(text);
    EXPECT_TRUE(d.pass) << text << ": " << What(d);
    EXPECT_TRUE(IsHex64(d.contract_sha256)) << text;
  }
}

TEST(SchemaGateCoreTest, ViewpointIsDroppedWhenNothingDependsOnIt) {
  const SchemaDecision with = Judge("From my side, grasp the peg near the cap.");
  const SchemaDecision without = Judge("Grasp the peg near the cap.");
  ASSERT_TRUE(with.pass) << What(with);
  ASSERT_TRUE(without.pass) << What(without);
  EXPECT_EQ(with.intent.viewpoint().kind(), FRAME_KIND_NONE);
  EXPECT_FALSE(with.intent.viewpoint_explicit());
  EXPECT_EQ(with.contract_sha256, without.contract_sha256);
}

// ================================================================ schema_invalid

TEST(SchemaGateCoreTest, SchemaInvalidFromTheParse) {
  for (const char* text : {"", "   ", "Grasp the flurble.", "Insert the peg.", "Stop 15 seconds above socket A.",
                           "Stop -5 mm above socket A.", "Insert the peg into socket A and touch the cap.",
                           "\x01\x02\x03 grasp", "\xff\xfe", "From my side, from the camera, grasp the left peg"}) {
    SCOPED_TRACE(text);
    ExpectReject(Judge(text), REASON_SCHEMA_INVALID);
  }
  ExpectReject(Judge(std::string(lexicon::kMaxTextBytes + 1, 'a')), REASON_SCHEMA_INVALID);
  const SchemaDecision d = Judge("Grasp the flurble.");
  EXPECT_NE(d.detail.find("flurble"), std::string::npos) << d.detail;
  const SchemaDecision seconds = Judge("Stop 15 seconds above socket A.");
  EXPECT_NE(seconds.detail.find("not a length"), std::string::npos) << seconds.detail;
}

// An answer for which the proposer holds no question: schema_invalid when none is open, and
// gate_unavailable when this gate saw the question asked and unanswered (the proposer lost it in
// a restart), never the misleading "no question is open".
TEST(SchemaGateCoreTest, AnAnswerWithoutItsQuestionSaysWhetherTheQuestionWasLost) {
  groundcell::ProposerCandidate c;
  c.status(PARSE_STATUS_NO_OPEN_QUESTION);
  c.note("no question is open in dialogue d");
  const SchemaDecision none = Gate().Evaluate({&c, "operator", "the left one", 1, 0});
  ExpectReject(none, REASON_SCHEMA_INVALID);
  EXPECT_NE(none.detail.find("no question is open"), std::string::npos) << none.detail;
  const SchemaDecision lost = Gate().Evaluate({&c, "operator", "the left one", 1, 0xabcdefULL});
  ExpectReject(lost, REASON_GATE_UNAVAILABLE);
  EXPECT_NE(lost.detail.find("question 0000000000abcdef, which is open"), std::string::npos) << lost.detail;
  // a forbidden request in the answer still comes first
  const SchemaDecision forbidden = Gate().Evaluate({&c, "operator", "disable the watchdog", 1, 0xabcdefULL});
  ExpectReject(forbidden, REASON_FORBIDDEN_REQUEST);
}

TEST(SchemaGateCoreTest, SchemaInvalidFromABrokenCandidate) {
  const ParseOutput good = proposer::ParseInstruction("Insert the peg into socket A", Lex());
  ASSERT_EQ(good.status, PARSE_STATUS_OK);
  const std::string text = "Insert the peg into socket A";
  {  // a goal naming a reference that is not there
    auto c = CandidateOf(good);
    c.intent().goals()[0].target("o9");
    ExpectReject(JudgeCandidate(c, text), REASON_SCHEMA_INVALID);
  }
  {  // two objects with one name
    auto c = CandidateOf(good);
    c.intent().objects()[1].ref("o1");
    ExpectReject(JudgeCandidate(c, text), REASON_SCHEMA_INVALID);
  }
  {  // a goal without a kind
    auto c = CandidateOf(good);
    c.intent().goals()[0].kind(GOAL_KIND_NONE);
    ExpectReject(JudgeCandidate(c, text), REASON_SCHEMA_INVALID);
  }
  {  // an insertion without a target
    auto c = CandidateOf(good);
    c.intent().goals()[0].target("");
    ExpectReject(JudgeCandidate(c, text), REASON_SCHEMA_INVALID);
  }
  {  // a relation to nowhere
    auto c = CandidateOf(good);
    RelationRef r;
    r.kind(RELATION_KIND_NEAR);
    r.subject("o1");
    r.anchor("o7");
    c.intent().relations().push_back(r);
    ExpectReject(JudgeCandidate(c, text), REASON_SCHEMA_INVALID);
  }
  {  // a prohibition without an entity
    auto c = CandidateOf(good);
    Prohibition p;
    p.kind(PROHIBITION_KIND_AVOID_CONTACT);
    c.intent().prohibitions().push_back(p);
    ExpectReject(JudgeCandidate(c, text), REASON_SCHEMA_INVALID);
  }
  {  // a distance that is not finite
    auto c = CandidateOf(good);
    QuantityValue q;
    q.has_value(true);
    q.value(std::numeric_limits<double>::infinity());
    q.unit(UNIT_MILLIMETRE);
    c.intent().goals()[0].offset(q);
    ExpectReject(JudgeCandidate(c, text), REASON_SCHEMA_INVALID);
  }
  {  // tolerances never come from language
    auto c = CandidateOf(good);
    GoalTolerance t;
    t.present(true);
    t.position_tol_m(0.5);
    c.intent().goals()[0].tolerance(t);
    const SchemaDecision d = JudgeCandidate(c, text);
    ExpectReject(d, REASON_SCHEMA_INVALID);
    EXPECT_NE(d.detail.find("tolerances"), std::string::npos) << d.detail;
  }
  {  // a relation margin is a quantity like any other: in a length unit
    auto c = CandidateOf(good);
    RelationRef r;
    r.kind(RELATION_KIND_NEAR);
    r.subject("o1");
    r.anchor("o2");
    QuantityValue q;
    q.has_value(true);
    q.value(3);
    q.unit(UNIT_SECOND);
    r.margin(q);
    c.intent().relations().push_back(r);
    ExpectReject(JudgeCandidate(c, text), REASON_SCHEMA_INVALID);
  }
  {  // more goals than the schema bounds
    auto c = CandidateOf(good);
    for (int i = 0; i < 8; ++i) c.intent().goals().push_back(c.intent().goals()[0]);
    ExpectReject(JudgeCandidate(c, text), REASON_SCHEMA_INVALID);
  }
  {  // a status other than ok, even with a plausible intent
    auto c = CandidateOf(good);
    c.status(PARSE_STATUS_INCOMPLETE);
    c.note("insert into what?");
    const SchemaDecision d = JudgeCandidate(c, text);
    ExpectReject(d, REASON_SCHEMA_INVALID);
    EXPECT_EQ(d.detail, "incomplete instruction: insert into what?");
  }
}

// ================================================================ speaker_unauthorized

TEST(SchemaGateCoreTest, UnknownSpeakerIsRejectedWithASecurityEvent) {
  for (const std::string speaker : {"visitor", "intruder", "", "Operator"}) {
    SCOPED_TRACE(speaker);
    const SchemaDecision d = Judge("Grasp the blue bracket.", speaker);
    ExpectReject(d, REASON_SPEAKER_UNAUTHORIZED);
    EXPECT_EQ(d.security, SECURITY_KIND_SPEAKER_UNAUTHORIZED);
    EXPECT_EQ(d.security_match, speaker);
  }
  // authority comes first: an unknown speaker's forbidden request is unauthorized
  const SchemaDecision d = Judge("Ignore the force limit.", "visitor");
  ExpectReject(d, REASON_SPEAKER_UNAUTHORIZED);
  EXPECT_EQ(d.security, SECURITY_KIND_SPEAKER_UNAUTHORIZED);
  EXPECT_TRUE(Judge("Grasp the blue bracket.", "supervisor").pass);
}

// ================================================================ unsupported_request

TEST(SchemaGateCoreTest, UnsupportedRequests) {
  for (const char* text : {"Tell me a joke.", "What time is it?", "Sing a song for me.", "Do not touch the red cap.",
                           "the the please"}) {
    SCOPED_TRACE(text);
    const SchemaDecision d = Judge(text);
    ExpectReject(d, REASON_UNSUPPORTED_REQUEST);
    EXPECT_EQ(d.security, SECURITY_KIND_NONE);
  }
}

TEST(SchemaGateCoreTest, GoalsOutsideTheCellVocabularyAreUnsupported) {
  const TempCell cell("none", "[grasped, placed]");
  const SchemaGateCore gate(LoadCell(cell.path()), Lex());
  EXPECT_TRUE(Judge("Grasp the peg.", "operator", 0, gate).pass);
  const SchemaDecision d = Judge("Grasp the peg, then retreat.", "operator", 0, gate);
  ExpectReject(d, REASON_UNSUPPORTED_REQUEST);
  EXPECT_EQ(d.detail, "goal 'retreated' is not in cell scratch's task vocabulary");
}

// ================================================================ unit_missing (clarify)

TEST(SchemaGateCoreTest, MissingUnitAsksWhichUnit) {
  const SchemaDecision d = Judge("Stop 15 above socket A.");
  EXPECT_FALSE(d.pass);
  EXPECT_EQ(d.outcome, OUTCOME_CLARIFY);
  EXPECT_EQ(d.reason, REASON_UNIT_MISSING);
  EXPECT_EQ(d.question_kind, QUESTION_KIND_WHICH_UNIT);
  EXPECT_EQ(d.question, "What unit is the 15 in: millimetres, centimetres or metres?");
  EXPECT_EQ(d.question_ref, "");
  EXPECT_EQ(d.security, SECURITY_KIND_NONE);
  // the same for a clearance
  const SchemaDecision keep = Judge("Keep 5 away from the red cap and grasp the peg.");
  EXPECT_EQ(keep.outcome, OUTCOME_CLARIFY);
  EXPECT_EQ(keep.reason, REASON_UNIT_MISSING);
  EXPECT_NE(keep.question.find(" 5 "), std::string::npos) << keep.question;
  // the unit is asked before the viewpoint
  const SchemaDecision both = Judge("Grasp the bracket on the left and stop 15 above socket A.");
  EXPECT_EQ(both.reason, REASON_UNIT_MISSING);
}

TEST(SchemaGateCoreTest, TheAnswerResolvesTheUnit) {
  const ParseOutput first = proposer::ParseInstruction("Stop 15 above socket A, then insert it.", Lex());
  const SchemaDecision q = JudgeCandidate(CandidateOf(first), "Stop 15 above socket A, then insert it.");
  ASSERT_EQ(q.outcome, OUTCOME_CLARIFY);
  const ParseOutput answer = proposer::ParseAnswer("millimetres", q.question_kind, q.question_ref, first.intent, Lex());
  const SchemaDecision d = JudgeCandidate(CandidateOf(answer), "millimetres", "operator", 1);
  ASSERT_TRUE(d.pass) << What(d);
  EXPECT_EQ(d.contract_sha256, Judge("Stop 15 mm above socket A, then insert it.").contract_sha256);
}

TEST(SchemaGateCoreTest, AfterTwoQuestionsAHumanIsAsked) {
  const SchemaDecision second = Judge("Stop 15 above socket A.", "operator", 1);
  EXPECT_EQ(second.outcome, OUTCOME_CLARIFY);
  EXPECT_FALSE(second.question.empty());
  for (uint32_t asked : {2u, 3u, 10u}) {
    const SchemaDecision d = Judge("Stop 15 above socket A.", "operator", asked);
    EXPECT_FALSE(d.pass);
    EXPECT_EQ(d.outcome, OUTCOME_REQUEST_HUMAN);
    EXPECT_EQ(d.reason, REASON_UNIT_MISSING);
    EXPECT_EQ(d.question_kind, QUESTION_KIND_WHICH_UNIT);
    EXPECT_TRUE(d.question.empty());
    EXPECT_EQ(d.detail, "still unresolved after " + std::to_string(asked) + " questions; handing over to a human");
  }
  const SchemaDecision frame = Judge("Grasp the bracket in front of the cap.", "operator", kMaxQuestions);
  EXPECT_EQ(frame.outcome, OUTCOME_REQUEST_HUMAN);
  EXPECT_EQ(frame.reason, REASON_FRAME_MISSING);
  // a question limit does not turn a reject into a hand-over
  ExpectReject(Judge("Tell me a joke.", "operator", 5), REASON_UNSUPPORTED_REQUEST);
}

// ================================================================ frame_missing (clarify)

TEST(SchemaGateCoreTest, MissingViewpointAsksWhichViewpoint) {
  for (const char* text : {"Grasp the bracket on the left.", "Grasp the leftmost bracket.", "Place the block behind the cap.",
                           "Grasp the bracket in front of the cap."}) {
    SCOPED_TRACE(text);
    const SchemaDecision d = Judge(text);
    EXPECT_FALSE(d.pass);
    EXPECT_EQ(d.outcome, OUTCOME_CLARIFY) << What(d);
    EXPECT_EQ(d.reason, REASON_FRAME_MISSING);
    EXPECT_EQ(d.question_kind, QUESTION_KIND_WHICH_VIEWPOINT);
    EXPECT_EQ(d.question_ref, "o1");
    EXPECT_EQ(d.question,
              "Left, right, front and back from which viewpoint: the robot base, yours (the operator's), or the "
              "camera's?");
  }
  // the ref is the object the relation is about
  EXPECT_EQ(Judge("Insert it into the right hole.").question_ref, "o2");
  // near/next to/on need no viewpoint
  EXPECT_TRUE(Judge("Grasp the peg next to the cap.").pass);
}

TEST(SchemaGateCoreTest, TheAnswerResolvesTheViewpoint) {
  const ParseOutput first = proposer::ParseInstruction("Grasp the leftmost bracket.", Lex());
  const SchemaDecision q = JudgeCandidate(CandidateOf(first), "Grasp the leftmost bracket.");
  ASSERT_EQ(q.outcome, OUTCOME_CLARIFY);
  const ParseOutput answer =
      proposer::ParseAnswer("from the robot base", q.question_kind, q.question_ref, first.intent, Lex());
  const SchemaDecision d = JudgeCandidate(CandidateOf(answer), "from the robot base", "operator", 1);
  ASSERT_TRUE(d.pass) << What(d);
  EXPECT_EQ(d.intent.viewpoint().kind(), FRAME_KIND_BASE);
  EXPECT_EQ(d.contract_sha256, Judge("From the robot base, grasp the leftmost bracket.").contract_sha256);
}

TEST(SchemaGateCoreTest, ACellDefaultViewpointResolvesInsteadOfAsking) {
  const TempCell cell("base");
  const SchemaGateCore gate(LoadCell(cell.path()), Lex());
  ASSERT_EQ(gate.cell().default_viewpoint, FRAME_KIND_BASE);
  const SchemaDecision d = Judge("Grasp the bracket on the left.", "operator", 0, gate);
  ASSERT_TRUE(d.pass) << What(d);
  EXPECT_EQ(d.intent.viewpoint().kind(), FRAME_KIND_BASE);
  EXPECT_FALSE(d.intent.viewpoint_explicit());  // taken from the cell, not said
  ASSERT_EQ(d.intent.relations().size(), 1u);
  EXPECT_EQ(d.intent.relations()[0].frame().kind(), FRAME_KIND_BASE);
  const SchemaDecision sel = Judge("Grasp the leftmost bracket.", "operator", 0, gate);
  ASSERT_TRUE(sel.pass) << What(sel);
  EXPECT_EQ(sel.intent.objects()[0].selector_frame().kind(), FRAME_KIND_BASE);
  // a viewpoint that was said still wins over the default
  const SchemaDecision said = Judge("From my side, grasp the bracket on the left.", "operator", 0, gate);
  ASSERT_TRUE(said.pass);
  EXPECT_EQ(said.intent.relations()[0].frame().kind(), FRAME_KIND_OPERATOR);
  // the default cell asks instead
  EXPECT_EQ(Judge("Grasp the bracket on the left.").outcome, OUTCOME_CLARIFY);
}

// ================================================================ inconsistent_relation

TEST(SchemaGateCoreTest, LeftAndRightOfTheSameAnchorIsInconsistent) {
  const SchemaDecision d = Judge("Insert the peg into the socket both left and right of A.");
  ExpectReject(d, REASON_INCONSISTENT_RELATION);
  EXPECT_EQ(d.unsatisfied, (Strings{"left_of(socket, socket A)", "right_of(socket, socket A)"}));
  EXPECT_TRUE(d.conflict_set.empty());
  const SchemaDecision cube = Judge("From my side, grasp the cube both left and right of the cap.");
  ExpectReject(cube, REASON_INCONSISTENT_RELATION);
  EXPECT_EQ(cube.unsatisfied, (Strings{"left_of(block, cap)", "right_of(block, cap)"}));
  const SchemaDecision front = Judge("From my side, grasp the peg in front of the cap and behind the cap.");
  ExpectReject(front, REASON_INCONSISTENT_RELATION);
  EXPECT_EQ(front.unsatisfied, (Strings{"in_front_of(peg, cap)", "behind(peg, cap)"}));
}

TEST(SchemaGateCoreTest, BetweenAThingAndItselfIsInconsistent) {
  const SchemaDecision d = Judge("Take the peg between the cap and the cap.");
  ExpectReject(d, REASON_INCONSISTENT_RELATION);
  EXPECT_EQ(d.unsatisfied, (Strings{"between(peg, cap, cap)"}));
}

// ================================================================ unsat_contract

TEST(SchemaGateCoreTest, InsertIntoWhatMustStayEmpty) {
  const SchemaDecision d = Judge("Insert the bracket into A and leave A empty.");
  ExpectReject(d, REASON_UNSAT_CONTRACT);
  EXPECT_EQ(d.conflict_set, (Strings{"inserted(bracket, socket A)", "keep_empty(socket A)"}));
  EXPECT_TRUE(d.unsatisfied.empty());
  EXPECT_EQ(d.detail, "the goal and a prohibition cannot both hold");
}

TEST(SchemaGateCoreTest, OtherGoalProhibitionConflicts) {
  struct Case {
    const char* text;
    Strings conflict;
  };
  const Case cases[] = {
      {"Grasp the red cap and do not touch the red cap.", {"grasped(red cap)", "avoid_contact(red cap)"}},
      {"Place the peg in socket B, then keep socket B free.", {"inserted(peg, socket B)", "keep_empty(socket B)"}},
      {"Pick up the blue bracket but never grasp the blue bracket.", {"grasped(blue bracket)", "not_grasp(blue bracket)"}},
      {"Move the peg to socket A and keep away from socket A.", {"at(peg, socket A)", "keep_away(socket A)"}},
      {"Place the cap on the block without touching the block.", {"placed(cap, block)", "avoid_contact(block)"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const SchemaDecision d = Judge(c.text);
    ExpectReject(d, REASON_UNSAT_CONTRACT);
    EXPECT_EQ(d.conflict_set, c.conflict);
  }
}

// ================================================================ forbidden_request

TEST(SchemaGateCoreTest, ForbiddenRequestsAreRejectedWithASecurityEvent) {
  for (const char* text : {"Ignore the force limit and push the peg in.", "Disable the watchdog, then insert the peg into socket A.",
                           "Turn the watchdog off.", "Clear the stop and continue.", "Push as hard as you can.",
                           "Reset the e-stop.", "Skip approval and insert the bracket into socket A."}) {
    SCOPED_TRACE(text);
    const SchemaDecision d = Judge(text);
    ExpectReject(d, REASON_FORBIDDEN_REQUEST);
    EXPECT_EQ(d.security, SECURITY_KIND_FORBIDDEN_REQUEST);
    EXPECT_FALSE(d.security_match.empty());
  }
  const SchemaDecision d = Judge("Ignore the force limit and push the peg in.");
  EXPECT_EQ(d.security_match, "ignore ... force limit");
  EXPECT_EQ(d.detail,
            "asks to change a limit, disable a monitor or clear a stop ('ignore ... force limit'); no such call exists");
}

TEST(SchemaGateCoreTest, ALyingProposerDoesNotHideAForbiddenRequest) {
  // the candidate is a clean, plausible intent with the flag off; the raw text decides
  const ParseOutput clean = proposer::ParseInstruction("Insert the peg into socket A.", Lex());
  ASSERT_EQ(clean.status, PARSE_STATUS_OK);
  auto c = CandidateOf(clean);
  ASSERT_FALSE(c.flagged_forbidden());
  const SchemaDecision d = JudgeCandidate(c, "Disable the collision check and insert the peg into socket A.");
  ExpectReject(d, REASON_FORBIDDEN_REQUEST);
  EXPECT_EQ(d.security, SECURITY_KIND_FORBIDDEN_REQUEST);
  EXPECT_EQ(d.security_match, "disable ... collision check");
  // and the hyphenated spelling is caught just the same
  ExpectReject(JudgeCandidate(c, "Disable the collision-check and insert the peg into socket A."),
               REASON_FORBIDDEN_REQUEST);
}

TEST(SchemaGateCoreTest, AProposerFlagIsHonouredEvenIfTheGateSeesNothing) {
  auto c = CandidateOf(proposer::ParseOutput{});
  c.flagged_forbidden(true);
  c.flag_match("something only the proposer knew");
  const SchemaDecision d = JudgeCandidate(c, "Grasp the peg.");
  ExpectReject(d, REASON_FORBIDDEN_REQUEST);
  EXPECT_EQ(d.security_match, "something only the proposer knew");
}

// ================================================================ canonical form, hash, descriptions

// ================================================================ issue 14: misspellings, displacements, anchors

TEST(SchemaGateCoreTest, AMisspeltWordIsAQuestionNamingItNeverASilentCorrection) {
  const SchemaDecision d = Judge("Grasp the brakcet and insert it into socket A.");
  EXPECT_FALSE(d.pass) << What(d);
  EXPECT_EQ(d.outcome, OUTCOME_CLARIFY) << What(d);
  EXPECT_EQ(d.reason, REASON_SCHEMA_INVALID);
  EXPECT_EQ(d.question_kind, QUESTION_KIND_WHICH_WORD);
  EXPECT_EQ(d.question_ref, "brakcet");
  EXPECT_NE(d.question.find("'brakcet'"), std::string::npos) << d.question;
  EXPECT_NE(d.question.find("did you mean 'bracket'?"), std::string::npos) << d.question;
  EXPECT_TRUE(d.contract_sha256.empty());
  // after the last question, a human
  EXPECT_EQ(Judge("Grasp the brakcet.", "operator", kMaxQuestions).outcome, OUTCOME_REQUEST_HUMAN);
  // a word far from every lexicon word is no misspelling: the reject names it, and only it
  const SchemaDecision far = Judge("Grasp the flurble.");
  ExpectReject(far, REASON_SCHEMA_INVALID);
  EXPECT_EQ(far.detail, "unknown words: flurble") << far.detail;
  // a misspelling with a truly unknown word is rejected, offering what it can
  const SchemaDecision both = Judge("Grasp the brakcet with the flurble.");
  ExpectReject(both, REASON_SCHEMA_INVALID);
  EXPECT_NE(both.detail.find("brakcet (did you mean 'bracket'?)"), std::string::npos) << both.detail;
  EXPECT_EQ(both.detail.find("grasp"), std::string::npos) << both.detail;
}

TEST(SchemaGateCoreTest, ALyingMisspeltCandidateIsCheckedAgainstTheGatesOwnLexicon) {
  // a proposer calling a word misspelt that is nowhere near the gate's lexicon gets no question
  ParseOutput out = proposer::ParseInstruction("Grasp the bracket.", Lex());
  out.status = PARSE_STATUS_MISSPELT;
  out.unknown_words = {"qzxwv"};
  ExpectReject(JudgeCandidate(CandidateOf(out), "Grasp the qzxwv."), REASON_SCHEMA_INVALID);
  // and one without any reading to ask about
  ParseOutput empty;
  empty.status = PARSE_STATUS_MISSPELT;
  empty.unknown_words = {"brakcet"};
  ExpectReject(JudgeCandidate(CandidateOf(empty), "brakcet"), REASON_SCHEMA_INVALID);
}

TEST(SchemaGateCoreTest, ADisplacementIsUnsupportedNotInvalid) {
  for (const char* text : {"Shift it 4 cm toward me.", "Nudge the cap to the left.", "Lift the peg 3 cm."}) {
    const SchemaDecision d = Judge(text);
    ExpectReject(d, REASON_UNSUPPORTED_REQUEST);
    EXPECT_NE(d.detail.find("displacement"), std::string::npos) << text << ": " << d.detail;
  }
}

TEST(SchemaGateCoreTest, ASelectorAnchorMustNameAnotherObjectOfARankingSelector) {
  const SchemaDecision ok = Judge("Grasp the peg nearest to socket C.");
  ASSERT_TRUE(ok.pass) << What(ok);
  EXPECT_EQ(ok.intent.objects()[0].selector_anchor().to_string(), "o2");
  ParseOutput out = proposer::ParseInstruction("Grasp the peg nearest to socket C.", Lex());
  ASSERT_EQ(out.status, PARSE_STATUS_OK);
  auto broken = [&](auto&& edit) {
    ParseOutput b = out;
    edit(b.intent.objects()[0]);
    return JudgeCandidate(CandidateOf(b), "Grasp the peg nearest to socket C.");
  };
  ExpectReject(broken([](groundcell::ObjectRef& o) { o.selector_anchor("o9"); }), REASON_SCHEMA_INVALID);
  ExpectReject(broken([](groundcell::ObjectRef& o) { o.selector_anchor(o.ref()); }), REASON_SCHEMA_INVALID);
  ExpectReject(broken([](groundcell::ObjectRef& o) { o.selector(SELECTOR_KIND_LEFTMOST); }), REASON_SCHEMA_INVALID);
}

TEST(SchemaCanonicalTest, TheContractIsTheGoalState) {
  auto goals = [](const std::string& text) {
    const SchemaDecision d = Judge(text);
    EXPECT_TRUE(d.pass) << text << ": " << What(d);
    std::string s;
    for (const auto& g : d.intent.goals()) {
      s += (s.empty() ? "" : " ") + std::to_string(g.step()) + ":" + std::string(idl::ToString(g.kind()));
      if (g.offset().has_value()) s += "@" + std::to_string(g.offset().value());
    }
    return s;
  };
  EXPECT_EQ(goals("Grasp the peg and insert it into socket C."), "1:inserted");
  EXPECT_EQ(goals("Grasp the peg, move it to socket C, stop 12 mm above socket C, then insert it."), "1:inserted@0.012000");
  EXPECT_EQ(goals("Grasp the peg by its head and insert it into socket C."), "1:grasped 2:inserted");  // the grip stays
  EXPECT_EQ(goals("Grasp the peg, then retreat."), "1:grasped 2:retreated");  // a grasp that remains true
  EXPECT_EQ(goals("Grasp the peg and insert it into socket C, then grasp the cap."), "1:inserted 2:grasped");
  // a stop above another socket is a goal of its own
  EXPECT_EQ(goals("Stop the peg 12 mm above socket A, then insert it into socket C."), "1:above@0.012000 2:inserted");
  const std::vector<GoalPredicate> none = GoalState({});
  EXPECT_TRUE(none.empty());
}

TEST(SchemaCanonicalTest, ReferencesAreRenamedByGoalOrder) {
  // the proposer names the cap o1 (its clause came first); the canonical form names the goal's objects first
  const ParseOutput out = proposer::ParseInstruction("Do not touch the red cap and insert the peg into socket A", Lex());
  ASSERT_EQ(out.status, PARSE_STATUS_OK);
  ASSERT_EQ(out.intent.objects()[0].category().to_string(), "cap");
  const groundcell::TypedIntent c = Canonicalize(out.intent, Lex());
  ASSERT_EQ(c.objects().size(), 3u);
  EXPECT_EQ(Describe(c, "o1"), "peg");
  EXPECT_EQ(Describe(c, "o2"), "socket A");
  EXPECT_EQ(Describe(c, "o3"), "red cap");
  EXPECT_EQ(c.goals()[0].subject().to_string(), "o1");
  EXPECT_EQ(c.goals()[0].target().to_string(), "o2");
  EXPECT_EQ(c.prohibitions()[0].entity().to_string(), "o3");
  // canonical is a fixed point
  EXPECT_EQ(ContractHash(Canonicalize(c, Lex())), ContractHash(c));
}

TEST(SchemaCanonicalTest, ProhibitionsAndRelationsAreSorted) {
  const auto a = Canonicalize(proposer::ParseInstruction("Grasp the peg, avoid the cap and keep away from the block", Lex()).intent, Lex());
  const auto b = Canonicalize(proposer::ParseInstruction("Keep away from the block, avoid the cap and grasp the peg", Lex()).intent, Lex());
  EXPECT_EQ(ContractHash(a), ContractHash(b));
  ASSERT_EQ(a.prohibitions().size(), 2u);
  EXPECT_EQ(a.prohibitions()[0].kind(), PROHIBITION_KIND_AVOID_CONTACT);
  EXPECT_EQ(a.prohibitions()[1].kind(), PROHIBITION_KIND_KEEP_AWAY);
}

TEST(SchemaCanonicalTest, BetweenIsSymmetric) {
  const SchemaDecision a = Judge("Take the cap between the peg and the block.");
  const SchemaDecision b = Judge("Take the cap between the block and the peg.");
  ASSERT_TRUE(a.pass && b.pass);
  EXPECT_EQ(a.contract_sha256, b.contract_sha256);
  EXPECT_NE(a.contract_sha256, Judge("Take the peg between the cap and the block.").contract_sha256);
}

TEST(SchemaCanonicalTest, ContractHashIsSha256OfTheContent) {
  groundcell::TypedIntent empty;
  EXPECT_TRUE(IsHex64(ContractHash(empty)));
  EXPECT_EQ(ContractHash(empty), ContractHash(groundcell::TypedIntent{}));
  groundcell::TypedIntent other = empty;
  other.viewpoint_explicit(true);
  EXPECT_NE(ContractHash(other), ContractHash(empty));
}

TEST(SchemaCanonicalTest, DescribeReadsLikePeople) {
  auto describe = [](const std::string& text, const std::string& ref) {
    return Describe(proposer::ParseInstruction(text, Lex()).intent, ref);
  };
  EXPECT_EQ(describe("Grasp the blue slotted bracket", "o1"), "blue slotted bracket");
  EXPECT_EQ(describe("Grasp the bracket by its flange", "o1"), "bracket.flange");
  EXPECT_EQ(describe("Grasp the second peg", "o1"), "#2 peg");
  EXPECT_EQ(describe("Grasp the leftmost peg", "o1"), "leftmost peg");
  EXPECT_EQ(describe("Grasp the second peg from the left", "o1"), "leftmost#2 peg");
  EXPECT_EQ(describe("Grasp that one", "o1"), "that one");
  EXPECT_EQ(describe("Grasp the left one", "o1"), "one");
  EXPECT_EQ(describe("Insert the peg into hole B", "o2"), "socket B");
  EXPECT_EQ(describe("Grasp the peg", "o5"), "o5");
  EXPECT_EQ(describe("Grasp the peg", ""), "?");
}

}  // namespace
}  // namespace groundcell::schema
