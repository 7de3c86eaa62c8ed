// The grounding gate's logic without DDS: intents made by the real parser and schema gate, bound
// against hand-built snapshots of the default cell whose instances sit at known base positions.
#include "grounding_gate_core.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "gc_records_fast.hpp"
#include "parser.hpp"
#include "schema_gate_core.hpp"

namespace groundcell::grounding {
namespace {

using Strings = std::vector<std::string>;

const lexicon::Lexicon& Lex() {
  static const lexicon::Lexicon lex = lexicon::LoadLexicon(lexicon::DefaultLexiconFile());
  return lex;
}

const GroundingCore& Core() {
  static const GroundingCore core(LoadCell(DefaultCellFile()), LoadAssetLibrary(DefaultAssetDir()));
  return core;
}

/** The typed intent the schema gate publishes for `text` (must pass the schema gate). */
groundcell::IntentRecord Intent(const std::string& text) {
  static const schema::SchemaGateCore gate(LoadCell(DefaultCellFile()), Lex());
  const proposer::ParseOutput p = proposer::ParseInstruction(text, Lex());
  groundcell::ProposerCandidate c;
  c.status(p.status);
  c.intent(p.intent);
  c.flagged_forbidden(p.flagged_forbidden);
  const schema::SchemaDecision d = gate.Evaluate({&c, "operator", text, 0});
  EXPECT_TRUE(d.pass) << text << ": " << d.detail;
  groundcell::IntentRecord r;
  r.id(0x1234);
  r.intent(d.intent);
  r.contract_sha256(d.contract_sha256);
  return r;
}

/** The intent after an answer to the gate's question. */
groundcell::IntentRecord Answered(const groundcell::IntentRecord& before, const GroundingDecision& asked,
                                  const std::string& answer) {
  const proposer::ParseOutput p =
      proposer::ParseAnswer(answer, asked.question_kind, asked.question_ref, before.intent(), Lex());
  EXPECT_EQ(p.status, PARSE_STATUS_OK) << p.note;
  static const schema::SchemaGateCore gate(LoadCell(DefaultCellFile()), Lex());
  groundcell::ProposerCandidate c;
  c.status(p.status);
  c.intent(p.intent);
  const schema::SchemaDecision d = gate.Evaluate({&c, "operator", answer, 1});
  EXPECT_TRUE(d.pass) << answer << ": " << d.detail;
  groundcell::IntentRecord r = before;
  r.intent(d.intent);
  return r;
}

struct Thing {
  uint32_t id;
  std::string asset;
  std::string color;
  double x, y;
  double height = 0.04;
};

/** A calibrated snapshot of cam-1 at t = 0 with the given instances standing on the table. */
groundcell::SceneSnapshot Snapshot(const std::vector<Thing>& things, bool calibrated = true) {
  groundcell::SceneSnapshot s;
  s.id(0xabc);
  s.scene("test");
  s.camera("cam-1");
  s.frame_count(1);
  s.calibrated(calibrated);
  s.calibration_generation(1);
  const CellConfig& cell = Core().cell();
  const Eigen::Isometry3d cam_T_base = cell.cameras.front().pose.Isometry().inverse();
  for (const Thing& t : things) {
    groundcell::SceneInstance in;
    in.instance_id(t.id);
    in.label("inst-" + std::to_string(t.id));
    const Eigen::Vector3d base(t.x, t.y, t.height / 2);
    const Eigen::Vector3d cam = cam_T_base * base;
    groundcell::Pose3 p;
    p.valid(calibrated);
    p.frame().kind(calibrated ? FRAME_KIND_BASE : FRAME_KIND_NONE);
    if (calibrated) p.position({base.x(), base.y(), base.z()});
    p.orientation({0, 0, 0, 1});
    in.pose(p);
    groundcell::Pose3 pc;
    pc.valid(true);
    pc.frame().kind(FRAME_KIND_CAMERA);
    pc.frame().name("cam-1");
    pc.position({cam.x(), cam.y(), cam.z()});
    pc.orientation({0, 0, 0, 1});
    in.pose_camera(pc);
    in.size({0.08, 0.04, t.height});
    groundcell::ColorEstimate c;
    c.name(t.color);
    c.score(0.9);
    in.color(c);
    groundcell::CategoryScore cs;
    cs.asset(t.asset);
    cs.score(0.8);
    in.categories().push_back(cs);
    in.visibility(1.0);
    s.instances().push_back(in);
  }
  for (const FixtureConfig& f : cell.fixtures) {
    groundcell::FixtureObservation fo;
    fo.label(f.label);
    fo.instance_id(100 + static_cast<uint32_t>(f.label[0]));
    fo.occupancy(OCCUPANCY_STATE_EMPTY);
    fo.bore_visible_fraction(1.0);
    s.fixtures().push_back(fo);
  }
  return s;
}

GroundingDecision Ground(const groundcell::IntentRecord& r, const groundcell::SceneSnapshot& s, uint32_t asked = 0) {
  return Core().Ground({&r, &s, 0.2, asked});
}

Strings Candidates(const GroundingDecision& d) {
  Strings out;
  for (const auto& c : d.candidates) out.push_back(c.label().to_string());
  return out;
}

Strings Goals(const GroundingDecision& d) {
  Strings out;
  for (const auto& g : d.goals) out.push_back(g.text().to_string());
  return out;
}

Strings Avoided(const GroundingDecision& d) {
  Strings out;
  for (const auto& p : d.prohibitions) out.push_back(p.text().to_string());
  return out;
}

const std::vector<Thing> kOneBracket = {{1, "bracket_slotted", "blue", 0.45, 0.20},
                                        {2, "cap", "red", 0.55, -0.05, 0.012}};
const std::vector<Thing> kTwoBrackets = {{1, "bracket_slotted", "blue", 0.40, 0.20},
                                         {2, "bracket_slotted", "blue", 0.42, -0.15},
                                         {3, "cap", "red", 0.55, 0.02, 0.012}};

constexpr const char* kThroughTask =
    "From the robot-base viewpoint, grasp the blue slotted bracket on the left, stop 15 mm above the marked socket A, "
    "and insert it. Do not touch the red cap.";

TEST(GroundingCore, ThroughTaskBindsTheLeftBracketSocketAAndTheCap) {
  const GroundingDecision d = Ground(Intent(kThroughTask), Snapshot(kTwoBrackets));
  ASSERT_TRUE(d.pass) << d.detail;
  // the goal state: the insertion, its pre-contact stop 15 mm above the socket
  EXPECT_EQ(Goals(d), (Strings{"inserted(inst-1, A, 15 mm)"}));
  EXPECT_EQ(Avoided(d), (Strings{"avoid_contact(inst-3)"}));
  // the insertion tolerance comes from the bracket's asset
  ASSERT_EQ(d.goals.size(), 1u);
  EXPECT_TRUE(d.goals[0].tolerance().present());
  EXPECT_DOUBLE_EQ(d.goals[0].tolerance().axis_error_max_deg(), 3.0);
  EXPECT_DOUBLE_EQ(d.goals[0].tolerance().depth_min_m(), 0.015);
  // every binding and the prohibited entity has an evidence link to the snapshot
  ASSERT_GE(d.evidence.size(), 4u);
  for (const auto& e : d.evidence) {
    EXPECT_EQ(e.source(), 0xabcu);
    EXPECT_DOUBLE_EQ(e.use_time_s(), 0.2);
  }
}

TEST(GroundingCore, TwoIdenticalBracketsAreAmbiguousWithBothCandidatesAndOneQuestion) {
  const groundcell::IntentRecord r = Intent("Insert that blue bracket into socket A.");
  const GroundingDecision d = Ground(r, Snapshot(kTwoBrackets));
  EXPECT_EQ(d.outcome, OUTCOME_CLARIFY);
  EXPECT_EQ(d.reason, REASON_OBJECT_AMBIGUOUS);
  EXPECT_EQ(Candidates(d), (Strings{"inst-1", "inst-2"}));
  EXPECT_EQ(d.question_kind, QUESTION_KIND_WHICH_OBJECT);
  EXPECT_NE(d.question.find("inst-1"), std::string::npos);
  EXPECT_NE(d.question.find("inst-2"), std::string::npos);

  // "the one on the left, from the robot base viewpoint": base y = +0.20 is the robot's left
  const groundcell::IntentRecord left = Answered(r, d, "the one on the left, from the robot base viewpoint");
  const GroundingDecision a = Ground(left, Snapshot(kTwoBrackets), 1);
  ASSERT_TRUE(a.pass) << a.detail;
  EXPECT_EQ(Goals(a), (Strings{"inserted(inst-1, A)"}));
  // from the operator's side the left one is the other bracket
  const groundcell::IntentRecord op = Answered(r, d, "the one on the left, from my side");
  const GroundingDecision b = Ground(op, Snapshot(kTwoBrackets), 1);
  ASSERT_TRUE(b.pass) << b.detail;
  EXPECT_EQ(Goals(b), (Strings{"inserted(inst-2, A)"}));
}

TEST(GroundingCore, AfterTwoQuestionsAmbiguityGoesToAHuman) {
  const GroundingDecision d = Ground(Intent("Insert that blue bracket into socket A."), Snapshot(kTwoBrackets), 2);
  EXPECT_EQ(d.outcome, OUTCOME_REQUEST_HUMAN);
  EXPECT_EQ(d.reason, REASON_OBJECT_AMBIGUOUS);
  EXPECT_TRUE(d.question.empty());
}

TEST(GroundingCore, RedOnlyPartsContradictABlueBracketAndAreNeverSubstituted) {
  const GroundingDecision d =
      Ground(Intent("Insert the blue bracket into socket A."),
             Snapshot({{1, "bracket_slotted", "red", 0.45, 0.2}, {2, "cap", "red", 0.5, -0.1, 0.012}}));
  EXPECT_EQ(d.outcome, OUTCOME_REJECT);
  EXPECT_EQ(d.reason, REASON_CONTRADICTION);
  EXPECT_NE(d.detail.find("blue"), std::string::npos);
  EXPECT_NE(d.detail.find("inst-1 is red"), std::string::npos);
  EXPECT_TRUE(d.bindings.empty());
}

TEST(GroundingCore, NothingOfTheCategoryIsObjectNotFound) {
  const GroundingDecision d = Ground(Intent("Insert the peg into socket B."), Snapshot(kOneBracket));
  EXPECT_EQ(d.outcome, OUTCOME_REJECT);
  EXPECT_EQ(d.reason, REASON_OBJECT_NOT_FOUND);
  EXPECT_NE(d.detail.find("peg"), std::string::npos);
}

TEST(GroundingCore, ShapeWordSeparatesSlottedFromPlain) {
  const std::vector<Thing> both = {{1, "bracket_plain", "blue", 0.45, 0.2}, {2, "bracket_slotted", "blue", 0.45, -0.2}};
  const GroundingDecision d = Ground(Intent("Insert the slotted bracket into socket A."), Snapshot(both));
  ASSERT_TRUE(d.pass) << d.detail;
  EXPECT_EQ(Goals(d), (Strings{"inserted(inst-2, A)"}));
  EXPECT_EQ(d.bindings[0].asset().to_string(), "bracket_slotted");
}

TEST(GroundingCore, AnchoredRelationPicksTheBracketLeftOfTheCapOrNamesTheUnsatisfiedPredicate) {
  const GroundingDecision d = Ground(
      Intent("Pick up the bracket to the left of the red cap from the robot base viewpoint."), Snapshot(kTwoBrackets));
  ASSERT_TRUE(d.pass) << d.detail;
  EXPECT_EQ(Goals(d), (Strings{"grasped(inst-1)"}));
  // one bracket only, on the cap's right: the relation cannot hold in this scene
  const GroundingDecision r =
      Ground(Intent("Pick up the bracket to the left of the red cap from the robot base viewpoint."),
             Snapshot({{1, "bracket_slotted", "blue", 0.45, -0.2}, {3, "cap", "red", 0.55, 0.02, 0.012}}));
  EXPECT_EQ(r.outcome, OUTCOME_REJECT);
  EXPECT_EQ(r.reason, REASON_INCONSISTENT_RELATION);
  ASSERT_EQ(r.unsatisfied.size(), 1u);
  EXPECT_NE(r.unsatisfied[0].find("left_of"), std::string::npos);
}

TEST(GroundingCore, ARelationToTheDestinationSaysWhereTheObjectGoesNotWhichItIs) {
  // the block is far from the cap: "next to the cap" is where it should end up
  const std::vector<Thing> scene = {{1, "block", "orange", 0.40, -0.20}, {2, "cap", "red", 0.48, 0.10, 0.012}};
  const GroundingDecision d = Ground(Intent("Move the block next to the cap."), Snapshot(scene));
  ASSERT_TRUE(d.pass) << d.detail;
  EXPECT_EQ(Goals(d), (Strings{"at(inst-1, inst-2)"}));
  // the same relation on an object that is not moved there still chooses
  const GroundingDecision g = Ground(Intent("Grasp the block next to the cap."), Snapshot(scene));
  EXPECT_EQ(g.outcome, OUTCOME_REJECT) << g.detail;
  EXPECT_EQ(g.reason, REASON_INCONSISTENT_RELATION);
}

TEST(GroundingCore, AnAvoidedDescriptionNothingFitsAvoidsEveryOneOfItsKind) {
  // no cap is left of the bracket: the prohibition is not lifted, both caps are avoided
  const std::vector<Thing> scene = {{1, "bracket_slotted", "blue", 0.45, 0.20},
                                    {2, "cap", "red", 0.55, -0.05, 0.012},
                                    {3, "cap", "yellow", 0.50, 0.10, 0.012}};
  const GroundingDecision d =
      Ground(Intent("From the robot base, grasp the bracket and do not touch the cap left of the bracket."), Snapshot(scene));
  ASSERT_TRUE(d.pass) << d.detail;
  ASSERT_EQ(d.prohibitions.size(), 2u);
  EXPECT_EQ(d.prohibitions[0].entity(), 2u);
  EXPECT_EQ(d.prohibitions[1].entity(), 3u);
  EXPECT_NE(d.prohibitions[0].text().to_string().find("every one of its kind"), std::string::npos);
  // nothing of its kind at all: it stays, bound to nothing
  const GroundingDecision none = Ground(Intent("Grasp the bracket and do not touch the peg."), Snapshot(scene));
  ASSERT_TRUE(none.pass) << none.detail;
  ASSERT_EQ(none.prohibitions.size(), 1u);
  EXPECT_EQ(none.prohibitions[0].entity(), 0u);
}

TEST(GroundingCore, ASuperlativeWithAnAnchorRanksByDistanceToIt) {
  const std::vector<Thing> pegs = {{1, "peg_round", "yellow", 0.52, 0.18},
                                   {2, "peg_round", "green", 0.38, 0.02},
                                   {3, "peg_round", "blue", 0.45, -0.12},
                                   {4, "block", "orange", 0.30, -0.20}};
  auto bound = [&](const std::string& text) {
    const GroundingDecision d = Ground(Intent(text), Snapshot(pegs));
    EXPECT_TRUE(d.pass) << text << ": " << d.detail;
    return Goals(d);
  };
  EXPECT_EQ(bound("Grasp the peg nearest to socket C."), (Strings{"grasped(inst-1)"}));
  EXPECT_EQ(bound("Grasp the peg closest to socket A."), (Strings{"grasped(inst-3)"}));
  EXPECT_EQ(bound("Grasp the peg farthest from socket C."), (Strings{"grasped(inst-3)"}));
  EXPECT_EQ(bound("Grasp the peg nearest to the block."), (Strings{"grasped(inst-3)"}));
  // two pegs as near as each other cannot be told apart: a question, with both
  const GroundingDecision tie = Ground(Intent("Grasp the peg nearest to the block."),
                                       Snapshot({{1, "peg_round", "red", 0.40, -0.10},
                                                 {2, "peg_round", "green", 0.40, -0.30},
                                                 {4, "block", "orange", 0.40, -0.20}}));
  EXPECT_EQ(tie.outcome, OUTCOME_CLARIFY) << tie.detail;
  EXPECT_EQ(tie.reason, REASON_OBJECT_AMBIGUOUS);
  EXPECT_EQ(Candidates(tie).size(), 2u);
  // an anchor the scene does not have
  const GroundingDecision none = Ground(Intent("Grasp the peg nearest to the cap."), Snapshot(pegs));
  EXPECT_EQ(none.outcome, OUTCOME_REJECT) << none.detail;
}

// "between" was parsed and then never applied: with one cap it bound that cap wherever it was.
TEST(GroundingCore, BetweenKeepsTheSubjectBetweenItsTwoAnchorsOrNamesTheUnsatisfiedPredicate) {
  const std::vector<Thing> scene = {{1, "peg_round", "green", 0.34, 0.20},
                                    {2, "cap", "red", 0.44, 0.08, 0.012},
                                    {3, "block", "orange", 0.54, -0.04},
                                    {4, "cap", "blue", 0.32, -0.18, 0.012}};
  const GroundingDecision d = Ground(Intent("Take the cap between the peg and the block."), Snapshot(scene));
  ASSERT_TRUE(d.pass) << d.detail;
  EXPECT_EQ(Goals(d), (Strings{"grasped(inst-2)"}));
  // the only cap is beside the block, not between: the relation cannot hold
  const GroundingDecision r = Ground(Intent("Take the cap between the peg and the block."),
                                     Snapshot({scene[0], scene[2], {4, "cap", "blue", 0.32, -0.18, 0.012}}));
  EXPECT_EQ(r.outcome, OUTCOME_REJECT);
  EXPECT_EQ(r.reason, REASON_INCONSISTENT_RELATION);
  ASSERT_EQ(r.unsatisfied.size(), 1u);
  EXPECT_NE(r.unsatisfied[0].find("between("), std::string::npos) << r.unsatisfied[0];
}

TEST(GroundingCore, APartTheAssetDoesNotHaveIsPartUnresolved) {
  const GroundingDecision d = Ground(Intent("Grasp the cap by the flange."), Snapshot(kOneBracket));
  EXPECT_EQ(d.outcome, OUTCOME_CLARIFY);
  EXPECT_EQ(d.reason, REASON_PART_UNRESOLVED);
  EXPECT_EQ(d.question_kind, QUESTION_KIND_WHICH_PART);
  EXPECT_NE(d.question.find("rim"), std::string::npos);
}

TEST(GroundingCore, UncalibratedRecordingLeavesBaseFrameQuantitiesMissing) {
  const GroundingDecision d = Ground(Intent("Insert the blue bracket into socket A."), Snapshot(kOneBracket, false));
  EXPECT_EQ(d.outcome, OUTCOME_CLARIFY);
  EXPECT_EQ(d.reason, REASON_FRAME_MISSING);
  EXPECT_NE(d.detail.find("calibration"), std::string::npos);
  // a base-frame relation cannot even pick the object without calibration
  const GroundingDecision r =
      Ground(Intent("Pick up the bracket on the left from the robot base viewpoint."), Snapshot(kTwoBrackets, false));
  EXPECT_EQ(r.reason, REASON_FRAME_MISSING);
}

TEST(GroundingCore, AnAmbiguousAvoidedEntityIsAvoidedInEveryInstance) {
  const std::vector<Thing> caps = {{1, "bracket_slotted", "blue", 0.45, 0.2},
                                   {2, "cap", "red", 0.5, -0.1, 0.012},
                                   {3, "cap", "red", 0.6, 0.1, 0.012}};
  const GroundingDecision d = Ground(Intent("Pick up the blue bracket and do not touch the red cap."), Snapshot(caps));
  ASSERT_TRUE(d.pass) << d.detail;
  EXPECT_EQ(Avoided(d), (Strings{"avoid_contact(inst-2)", "avoid_contact(inst-3)"}));
}

TEST(GroundingCore, CategoryIsTheBestReadingAboveAFloorNeverAWeakSecondOne) {
  auto inst = [](std::vector<std::pair<std::string, double>> scores) {
    groundcell::SceneInstance in;
    for (const auto& [asset, score] : scores) {
      groundcell::CategoryScore c;
      c.asset(asset);
      c.score(score);
      in.categories().push_back(c);
    }
    return in;
  };
  const AssetLibrary& lib = Core().assets();
  // a low likelihood that is still the best reading counts
  const Asset* peg = BestAsset(inst({{"peg_round", 0.06}, {"block", 0.0}}), lib, "peg");
  ASSERT_NE(peg, nullptr);
  EXPECT_EQ(peg->name, "peg_round");
  // a weak second reading (under half the best) does not make a block a bracket
  EXPECT_EQ(BestAsset(inst({{"block", 0.77}, {"bracket_plain", 0.05}}), lib, "bracket"), nullptr);
  // an object of no known model scores about 0 everywhere: it is of no category
  EXPECT_EQ(BestAsset(inst({{"peg_round", 0.001}, {"block", 0.0}}), lib, ""), nullptr);
  // within a category the better model wins (slotted over plain)
  EXPECT_EQ(BestAsset(inst({{"bracket_slotted", 0.65}, {"bracket_plain", 0.15}}), lib, "bracket")->name,
            "bracket_slotted");
}

TEST(GroundingCore, AColourPerceptionCouldNotSettleIsAskedNotContradicted) {
  // perception: between orange and brown (docs/grounding.md, "Colour")
  groundcell::SceneSnapshot s = Snapshot(kOneBracket);
  auto& c = s.instances()[0].color();
  c.name("orange");
  c.ambiguous(true);
  for (const auto& [name, score] : std::vector<std::pair<const char*, double>>{{"orange", 0.45}, {"brown", 0.38}, {"red", 0.1}}) {
    groundcell::ColorScore cs;
    cs.name(name);
    cs.score(score);
    c.top().push_back(cs);
  }
  for (const char* colour : {"brown", "orange"}) {
    const groundcell::IntentRecord r = Intent(std::string("Insert the ") + colour + " bracket into socket A.");
    const GroundingDecision d = Ground(r, s);
    EXPECT_EQ(d.outcome, OUTCOME_CLARIFY) << colour << ": " << d.detail;
    EXPECT_EQ(d.reason, REASON_OBJECT_AMBIGUOUS) << colour;
    EXPECT_EQ(Candidates(d), (Strings{"inst-1"}));
    EXPECT_NE(d.question.find("orange or brown"), std::string::npos) << d.question;
    EXPECT_NE(d.question.find(std::string("not surely ") + colour), std::string::npos) << d.question;
    // the operator's answer names the colour again: accepted
    const GroundingDecision a = Ground(Answered(r, d, std::string("the ") + colour + " one"), s, 1);
    ASSERT_TRUE(a.pass) << colour << ": " << a.detail;
    EXPECT_EQ(Goals(a), (Strings{"inserted(inst-1, A)"}));
  }
  // a colour it is not ambiguous about is still a contradiction, and says what was seen
  const GroundingDecision blue = Ground(Intent("Insert the blue bracket into socket A."), s);
  EXPECT_EQ(blue.reason, REASON_CONTRADICTION);
  EXPECT_NE(blue.detail.find("inst-1 is orange or brown"), std::string::npos) << blue.detail;
  // and a settled colour binds at once
  const GroundingDecision sure = Ground(Intent("Insert the blue bracket into socket A."), Snapshot(kOneBracket));
  EXPECT_TRUE(sure.pass) << sure.detail;
}

TEST(GroundingCore, AnObjectOfNoKnownModelIsNeverBound) {
  groundcell::SceneSnapshot s = Snapshot({{1, "unknown", "red", 0.45, 0.2}});
  s.instances()[0].categories()[0].score(1.0);
  const GroundingDecision d = Ground(Intent("Pick up the red block."), s);
  EXPECT_EQ(d.outcome, OUTCOME_REJECT);
  EXPECT_EQ(d.reason, REASON_OBJECT_NOT_FOUND);
  EXPECT_NE(DescribeInstance(s.instances()[0], Core().assets()).find("object of no known model"), std::string::npos);
}

TEST(GroundingCore, ASegmentThatMayBeSeveralObjectsIsNeverBoundAsOne) {
  // perception: a blue segment that fits a bracket weakly and may be two brackets side by side
  std::vector<Thing> things = kOneBracket;
  things[0].x = 0.40;
  things.push_back({3, "bracket_plain", "blue", 0.45, -0.20});
  groundcell::SceneSnapshot s = Snapshot(things);
  s.instances()[2].categories()[0].score(0.1);
  s.instances()[2].may_be_several(true);
  // the one clear blue bracket is not "the blue bracket": another may be in the segment
  for (const char* text : {"Pick up the blue bracket.", "Pick up the bracket.", "Insert the blue bracket into socket A."}) {
    SCOPED_TRACE(text);
    const GroundingDecision d = Ground(Intent(text), s);
    EXPECT_FALSE(d.pass);
    EXPECT_EQ(d.outcome, OUTCOME_INSPECT);
    EXPECT_EQ(d.reason, REASON_PRECONDITION_UNKNOWN);
    EXPECT_NE(d.detail.find("inst-3 (blue segment that may be several objects"), std::string::npos) << d.detail;
  }
  // without the clear bracket: still not bound, and not "nothing found"
  s.instances().erase(s.instances().begin());
  const GroundingDecision alone = Ground(Intent("Pick up the blue bracket."), s);
  EXPECT_EQ(alone.outcome, OUTCOME_INSPECT) << alone.detail;
  // what its colour rules out it cannot hold: the red cap binds
  const GroundingDecision cap = Ground(Intent("Pick up the red cap."), s);
  ASSERT_TRUE(cap.pass) << cap.detail;
  EXPECT_EQ(Goals(cap), (Strings{"grasped(inst-2)"}));
  // a socket is a fixture: a segment on the table is never one
  const GroundingDecision socket = Ground(Intent("Insert the red cap into socket A."), s);
  EXPECT_NE(socket.outcome, OUTCOME_INSPECT) << socket.detail;
}

TEST(GroundingCore, NoObservationIsStale) {
  const groundcell::IntentRecord r = Intent("Pick up the blue bracket.");
  const GroundingDecision d = Core().Ground({&r, nullptr, 0.2, 0});
  EXPECT_EQ(d.outcome, OUTCOME_REJECT);
  EXPECT_EQ(d.reason, REASON_STALE_OBSERVATION);
  groundcell::SceneSnapshot broken = Snapshot(kOneBracket);
  broken.error("cannot read depth_0000.png");
  const GroundingDecision b = Ground(r, broken);
  EXPECT_EQ(b.reason, REASON_STALE_OBSERVATION);
  EXPECT_NE(b.detail.find("depth_0000.png"), std::string::npos);
}

}  // namespace
}  // namespace groundcell::grounding
