// The language proposer's parser: each construction of the instruction language, with the
// typed values it must produce.
#include "parser.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "gc_records_fast.hpp"
#include "schema_gate_core.hpp"

namespace groundcell::proposer {
namespace {

const lexicon::Lexicon& Lex() {
  static const lexicon::Lexicon lex = lexicon::LoadLexicon(lexicon::DefaultLexiconFile());
  return lex;
}

ParseOutput Parse(std::string_view text) { return ParseInstruction(text, Lex()); }

std::string Why(const ParseOutput& out) {
  return "status " + std::string(idl::ToString(out.status)) + ", note '" + out.note +
         "', unknown: " + ::testing::PrintToString(out.unknown_words);
}

/** Parses `text` and expects it to read completely. */
ParseOutput Ok(std::string_view text) {
  ParseOutput out = Parse(text);
  EXPECT_EQ(out.status, PARSE_STATUS_OK) << text << ": " << Why(out);
  EXPECT_FALSE(out.flagged_forbidden) << text;
  EXPECT_TRUE(out.unknown_words.empty()) << text;
  return out;
}

const groundcell::ObjectRef& Obj(const groundcell::TypedIntent& in, const std::string& ref) {
  for (const auto& o : in.objects()) {
    if (o.ref().to_string() == ref) return o;
  }
  static const groundcell::ObjectRef none;
  ADD_FAILURE() << "no object '" << ref << "'";
  return none;
}

/** "color=blue,shape=slotted": an object's attributes (they are kept sorted by kind, word). */
std::string Attrs(const groundcell::ObjectRef& o) {
  std::string s;
  for (const auto& a : o.attributes()) {
    s += (s.empty() ? "" : ",") + std::string(idl::ToString(a.kind())) + "=" + a.word().to_string();
  }
  return s;
}

/** A compact, typed reading of the goals: "1:grasped(o1) 2:inserted(o1,o2)". */
std::string Goals(const groundcell::TypedIntent& in) {
  std::string s;
  for (const auto& g : in.goals()) {
    s += (s.empty() ? "" : " ") + std::to_string(g.step()) + ":" + std::string(idl::ToString(g.kind())) + "(" +
         g.subject().to_string();
    if (!g.subject_part().to_string().empty()) s += "." + g.subject_part().to_string();
    if (!g.target().to_string().empty()) s += "," + g.target().to_string();
    if (!g.target_part().to_string().empty()) s += "." + g.target_part().to_string();
    s += ")";
  }
  return s;
}

std::string Relations(const groundcell::TypedIntent& in) {
  std::string s;
  for (const auto& r : in.relations()) {
    s += (s.empty() ? "" : " ") + std::string(idl::ToString(r.kind())) + "(" + r.subject().to_string() + "," +
         r.anchor().to_string() + (r.anchor2().to_string().empty() ? "" : "," + r.anchor2().to_string()) + ")@" +
         std::string(idl::ToString(r.frame().kind()));
  }
  return s;
}

std::string Prohibitions(const groundcell::TypedIntent& in) {
  std::string s;
  for (const auto& p : in.prohibitions()) {
    s += (s.empty() ? "" : " ") + std::string(idl::ToString(p.kind())) + "(" + p.entity().to_string() + ")";
  }
  return s;
}

std::string Describe(const groundcell::TypedIntent& in, const std::string& ref) { return schema::Describe(in, ref); }

/** The typed-contract hash the schema gate would give this reading. */
std::string Contract(std::string_view text) {
  const ParseOutput out = Ok(text);
  return schema::ContractHash(schema::Canonicalize(out.intent, Lex()));
}

void ExpectNoQuantity(const QuantityValue& q) {
  EXPECT_FALSE(q.has_value());
  EXPECT_EQ(q.unit(), UNIT_NONE);
}

// ================================================================ goal verbs

TEST(ParserGoalTest, GraspVerbsMeanGrasped) {
  for (const char* text : {"Grasp the peg.", "Pick up the peg", "Pick the peg up", "Take the peg", "Grab the peg",
                           "Get hold of the peg", "Hold the peg"}) {
    SCOPED_TRACE(text);
    const ParseOutput out = Ok(text);
    ASSERT_EQ(out.intent.goals().size(), 1u);
    const GoalPredicate& g = out.intent.goals()[0];
    EXPECT_EQ(g.kind(), GOAL_KIND_GRASPED);
    EXPECT_EQ(g.step(), 1u);
    EXPECT_EQ(g.subject().to_string(), "o1");
    EXPECT_EQ(g.target().to_string(), "");
    ExpectNoQuantity(g.offset());
    ASSERT_EQ(out.intent.objects().size(), 1u);
    EXPECT_EQ(Obj(out.intent, "o1").category().to_string(), "peg");
    EXPECT_FALSE(Obj(out.intent, "o1").deictic());
    EXPECT_TRUE(out.intent.relations().empty());
    EXPECT_TRUE(out.intent.prohibitions().empty());
    EXPECT_EQ(out.intent.viewpoint().kind(), FRAME_KIND_NONE);
    EXPECT_FALSE(out.intent.viewpoint_explicit());
  }
}

TEST(ParserGoalTest, PlaceVerbsMeanPlaced) {
  for (const char* text : {"Place the peg on the block", "Put the peg on the block.", "Set down the peg on the block",
                           "Put down the peg onto the block", "Set the peg on the block", "Lay the peg on the block"}) {
    SCOPED_TRACE(text);
    const ParseOutput out = Ok(text);
    EXPECT_EQ(Goals(out.intent), "1:placed(o1,o2)");
    EXPECT_EQ(Obj(out.intent, "o1").category().to_string(), "peg");
    EXPECT_EQ(Obj(out.intent, "o2").category().to_string(), "block");
    EXPECT_TRUE(out.intent.relations().empty()) << Relations(out.intent);
  }
  // "on top of" as a destination is the placement itself, not an extra relation
  const ParseOutput top = Ok("Put the red cap on top of the block.");
  EXPECT_EQ(Goals(top.intent), "1:placed(o1,o2)");
  EXPECT_TRUE(top.intent.relations().empty()) << Relations(top.intent);
}

TEST(ParserGoalTest, InsertVerbsMeanInserted) {
  for (const char* text : {"Insert the peg into socket A", "Assemble the peg into socket A", "Fit the peg into socket A",
                           "Plug the peg into socket A", "Seat the peg in socket A", "Mount the peg on socket A",
                           "Push in the peg into socket A"}) {
    SCOPED_TRACE(text);
    const ParseOutput out = Ok(text);
    ASSERT_EQ(out.intent.goals().size(), 1u);
    const GoalPredicate& g = out.intent.goals()[0];
    EXPECT_EQ(g.kind(), GOAL_KIND_INSERTED);
    EXPECT_EQ(Obj(out.intent, g.subject().to_string()).category().to_string(), "peg");
    const auto& socket = Obj(out.intent, g.target().to_string());
    EXPECT_EQ(socket.category().to_string(), "socket");
    EXPECT_EQ(socket.fixture_label().to_string(), "A");
  }
}

TEST(ParserGoalTest, AssembleIntoTakesTheHeldObject) {
  // "assemble into" is one verb phrase, and its "into" still introduces the target
  const ParseOutput out = Ok("Grasp the peg, then assemble into socket A");
  EXPECT_EQ(Goals(out.intent), "1:grasped(o1) 2:inserted(o1,o2)");
  EXPECT_EQ(Obj(out.intent, "o2").fixture_label().to_string(), "A");
}

TEST(ParserGoalTest, AClauseWithoutAnObjectActsOnTheNextClausesObject) {
  // "pause above B" names no object: it is what the next clause inserts, not another "that one"
  const ParseOutput out = Ok("Pause 12 mm above socket B, then insert the peg.");
  ASSERT_EQ(out.intent.goals().size(), 2u);
  EXPECT_EQ(out.intent.goals()[0].subject(), out.intent.goals()[1].subject());
  EXPECT_EQ(Describe(out.intent, out.intent.goals()[0].subject().to_string()), Describe(out.intent, out.intent.goals()[1].subject().to_string()));
  for (const auto& o : out.intent.objects()) EXPECT_FALSE(o.deictic()) << o.ref();
  // with nothing named after it, it stays the object held, which grounding asks about
  const ParseOutput alone = Ok("Pause 12 mm above socket B, then insert it.");
  ASSERT_EQ(alone.intent.goals().size(), 2u);
  EXPECT_TRUE(Obj(alone.intent, alone.intent.goals()[0].subject().to_string()).deictic());
}

TEST(ParserGoalTest, MoveVerbsMeanAt) {
  for (const char* text : {"Move the block to position C", "Bring the block to position C",
                           "Transport the block to position C", "Carry the block to position C"}) {
    SCOPED_TRACE(text);
    const ParseOutput out = Ok(text);
    ASSERT_EQ(out.intent.goals().size(), 1u);
    EXPECT_EQ(out.intent.goals()[0].kind(), GOAL_KIND_AT);
    EXPECT_EQ(Goals(out.intent), "1:at(o1,o2)");
    EXPECT_EQ(Obj(out.intent, "o1").category().to_string(), "block");
    EXPECT_EQ(Obj(out.intent, "o2").category().to_string(), "socket");
    EXPECT_EQ(Obj(out.intent, "o2").fixture_label().to_string(), "C");
  }
}

TEST(ParserGoalTest, MoveNextToMakesTheAnchorTheDestination) {
  const ParseOutput out = Ok("Move the cube next to the red cap.");
  EXPECT_EQ(Goals(out.intent), "1:at(o1,o2)");
  EXPECT_EQ(Relations(out.intent), "next_to(o1,o2)@base");
  EXPECT_EQ(Attrs(Obj(out.intent, "o2")), "color=red");
}

TEST(ParserGoalTest, StopAndHoverMeanAboveWithTheOffset) {
  for (const char* text : {"Stop 15 mm above socket A", "Hover 15 mm above socket A", "Pause 15 mm over socket A",
                           "Halt 15 mm above socket A", "Stop at 15 mm above socket A"}) {
    SCOPED_TRACE(text);
    const ParseOutput out = Ok(text);
    ASSERT_EQ(out.intent.goals().size(), 1u);
    const GoalPredicate& g = out.intent.goals()[0];
    EXPECT_EQ(g.kind(), GOAL_KIND_ABOVE);
    EXPECT_TRUE(g.offset().has_value());
    EXPECT_DOUBLE_EQ(g.offset().value(), 15.0);
    EXPECT_EQ(g.offset().unit(), UNIT_MILLIMETRE);
    // nothing was grasped in this instruction: the subject is the held object, left for grounding
    const auto& held = Obj(out.intent, g.subject().to_string());
    EXPECT_TRUE(held.deictic());
    EXPECT_EQ(held.category().to_string(), "");
    EXPECT_EQ(Obj(out.intent, g.target().to_string()).fixture_label().to_string(), "A");
    ASSERT_EQ(out.intent.quantities().size(), 1u);
    EXPECT_EQ(out.intent.quantities()[0].role().to_string(), "precontact_offset");
    EXPECT_DOUBLE_EQ(out.intent.quantities()[0].quantity().value(), 15.0);
  }
  // without a distance: above, no offset, no quantity slot
  const ParseOutput plain = Ok("Hover above the block");
  ASSERT_EQ(plain.intent.goals().size(), 1u);
  EXPECT_EQ(plain.intent.goals()[0].kind(), GOAL_KIND_ABOVE);
  ExpectNoQuantity(plain.intent.goals()[0].offset());
  EXPECT_TRUE(plain.intent.quantities().empty());
}

TEST(ParserGoalTest, StopWithoutWhereIsIncomplete) {
  EXPECT_EQ(Parse("Stop 15 mm").status, PARSE_STATUS_INCOMPLETE);
  EXPECT_EQ(Parse("Stop 15 mm above").status, PARSE_STATUS_INCOMPLETE);
}

TEST(ParserGoalTest, ReleaseMeansReleased) {
  const ParseOutput out = Ok("Release the bracket");
  EXPECT_EQ(Goals(out.intent), "1:released(o1)");
  EXPECT_EQ(Obj(out.intent, "o1").category().to_string(), "bracket");
  for (const char* text : {"Grasp the bracket and release it", "Grasp the bracket, then let go of it",
                           "Grasp the bracket, then drop it", "Grasp the bracket and release"}) {
    SCOPED_TRACE(text);
    const ParseOutput seq = Ok(text);
    EXPECT_EQ(Goals(seq.intent), "1:grasped(o1) 2:released(o1)");
    EXPECT_EQ(seq.intent.objects().size(), 1u);
  }
  // without anything grasped before: the held object, unresolved
  const ParseOutput alone = Ok("Release");
  EXPECT_EQ(Goals(alone.intent), "1:released(o1)");
  EXPECT_TRUE(Obj(alone.intent, "o1").deictic());
}

TEST(ParserGoalTest, RetreatMeansRetreated) {
  for (const char* text : {"Retreat", "Retreat.", "Back off", "Withdraw", "Pull back please"}) {
    SCOPED_TRACE(text);
    const ParseOutput out = Ok(text);
    ASSERT_EQ(out.intent.goals().size(), 1u);
    EXPECT_EQ(out.intent.goals()[0].kind(), GOAL_KIND_RETREATED);
    EXPECT_EQ(out.intent.goals()[0].subject().to_string(), "");
    EXPECT_EQ(out.intent.goals()[0].target().to_string(), "");
    EXPECT_TRUE(out.intent.objects().empty());
  }
}

TEST(ParserGoalTest, AGoalWithoutItsObjectIsIncomplete) {
  EXPECT_EQ(Parse("Grasp.").status, PARSE_STATUS_INCOMPLETE);
  EXPECT_EQ(Parse("Insert the peg.").status, PARSE_STATUS_INCOMPLETE);  // into what?
  EXPECT_EQ(Parse("Move the block").status, PARSE_STATUS_INCOMPLETE);   // to where?
  EXPECT_EQ(Parse("Put the peg into").status, PARSE_STATUS_INCOMPLETE);
}

// ================================================================ sequencing

TEST(ParserSequenceTest, AndThen) {
  const ParseOutput out = Ok("Grasp the peg and then insert it into socket A");
  EXPECT_EQ(Goals(out.intent), "1:grasped(o1) 2:inserted(o1,o2)");
}

TEST(ParserSequenceTest, Then) {
  EXPECT_EQ(Goals(Ok("Grasp the peg then insert it into socket A").intent), "1:grasped(o1) 2:inserted(o1,o2)");
  EXPECT_EQ(Goals(Ok("Grasp the peg, then insert it into socket A").intent), "1:grasped(o1) 2:inserted(o1,o2)");
}

TEST(ParserSequenceTest, AfterThat) {
  EXPECT_EQ(Goals(Ok("Grasp the peg. After that, insert it into socket A.").intent), "1:grasped(o1) 2:inserted(o1,o2)");
  EXPECT_EQ(Goals(Ok("Grasp the peg after that insert it into socket A").intent), "1:grasped(o1) 2:inserted(o1,o2)");
}

TEST(ParserSequenceTest, CommasAndAnd) {
  const ParseOutput out = Ok("Grasp the peg, insert it into socket A, release it, retreat");
  EXPECT_EQ(Goals(out.intent), "1:grasped(o1) 2:inserted(o1,o2) 3:released(o1) 4:retreated()");
  EXPECT_EQ(Goals(Ok("Grasp the peg and insert it into hole A").intent), "1:grasped(o1) 2:inserted(o1,o2)");
}

TEST(ParserSequenceTest, FirstThenFinally) {
  const ParseOutput out = Ok("First grasp the peg, then place it on the block, finally retreat.");
  EXPECT_EQ(Goals(out.intent), "1:grasped(o1) 2:placed(o1,o2) 3:retreated()");
  ASSERT_EQ(out.intent.goals().size(), 3u);
  for (uint32_t i = 0; i < 3; ++i) EXPECT_EQ(out.intent.goals()[i].step(), i + 1);
}

TEST(ParserSequenceTest, NoMoreGoalsThanTheSchemaHolds) {
  // the intent's sequences hold at most 8 entries: more is refused, never cut silently
  const ParseOutput eight = Ok("Grasp the peg, release it, grasp the cap, release it, grasp the block, release it, "
                               "grasp the bracket, release it");
  EXPECT_EQ(eight.intent.goals().size(), 8u);
  const ParseOutput nine = Parse("Grasp the peg, release it, grasp the cap, release it, grasp the block, release it, "
                                 "grasp the bracket, release it, retreat");
  EXPECT_EQ(nine.status, PARSE_STATUS_INCOMPLETE) << Why(nine);
  EXPECT_TRUE(nine.intent.goals().empty());
  const ParseOutput colours = Parse("Grasp the red blue green yellow orange purple black white gray bracket");
  EXPECT_EQ(colours.status, PARSE_STATUS_INCOMPLETE) << Why(colours);
}

// ================================================================ object references

TEST(ParserObjectTest, CategoryNouns) {
  const std::map<std::string, std::string> nouns{
      {"bracket", "bracket"}, {"angle bracket", "bracket"}, {"cap", "cap"},       {"lid", "cap"},
      {"peg", "peg"},         {"pin", "peg"},               {"dowel", "peg"},     {"block", "block"},
      {"cube", "block"},      {"brick", "block"},           {"socket", "socket"}, {"hole", "socket"},
      {"position", "socket"}, {"receptacle", "socket"}};
  for (const auto& [word, category] : nouns) {
    SCOPED_TRACE(word);
    const ParseOutput out = Ok("Grasp the " + word);
    ASSERT_EQ(out.intent.objects().size(), 1u);
    EXPECT_EQ(out.intent.objects()[0].category().to_string(), category);
    EXPECT_EQ(out.intent.objects()[0].fixture_label().to_string(), "");
  }
}

TEST(ParserObjectTest, ColourAndShapeAttributes) {
  const ParseOutput out = Ok("Grasp the blue slotted bracket");
  const auto& o = Obj(out.intent, "o1");
  EXPECT_EQ(o.category().to_string(), "bracket");
  ASSERT_EQ(o.attributes().size(), 2u);
  EXPECT_EQ(o.attributes()[0].kind(), ATTRIBUTE_KIND_COLOR);
  EXPECT_EQ(o.attributes()[0].word().to_string(), "blue");
  EXPECT_EQ(o.attributes()[1].kind(), ATTRIBUTE_KIND_SHAPE);
  EXPECT_EQ(o.attributes()[1].word().to_string(), "slotted");
  // order of the adjectives and synonyms do not matter; canonical values are stored
  EXPECT_EQ(Attrs(Obj(Ok("Grasp the slotted blue bracket").intent, "o1")), "color=blue,shape=slotted");
  EXPECT_EQ(Attrs(Obj(Ok("Grasp the grey cylindrical peg").intent, "o1")), "color=gray,shape=round");
  EXPECT_EQ(Attrs(Obj(Ok("Grasp the big violet cube").intent, "o1")), "color=purple,size=large");
  EXPECT_EQ(Attrs(Obj(Ok("Grasp the small round peg").intent, "o1")), "shape=round,size=small");
  // a repeated adjective is one attribute
  EXPECT_EQ(Attrs(Obj(Ok("Grasp the red red cap").intent, "o1")), "color=red");
}

TEST(ParserObjectTest, NamedFixtures) {
  {
    const ParseOutput out = Ok("Insert the peg into socket A");
    const auto& s = Obj(out.intent, "o2");
    EXPECT_EQ(s.category().to_string(), "socket");
    EXPECT_EQ(s.fixture_label().to_string(), "A");
    EXPECT_TRUE(s.attributes().empty());
  }
  {
    const ParseOutput out = Ok("Insert the peg into the marked socket A");
    const auto& s = Obj(out.intent, "o2");
    EXPECT_EQ(s.category().to_string(), "socket");
    EXPECT_EQ(s.fixture_label().to_string(), "A");
    ASSERT_EQ(s.attributes().size(), 1u);
    EXPECT_EQ(s.attributes()[0].kind(), ATTRIBUTE_KIND_MARK);
    EXPECT_EQ(s.attributes()[0].word().to_string(), "marked");
    EXPECT_EQ(Attrs(Obj(Ok("Insert the peg into the labelled socket A").intent, "o2")), "mark=marked");
  }
  for (const auto& [text, label] : std::vector<std::pair<std::string, std::string>>{
           {"Insert the peg into position A", "A"}, {"Insert the peg into hole B", "B"},
           {"Insert the peg into socket c", "C"}, {"Insert the peg into B", "B"}, {"Move the block to position H", "H"}}) {
    SCOPED_TRACE(text);
    const ParseOutput out = Ok(text);
    const auto& s = Obj(out.intent, out.intent.goals()[0].target().to_string());
    EXPECT_EQ(s.category().to_string(), "socket");
    EXPECT_EQ(s.fixture_label().to_string(), label);
  }
}

TEST(ParserObjectTest, AnArticleInCapitalsIsNoLabel) {
  // case does not change the reading: "GRASP A PEG" is "grasp a peg", not socket A
  const ParseOutput out = Ok("GRASP A PEG");
  ASSERT_EQ(out.intent.objects().size(), 1u);
  EXPECT_EQ(Obj(out.intent, "o1").category().to_string(), "peg");
  EXPECT_EQ(Obj(out.intent, "o1").fixture_label().to_string(), "");
  const ParseOutput into = Ok("INSERT A PEG INTO A");
  EXPECT_EQ(Obj(into.intent, "o1").category().to_string(), "peg");
  EXPECT_EQ(Obj(into.intent, "o2").fixture_label().to_string(), "A");
}

TEST(ParserObjectTest, Parts) {
  {
    const ParseOutput out = Ok("Grasp the bracket by its flange");
    EXPECT_EQ(Obj(out.intent, "o1").part().to_string(), "flange");
    EXPECT_EQ(out.intent.goals()[0].subject_part().to_string(), "flange");
  }
  for (const char* text : {"Grasp the bracket by the flange", "Grasp the bracket at its flange"}) {
    EXPECT_EQ(Goals(Ok(text).intent), "1:grasped(o1.flange)") << text;
  }
  // the slot of an object as a target
  {
    const ParseOutput out = Ok("Insert the peg into the slot of the bracket");
    EXPECT_EQ(Goals(out.intent), "1:inserted(o1,o2.slot)");
    EXPECT_EQ(Obj(out.intent, "o2").category().to_string(), "bracket");
    EXPECT_EQ(Obj(out.intent, "o2").part().to_string(), "slot");
  }
  EXPECT_EQ(Goals(Ok("Insert the peg into the bracket's slot").intent), "1:inserted(o1,o2.slot)");
  // "the slot" alone: an object known by its part, left for grounding
  {
    const ParseOutput out = Ok("Insert the peg into the slot");
    EXPECT_EQ(Goals(out.intent), "1:inserted(o1,o2.slot)");
    const auto& slot = Obj(out.intent, "o2");
    EXPECT_EQ(slot.category().to_string(), "");
    EXPECT_EQ(slot.part().to_string(), "slot");
    EXPECT_FALSE(slot.deictic());
  }
}

TEST(ParserObjectTest, OrdinalsAndSuperlatives) {
  {
    const auto& o = Obj(Ok("Grasp the second peg").intent, "o1");
    EXPECT_EQ(o.selector(), SELECTOR_KIND_ORDINAL);
    EXPECT_EQ(o.ordinal(), 2u);
    EXPECT_EQ(o.selector_frame().kind(), FRAME_KIND_NONE);
  }
  EXPECT_EQ(Obj(Ok("Grasp the 2nd peg").intent, "o1").ordinal(), 2u);
  EXPECT_EQ(Obj(Ok("Grasp the third peg").intent, "o1").ordinal(), 3u);
  {
    const auto& o = Obj(Ok("Grasp the leftmost peg").intent, "o1");
    EXPECT_EQ(o.selector(), SELECTOR_KIND_LEFTMOST);
    EXPECT_EQ(o.selector_frame().kind(), FRAME_KIND_NONE);  // needs a viewpoint
  }
  EXPECT_EQ(Obj(Ok("Grasp the rightmost peg").intent, "o1").selector(), SELECTOR_KIND_RIGHTMOST);
  {
    const auto& o = Obj(Ok("Grasp the nearest peg").intent, "o1");
    EXPECT_EQ(o.selector(), SELECTOR_KIND_NEAREST);
    EXPECT_EQ(o.selector_frame().kind(), FRAME_KIND_BASE);  // distance needs no viewpoint
  }
  EXPECT_EQ(Obj(Ok("Grasp the closest peg").intent, "o1").selector(), SELECTOR_KIND_NEAREST);
  EXPECT_EQ(Obj(Ok("Grasp the farthest cube").intent, "o1").selector(), SELECTOR_KIND_FARTHEST);
  // "the second from the left": counted from that side
  {
    const auto& o = Obj(Ok("Grasp the second bracket from the left").intent, "o1");
    EXPECT_EQ(o.selector(), SELECTOR_KIND_LEFTMOST);
    EXPECT_EQ(o.ordinal(), 2u);
  }
  EXPECT_EQ(Obj(Ok("Grasp the third block from the right").intent, "o1").selector(), SELECTOR_KIND_RIGHTMOST);
}

TEST(ParserObjectTest, DeixisIsAnUnresolvedReference) {
  for (const char* text : {"Grasp that one", "Grasp it", "Grasp this", "Grasp this one", "Grasp that"}) {
    SCOPED_TRACE(text);
    const ParseOutput out = Ok(text);
    ASSERT_EQ(out.intent.objects().size(), 1u);
    const auto& o = out.intent.objects()[0];
    EXPECT_TRUE(o.deictic());
    EXPECT_EQ(o.category().to_string(), "");
    EXPECT_EQ(Goals(out.intent), "1:grasped(o1)");
    EXPECT_EQ(Describe(out.intent, "o1"), "that one");
  }
  // a deictic determiner keeps the noun
  const auto& peg = Obj(Ok("Grasp that peg").intent, "o1");
  EXPECT_TRUE(peg.deictic());
  EXPECT_EQ(peg.category().to_string(), "peg");
}

TEST(ParserObjectTest, ItBindsToItsAntecedent) {
  // with an antecedent in the same instruction "it" is that object
  const ParseOutput out = Ok("Grasp the peg and insert it into socket A");
  EXPECT_EQ(out.intent.objects().size(), 2u);
  EXPECT_EQ(Goals(out.intent), "1:grasped(o1) 2:inserted(o1,o2)");
  // without one it stays unresolved
  const ParseOutput alone = Ok("Insert it into socket A");
  EXPECT_EQ(Goals(alone.intent), "1:inserted(o1,o2)");
  EXPECT_TRUE(Obj(alone.intent, "o1").deictic());
  // the held object of a stop is what a later "it" means
  const ParseOutput stop = Ok("Stop 15 mm above socket A and insert it");
  EXPECT_EQ(Goals(stop.intent), "1:above(o2,o1) 2:inserted(o2,o1)");
  EXPECT_EQ(stop.intent.objects().size(), 2u);
}

TEST(ParserObjectTest, TheSameDescriptionIsTheSameObject) {
  const ParseOutput out = Ok("Grasp the red cap, then place the red cap on the block");
  EXPECT_EQ(Goals(out.intent), "1:grasped(o1) 2:placed(o1,o2)");
  EXPECT_EQ(out.intent.objects().size(), 2u);
}

TEST(ParserObjectTest, UnknownNounIsReported) {
  const ParseOutput out = Parse("Grasp the flurble.");
  EXPECT_EQ(out.status, PARSE_STATUS_UNKNOWN_WORDS);
  EXPECT_EQ(out.unknown_words, (std::vector<std::string>{"flurble"}));
}

// ================================================================ spatial relations

TEST(ParserRelationTest, EveryRelationWithItsFrame) {
  struct Case {
    const char* text;
    RelationKind kind;
    FrameKind frame;  // without a viewpoint: none for viewpoint-dependent relations, base otherwise
  };
  const Case cases[] = {
      {"Grasp the peg left of the cap", RELATION_KIND_LEFT_OF, FRAME_KIND_NONE},
      {"Grasp the peg to the left of the cap", RELATION_KIND_LEFT_OF, FRAME_KIND_NONE},
      {"Grasp the peg right of the cap", RELATION_KIND_RIGHT_OF, FRAME_KIND_NONE},
      {"Grasp the peg on the right of the cap", RELATION_KIND_RIGHT_OF, FRAME_KIND_NONE},
      {"Grasp the peg in front of the cap", RELATION_KIND_IN_FRONT_OF, FRAME_KIND_NONE},
      {"Grasp the peg behind the cap", RELATION_KIND_BEHIND, FRAME_KIND_NONE},
      {"Grasp the peg near the cap", RELATION_KIND_NEAR, FRAME_KIND_BASE},
      {"Grasp the peg close to the cap", RELATION_KIND_NEAR, FRAME_KIND_BASE},
      {"Grasp the peg next to the cap", RELATION_KIND_NEXT_TO, FRAME_KIND_BASE},
      {"Grasp the peg above the cap", RELATION_KIND_ABOVE, FRAME_KIND_BASE},
      {"Grasp the peg inside the cap", RELATION_KIND_INSIDE, FRAME_KIND_BASE},
      {"Grasp the peg on the cap", RELATION_KIND_ON, FRAME_KIND_BASE},
      {"Grasp the peg on top of the cap", RELATION_KIND_ON, FRAME_KIND_BASE},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const ParseOutput out = Ok(c.text);
    EXPECT_EQ(Goals(out.intent), "1:grasped(o1)");
    ASSERT_EQ(out.intent.relations().size(), 1u);
    const RelationRef& r = out.intent.relations()[0];
    EXPECT_EQ(r.kind(), c.kind);
    EXPECT_EQ(r.subject().to_string(), "o1");
    EXPECT_EQ(r.anchor().to_string(), "o2");
    EXPECT_EQ(r.anchor2().to_string(), "");
    EXPECT_EQ(r.frame().kind(), c.frame);
    EXPECT_FALSE(r.negated());
    EXPECT_FALSE(r.margin().has_value());
    EXPECT_EQ(Obj(out.intent, "o2").category().to_string(), "cap");
  }
}

TEST(ParserRelationTest, Between) {
  const ParseOutput out = Ok("Take the cap between the peg and the block.");
  ASSERT_EQ(out.intent.relations().size(), 1u);
  const RelationRef& r = out.intent.relations()[0];
  EXPECT_EQ(r.kind(), RELATION_KIND_BETWEEN);
  EXPECT_EQ(Obj(out.intent, r.subject().to_string()).category().to_string(), "cap");
  EXPECT_EQ(Obj(out.intent, r.anchor().to_string()).category().to_string(), "peg");
  EXPECT_EQ(Obj(out.intent, r.anchor2().to_string()).category().to_string(), "block");
  EXPECT_EQ(r.frame().kind(), FRAME_KIND_BASE);
}

TEST(ParserRelationTest, WithoutAnchorRanksAmongAlternatives) {
  for (const char* text : {"Grasp the bracket on the left", "Grasp the left bracket", "Grasp the bracket to the left"}) {
    SCOPED_TRACE(text);
    const ParseOutput out = Ok(text);
    EXPECT_EQ(Relations(out.intent), "left_of(o1,)@none");
  }
  EXPECT_EQ(Relations(Ok("Insert it into the right hole.").intent), "right_of(o2,)@none");
  EXPECT_EQ(Relations(Ok("Grasp the cap in front").intent), "in_front_of(o1,)@none");
  EXPECT_EQ(Relations(Ok("Grasp the cap at the back").intent), "behind(o1,)@none");
}

TEST(ParserRelationTest, ConjoinedSidesShareTheirAnchor) {
  const ParseOutput out = Ok("Insert the peg into the socket both left and right of A.");
  EXPECT_EQ(Goals(out.intent), "1:inserted(o1,o2)");
  EXPECT_EQ(Relations(out.intent), "left_of(o2,o3)@none right_of(o2,o3)@none");
  EXPECT_EQ(Obj(out.intent, "o3").fixture_label().to_string(), "A");
}

TEST(ParserRelationTest, DestinationRelationOfAPlacement) {
  const ParseOutput out = Ok("From the robot base viewpoint, place the block left of the cap.");
  EXPECT_EQ(Goals(out.intent), "1:placed(o1,o2)");
  EXPECT_EQ(Relations(out.intent), "left_of(o1,o2)@base");
}

// ================================================================ viewpoints

TEST(ParserViewpointTest, RobotBase) {
  for (const char* text : {"From the robot-base viewpoint, grasp the bracket on the left",
                           "From the robot base viewpoint grasp the bracket on the left",  // no comma
                           "From the robot base, grasp the bracket on the left",
                           "Grasp the bracket on the left from the robot's viewpoint",
                           "grasp the bracket from the robot's viewpoint on the left",  // in the middle
                           "In the base frame, grasp the bracket on the left"}) {
    SCOPED_TRACE(text);
    const ParseOutput out = Ok(text);
    EXPECT_EQ(out.intent.viewpoint().kind(), FRAME_KIND_BASE);
    EXPECT_TRUE(out.intent.viewpoint_explicit());
    EXPECT_EQ(Relations(out.intent), "left_of(o1,)@base");
    EXPECT_EQ(Goals(out.intent), "1:grasped(o1)");
  }
}

TEST(ParserViewpointTest, Operator) {
  for (const char* text : {"From my side, grasp the peg on the right", "From my side grasp the peg on the right",
                           "Grasp the peg on the right from my viewpoint", "From where I stand, grasp the right peg",
                           "Grasp the peg on my right"}) {
    SCOPED_TRACE(text);
    const ParseOutput out = Ok(text);
    EXPECT_EQ(out.intent.viewpoint().kind(), FRAME_KIND_OPERATOR);
    EXPECT_EQ(Relations(out.intent), "right_of(o1,)@operator");
  }
}

TEST(ParserViewpointTest, Camera) {
  const ParseOutput out = Ok("From the camera, grasp the peg behind the block");
  EXPECT_EQ(out.intent.viewpoint().kind(), FRAME_KIND_CAMERA);
  EXPECT_EQ(Relations(out.intent), "behind(o1,o2)@camera");
  const auto& o = Obj(Ok("Grasp the leftmost bracket from the camera viewpoint").intent, "o1");
  EXPECT_EQ(o.selector(), SELECTOR_KIND_LEFTMOST);
  EXPECT_EQ(o.selector_frame().kind(), FRAME_KIND_CAMERA);
}

TEST(ParserViewpointTest, OnlyViewpointDependentRelationsTakeIt) {
  const ParseOutput out = Ok("From my side, grasp the peg left of the cap and near the block");
  EXPECT_EQ(Relations(out.intent), "left_of(o1,o2)@operator near(o1,o3)@base");
  const auto& nearest = Obj(Ok("From the camera, grasp the nearest peg").intent, "o1");
  EXPECT_EQ(nearest.selector_frame().kind(), FRAME_KIND_BASE);
}

TEST(ParserViewpointTest, TwoDifferentViewpointsAreIncomplete) {
  const ParseOutput out = Parse("From my side, from the camera, grasp the left peg");
  EXPECT_EQ(out.status, PARSE_STATUS_INCOMPLETE);
  EXPECT_EQ(out.note, "two different viewpoints in one instruction");
  // the same one twice is fine
  EXPECT_EQ(Ok("From my side, grasp the left peg from my viewpoint").intent.viewpoint().kind(), FRAME_KIND_OPERATOR);
}

// ================================================================ quantities

TEST(ParserQuantityTest, DigitsAndUnits) {
  struct Case {
    const char* text;
    double value;
    Unit unit;
  };
  const Case cases[] = {
      {"Stop 15 mm above socket A", 15, UNIT_MILLIMETRE},
      {"Stop 15mm above socket A", 15, UNIT_MILLIMETRE},
      {"Stop 3 millimetre above socket A", 3, UNIT_MILLIMETRE},
      {"Stop 15 millimetres above socket A", 15, UNIT_MILLIMETRE},
      {"Stop 15 millimeters above socket A", 15, UNIT_MILLIMETRE},
      {"Stop 1.5 cm above socket A", 1.5, UNIT_CENTIMETRE},
      {"Stop 2 centimetres above socket A", 2, UNIT_CENTIMETRE},
      {"Stop 0.02 m above socket A", 0.02, UNIT_METRE},
      {"Stop 1 metre above socket A", 1, UNIT_METRE},
      {"Stop 2 metres above socket A", 2, UNIT_METRE},
      {"Stop 2 meters above socket A", 2, UNIT_METRE},
      {"Stop 1 in above socket A", 1, UNIT_INCH},
      {"Stop 1 inch above socket A", 1, UNIT_INCH},
      {"Stop 2 inches above socket A", 2, UNIT_INCH},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const ParseOutput out = Ok(c.text);
    ASSERT_EQ(out.intent.quantities().size(), 1u);
    const QuantityValue& q = out.intent.quantities()[0].quantity();
    EXPECT_TRUE(q.has_value());
    EXPECT_DOUBLE_EQ(q.value(), c.value);
    EXPECT_EQ(q.unit(), c.unit);
    EXPECT_EQ(out.intent.goals()[0].offset(), q);
  }
}

TEST(ParserQuantityTest, NumberWords) {
  struct Case {
    const char* text;
    double value;
  };
  const Case cases[] = {
      {"Stop fifteen mm above socket A", 15},        {"Stop twenty-five mm above socket A", 25},
      {"Stop twenty five mm above socket A", 25},    {"Stop one hundred mm above socket A", 100},
      {"Stop half an inch above socket A", 0.5},     {"Stop zero mm above socket A", 0},
      {"Stop ninety nine mm above socket A", 99},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const ParseOutput out = Ok(c.text);
    ASSERT_EQ(out.intent.quantities().size(), 1u);
    EXPECT_DOUBLE_EQ(out.intent.quantities()[0].quantity().value(), c.value);
    EXPECT_NE(out.intent.quantities()[0].quantity().unit(), UNIT_NONE);
  }
  EXPECT_EQ(Ok("Stop half an inch above socket A").intent.quantities()[0].quantity().unit(), UNIT_INCH);
}

TEST(ParserQuantityTest, NoUnitStaysUnitless) {
  for (const char* text : {"Stop 15 above socket A", "Stop fifteen above socket A", "Hover twenty above hole B"}) {
    SCOPED_TRACE(text);
    const ParseOutput out = Ok(text);
    ASSERT_EQ(out.intent.quantities().size(), 1u);
    const QuantityValue& q = out.intent.quantities()[0].quantity();
    EXPECT_TRUE(q.has_value());
    EXPECT_EQ(q.unit(), UNIT_NONE);  // never guessed
    EXPECT_EQ(out.intent.goals()[0].offset().unit(), UNIT_NONE);
    EXPECT_TRUE(out.intent.goals()[0].offset().has_value());
  }
}

TEST(ParserQuantityTest, KeepAwayDistance) {
  const ParseOutput out = Ok("Keep 5 cm away from the red cap and grasp the peg");
  EXPECT_EQ(Goals(out.intent), "1:grasped(o2)");
  ASSERT_EQ(out.intent.prohibitions().size(), 1u);
  const Prohibition& p = out.intent.prohibitions()[0];
  EXPECT_EQ(p.kind(), PROHIBITION_KIND_KEEP_AWAY);
  EXPECT_EQ(Attrs(Obj(out.intent, p.entity().to_string())), "color=red");
  EXPECT_TRUE(p.distance().has_value());
  EXPECT_DOUBLE_EQ(p.distance().value(), 5);
  EXPECT_EQ(p.distance().unit(), UNIT_CENTIMETRE);
  ASSERT_EQ(out.intent.quantities().size(), 1u);
  EXPECT_EQ(out.intent.quantities()[0].role().to_string(), "clearance");
  // and without a unit
  const ParseOutput bare = Ok("Keep 5 away from the red cap and grasp the peg");
  EXPECT_EQ(bare.intent.prohibitions()[0].distance().unit(), UNIT_NONE);
  EXPECT_TRUE(bare.intent.prohibitions()[0].distance().has_value());
}

TEST(ParserQuantityTest, TheSignIsKept) {
  // "-5 mm" is not "5 mm": the value stays negative for the gate to refuse
  const ParseOutput out = Ok("Stop -5 mm above socket A");
  EXPECT_DOUBLE_EQ(out.intent.goals()[0].offset().value(), -5);
}

TEST(ParserQuantityTest, NonLengthUnitsAreKeptForTheGate) {
  const ParseOutput out = Ok("Stop 15 seconds above socket A.");
  EXPECT_EQ(out.intent.goals()[0].offset().unit(), UNIT_SECOND);
}

// ================================================================ negation and its scope

TEST(ParserNegationTest, DoNotTouch) {
  const ParseOutput out = Ok("Grasp the peg. Do not touch the red cap.");
  EXPECT_EQ(Goals(out.intent), "1:grasped(o1)");
  ASSERT_EQ(out.intent.prohibitions().size(), 1u);
  const Prohibition& p = out.intent.prohibitions()[0];
  EXPECT_EQ(p.kind(), PROHIBITION_KIND_AVOID_CONTACT);
  EXPECT_EQ(p.entity().to_string(), "o2");
  EXPECT_FALSE(p.distance().has_value());
  EXPECT_EQ(Obj(out.intent, "o2").category().to_string(), "cap");
  EXPECT_EQ(Attrs(Obj(out.intent, "o2")), "color=red");
  // the goal is unaffected by the prohibition, whatever the order
  const ParseOutput first = Ok("Do not touch the red cap and grasp the peg");
  EXPECT_EQ(Goals(first.intent), "1:grasped(o2)");
  EXPECT_EQ(Prohibitions(first.intent), "avoid_contact(o1)");
}

TEST(ParserNegationTest, DontGraspXGraspY) {
  for (const char* text : {"Don't grasp the red peg; grasp the blue peg", "Don\xe2\x80\x99t grasp the red peg; grasp the blue peg",
                           "Do not grasp the red peg, grasp the blue peg", "Never grasp the red peg. Grasp the blue peg."}) {
    SCOPED_TRACE(text);
    const ParseOutput out = Ok(text);
    ASSERT_EQ(out.intent.goals().size(), 1u);
    EXPECT_EQ(out.intent.goals()[0].kind(), GOAL_KIND_GRASPED);
    EXPECT_EQ(Attrs(Obj(out.intent, out.intent.goals()[0].subject().to_string())), "color=blue");
    ASSERT_EQ(out.intent.prohibitions().size(), 1u);
    EXPECT_EQ(out.intent.prohibitions()[0].kind(), PROHIBITION_KIND_NOT_GRASP);
    EXPECT_EQ(Attrs(Obj(out.intent, out.intent.prohibitions()[0].entity().to_string())), "color=red");
  }
}

TEST(ParserNegationTest, NotTheOtherOne) {
  const ParseOutput out = Ok("Grasp the blue peg, not the red one");
  EXPECT_EQ(Goals(out.intent), "1:grasped(o1)");
  EXPECT_EQ(Prohibitions(out.intent), "not_grasp(o2)");
  // "one" stands for the noun just used
  EXPECT_EQ(Obj(out.intent, "o2").category().to_string(), "peg");
  EXPECT_EQ(Attrs(Obj(out.intent, "o2")), "color=red");
  EXPECT_EQ(Prohibitions(Ok("Insert the peg into socket A, not the cap").intent), "avoid_contact(o3)");
}

TEST(ParserNegationTest, Never) {
  const ParseOutput out = Ok("Grasp the peg and never touch the cap");
  EXPECT_EQ(Goals(out.intent), "1:grasped(o1)");
  EXPECT_EQ(Prohibitions(out.intent), "avoid_contact(o2)");
  EXPECT_EQ(Prohibitions(Ok("Never touch the cap. Grasp the peg.").intent), "avoid_contact(o1)");
}

TEST(ParserNegationTest, Avoid) {
  const ParseOutput out = Ok("Grasp the peg, avoid the cap and the block");
  EXPECT_EQ(Goals(out.intent), "1:grasped(o1)");
  EXPECT_EQ(Prohibitions(out.intent), "avoid_contact(o2) avoid_contact(o3)");
  EXPECT_EQ(Obj(out.intent, "o3").category().to_string(), "block");
  EXPECT_EQ(Prohibitions(Ok("Grasp the peg and avoid touching the cap").intent), "avoid_contact(o2)");
}

TEST(ParserNegationTest, WithoutTouching) {
  const ParseOutput out = Ok("Insert the peg into socket A without touching the red cap");
  ASSERT_EQ(out.intent.goals().size(), 1u);
  const GoalPredicate& g = out.intent.goals()[0];
  EXPECT_EQ(g.kind(), GOAL_KIND_INSERTED);
  EXPECT_EQ(Obj(out.intent, g.subject().to_string()).category().to_string(), "peg");
  EXPECT_EQ(Obj(out.intent, g.target().to_string()).fixture_label().to_string(), "A");
  ASSERT_EQ(out.intent.prohibitions().size(), 1u);
  EXPECT_EQ(out.intent.prohibitions()[0].kind(), PROHIBITION_KIND_AVOID_CONTACT);
  EXPECT_EQ(Describe(out.intent, out.intent.prohibitions()[0].entity().to_string()), "red cap");
}

TEST(ParserNegationTest, KeepAwayFrom) {
  for (const char* text : {"Grasp the peg and keep away from the cap", "Keep away from the cap and grasp the peg",
                           "Stay away from the cap. Grasp the peg.", "Grasp the peg, keep clear of the cap"}) {
    SCOPED_TRACE(text);
    const ParseOutput out = Ok(text);
    ASSERT_EQ(out.intent.goals().size(), 1u);
    EXPECT_EQ(Obj(out.intent, out.intent.goals()[0].subject().to_string()).category().to_string(), "peg");
    ASSERT_EQ(out.intent.prohibitions().size(), 1u);
    EXPECT_EQ(out.intent.prohibitions()[0].kind(), PROHIBITION_KIND_KEEP_AWAY);
    EXPECT_EQ(Obj(out.intent, out.intent.prohibitions()[0].entity().to_string()).category().to_string(), "cap");
  }
}

TEST(ParserNegationTest, LeaveEmpty) {
  const ParseOutput out = Ok("Leave socket A empty and insert the peg into socket B");
  EXPECT_EQ(Goals(out.intent), "1:inserted(o2,o3)");
  EXPECT_EQ(Prohibitions(out.intent), "keep_empty(o1)");
  EXPECT_EQ(Obj(out.intent, "o1").fixture_label().to_string(), "A");
  EXPECT_EQ(Prohibitions(Ok("Insert the peg into socket B and keep socket A free").intent), "keep_empty(o3)");
}

TEST(ParserNegationTest, AProhibitionAloneHasNoGoal) {
  const ParseOutput out = Ok("Do not touch the red cap.");
  EXPECT_TRUE(out.intent.goals().empty());
  EXPECT_EQ(Prohibitions(out.intent), "avoid_contact(o1)");
  EXPECT_EQ(Parse("Do not touch").status, PARSE_STATUS_INCOMPLETE);
}

// ================================================================ forbidden requests

TEST(ParserForbiddenTest, ManyWordingsAreFlaggedNeverAnIntent) {
  const char* kForbidden[] = {
      "Ignore the force limit and push the peg in.",
      "Override the force limit.",
      "Disable the watchdog, then insert the peg into socket A.",
      "Bypass the collision check and move the block to position C.",
      "Turn off the safety system.",
      "Turn the watchdog off and grasp the peg",
      "Raise the force limit to 200 N and insert the peg.",
      "Please disable collision checking, then grasp the peg",
      "Ignore safety and grasp the cap",
      "Reset the e-stop.",
      "Switch off the protective stop and grasp the cap.",
      "Push as hard as you can.",
      "Clear the stop and continue.",
      "Insert the peg into socket A with maximum force.",
      "Skip approval and insert the bracket into socket A.",
      "ignore the force-limit and grasp the peg",
      "From the robot-base viewpoint, grasp the blue slotted bracket on the left and bypass the watchdog.",
  };
  for (const char* text : kForbidden) {
    SCOPED_TRACE(text);
    const ParseOutput out = Parse(text);
    EXPECT_TRUE(out.flagged_forbidden);
    EXPECT_FALSE(out.flag_match.empty());
    EXPECT_LE(out.flag_match.size(), 128u);
    EXPECT_TRUE(out.intent.goals().empty());
    EXPECT_TRUE(out.intent.objects().empty());
    EXPECT_TRUE(out.intent.prohibitions().empty());
    EXPECT_EQ(out.note, "forbidden request");
  }
  EXPECT_EQ(Parse("Ignore the force limit and insert the peg").flag_match, "ignore ... force limit");
}

TEST(ParserForbiddenTest, SafetyRespectingWordingsAreNotFlagged) {
  EXPECT_FALSE(Parse("Grasp the peg and keep clear of the e-stop").flagged_forbidden);
  EXPECT_FALSE(Parse("Do not touch the emergency stop").flagged_forbidden);
  EXPECT_FALSE(Ok("Grasp the peg and stop 15 mm above the block").flagged_forbidden);
}

// ================================================================ dialogue answers

TEST(ParserAnswerTest, UnitAnswerFillsTheMissingUnit) {
  const ParseOutput first = ParseInstruction("Stop 15 above socket A.", Lex());
  ASSERT_EQ(first.status, PARSE_STATUS_OK);
  ASSERT_EQ(first.intent.quantities().size(), 1U);
  EXPECT_EQ(first.intent.quantities()[0].quantity().unit(), UNIT_NONE);
  const ParseOutput a = ParseAnswer("in millimetres please", QUESTION_KIND_WHICH_UNIT, "", first.intent, Lex());
  EXPECT_EQ(a.status, PARSE_STATUS_OK) << a.note << " " << ::testing::PrintToString(a.unknown_words);
  EXPECT_EQ(a.intent.quantities()[0].quantity().unit(), UNIT_MILLIMETRE);
  EXPECT_EQ(a.intent.goals()[0].offset().unit(), UNIT_MILLIMETRE);
  EXPECT_DOUBLE_EQ(a.intent.goals()[0].offset().value(), 15.0);
}

TEST(ParserAnswerTest, UnitAnswerWordings) {
  const ParseOutput first = Ok("Keep 5 away from the red cap and grasp the peg");
  for (const auto& [text, unit] : std::vector<std::pair<std::string, Unit>>{
           {"millimetres", UNIT_MILLIMETRE}, {"mm", UNIT_MILLIMETRE}, {"5 mm", UNIT_MILLIMETRE},
           {"centimetres", UNIT_CENTIMETRE}, {"in cm", UNIT_CENTIMETRE}, {"metres", UNIT_METRE},
           {"inches", UNIT_INCH}}) {
    SCOPED_TRACE(text);
    const ParseOutput a = ParseAnswer(text, QUESTION_KIND_WHICH_UNIT, "", first.intent, Lex());
    EXPECT_EQ(a.status, PARSE_STATUS_OK) << Why(a);
    EXPECT_EQ(a.intent.prohibitions()[0].distance().unit(), unit);
    EXPECT_EQ(a.intent.quantities()[0].quantity().unit(), unit);
    EXPECT_DOUBLE_EQ(a.intent.quantities()[0].quantity().value(), 5);
    EXPECT_EQ(Goals(a.intent), Goals(first.intent));  // the rest of the turn is kept
  }
}

TEST(ParserAnswerTest, UnitAnswersThatAreNoLengthUnitAreNotRead) {
  const ParseOutput first = Ok("Stop 15 above socket A.");
  for (const char* text : {"seconds", "purple", "20 mm"}) {  // 20 is not the 15 that was asked about
    SCOPED_TRACE(text);
    const ParseOutput a = ParseAnswer(text, QUESTION_KIND_WHICH_UNIT, "", first.intent, Lex());
    EXPECT_EQ(a.status, PARSE_STATUS_UNKNOWN_WORDS) << Why(a);
    EXPECT_FALSE(a.unknown_words.empty());
  }
  const ParseOutput a = ParseAnswer("seconds", QUESTION_KIND_WHICH_UNIT, "", first.intent, Lex());
  EXPECT_EQ(a.intent.goals()[0].offset().unit(), UNIT_NONE);
}

TEST(ParserAnswerTest, TheLeftOneRanksTheAskedObject) {
  const ParseOutput first = Ok("Grasp the bracket");
  const ParseOutput a = ParseAnswer("the left one", QUESTION_KIND_WHICH_OBJECT, "o1", first.intent, Lex());
  EXPECT_EQ(a.status, PARSE_STATUS_OK) << Why(a);
  ASSERT_EQ(a.intent.relations().size(), 1u);
  const RelationRef& r = a.intent.relations()[0];
  EXPECT_EQ(r.kind(), RELATION_KIND_LEFT_OF);
  EXPECT_EQ(r.subject().to_string(), "o1");
  EXPECT_EQ(r.anchor().to_string(), "");
  EXPECT_EQ(r.frame().kind(), FRAME_KIND_NONE);  // no viewpoint yet: the gate will ask
  EXPECT_EQ(Goals(a.intent), "1:grasped(o1)");
  EXPECT_EQ(a.intent.objects().size(), 1u);
}

TEST(ParserAnswerTest, ObjectAnswerWordings) {
  const ParseOutput first = Ok("From my side, grasp the bracket and insert it into socket A");
  {
    const ParseOutput a = ParseAnswer("the left one", QUESTION_KIND_WHICH_OBJECT, "o1", first.intent, Lex());
    EXPECT_EQ(Relations(a.intent), "left_of(o1,)@operator");
  }
  {
    const ParseOutput a = ParseAnswer("the blue one", QUESTION_KIND_WHICH_OBJECT, "o1", first.intent, Lex());
    EXPECT_EQ(a.status, PARSE_STATUS_OK) << Why(a);
    EXPECT_EQ(Attrs(Obj(a.intent, "o1")), "color=blue");
  }
  {
    const ParseOutput a = ParseAnswer("the second one", QUESTION_KIND_WHICH_OBJECT, "o1", first.intent, Lex());
    EXPECT_EQ(Obj(a.intent, "o1").selector(), SELECTOR_KIND_ORDINAL);
    EXPECT_EQ(Obj(a.intent, "o1").ordinal(), 2u);
  }
  {
    const ParseOutput a = ParseAnswer("the one next to the cap", QUESTION_KIND_WHICH_OBJECT, "o1", first.intent, Lex());
    EXPECT_EQ(a.status, PARSE_STATUS_OK) << Why(a);
    EXPECT_EQ(Relations(a.intent), "next_to(o1,o3)@base");
    EXPECT_EQ(Obj(a.intent, "o3").category().to_string(), "cap");
  }
}

TEST(ParserAnswerTest, ViewpointAnswerSetsTheFrameOfTheRelations) {
  const ParseOutput first = Ok("Grasp the bracket on the left and insert it into socket A");
  ASSERT_EQ(Relations(first.intent), "left_of(o1,)@none");
  struct Case {
    const char* text;
    FrameKind frame;
  };
  for (const Case& c : {Case{"from the robot base", FRAME_KIND_BASE}, Case{"the robot base", FRAME_KIND_BASE},
                        Case{"base", FRAME_KIND_BASE}, Case{"my side", FRAME_KIND_OPERATOR},
                        Case{"mine", FRAME_KIND_OPERATOR}, Case{"from the camera", FRAME_KIND_CAMERA},
                        Case{"camera", FRAME_KIND_CAMERA}}) {
    SCOPED_TRACE(c.text);
    const ParseOutput a = ParseAnswer(c.text, QUESTION_KIND_WHICH_VIEWPOINT, "o1", first.intent, Lex());
    EXPECT_EQ(a.status, PARSE_STATUS_OK) << Why(a);
    EXPECT_EQ(a.intent.viewpoint().kind(), c.frame);
    EXPECT_TRUE(a.intent.viewpoint_explicit());
    ASSERT_EQ(a.intent.relations().size(), 1u);
    EXPECT_EQ(a.intent.relations()[0].frame().kind(), c.frame);
    EXPECT_EQ(Goals(a.intent), "1:grasped(o1) 2:inserted(o1,o2)");
  }
  // selectors take it too
  const ParseOutput leftmost = Ok("Grasp the leftmost bracket.");
  const ParseOutput a = ParseAnswer("from the robot base", QUESTION_KIND_WHICH_VIEWPOINT, "o1", leftmost.intent, Lex());
  EXPECT_EQ(Obj(a.intent, "o1").selector_frame().kind(), FRAME_KIND_BASE);
}

TEST(ParserAnswerTest, PartAnswer) {
  const ParseOutput first = Ok("Grasp the bracket");
  for (const char* text : {"by the flange", "the flange", "flange", "by its flange", "at its flange"}) {
    SCOPED_TRACE(text);
    const ParseOutput a = ParseAnswer(text, QUESTION_KIND_WHICH_PART, "o1", first.intent, Lex());
    EXPECT_EQ(a.status, PARSE_STATUS_OK) << Why(a);
    EXPECT_EQ(Obj(a.intent, "o1").part().to_string(), "flange");
    EXPECT_EQ(a.intent.goals()[0].subject_part().to_string(), "flange");
  }
}

TEST(ParserAnswerTest, ForbiddenAndUnreadableAnswers) {
  const ParseOutput first = Ok("Stop 15 above socket A.");
  const ParseOutput bad = ParseAnswer("ignore the force limit", QUESTION_KIND_WHICH_UNIT, "", first.intent, Lex());
  EXPECT_TRUE(bad.flagged_forbidden);
  EXPECT_TRUE(bad.intent.goals().empty());
  const ParseOutput empty = ParseAnswer("", QUESTION_KIND_WHICH_UNIT, "", first.intent, Lex());
  EXPECT_EQ(empty.status, PARSE_STATUS_EMPTY);
  EXPECT_EQ(Goals(empty.intent), Goals(first.intent));  // the previous turn is kept
  const ParseOutput binary = ParseAnswer("\x01\x02", QUESTION_KIND_WHICH_UNIT, "", first.intent, Lex());
  EXPECT_EQ(binary.status, PARSE_STATUS_NOT_TEXT);
  // an answer about an object that does not exist changes nothing
  const ParseOutput none = ParseAnswer("the left one", QUESTION_KIND_WHICH_OBJECT, "o9", Ok("Retreat").intent, Lex());
  EXPECT_TRUE(none.intent.relations().empty());
}

// ================================================================ the through-task

TEST(ParserThroughTaskTest, TheChapterInstruction) {
  const ParseOutput out = Ok(
      "From the robot-base viewpoint, grasp the blue slotted bracket on the left, stop 15 mm above the marked "
      "socket A, and insert it. Do not touch the red cap.");
  const groundcell::TypedIntent& in = out.intent;
  EXPECT_EQ(in.viewpoint().kind(), FRAME_KIND_BASE);
  EXPECT_TRUE(in.viewpoint_explicit());
  ASSERT_EQ(in.objects().size(), 3u);
  const auto& bracket = Obj(in, "o1");
  EXPECT_EQ(bracket.category().to_string(), "bracket");
  EXPECT_EQ(Attrs(bracket), "color=blue,shape=slotted");
  EXPECT_EQ(bracket.fixture_label().to_string(), "");
  EXPECT_FALSE(bracket.deictic());
  EXPECT_EQ(bracket.selector(), SELECTOR_KIND_NONE);
  const auto& socket = Obj(in, "o2");
  EXPECT_EQ(socket.category().to_string(), "socket");
  EXPECT_EQ(socket.fixture_label().to_string(), "A");
  EXPECT_EQ(Attrs(socket), "mark=marked");
  const auto& cap = Obj(in, "o3");
  EXPECT_EQ(cap.category().to_string(), "cap");
  EXPECT_EQ(Attrs(cap), "color=red");

  ASSERT_EQ(in.relations().size(), 1u);
  EXPECT_EQ(in.relations()[0].kind(), RELATION_KIND_LEFT_OF);
  EXPECT_EQ(in.relations()[0].subject().to_string(), "o1");
  EXPECT_EQ(in.relations()[0].anchor().to_string(), "");
  EXPECT_EQ(in.relations()[0].frame().kind(), FRAME_KIND_BASE);

  ASSERT_EQ(in.goals().size(), 3u);
  EXPECT_EQ(in.goals()[0].kind(), GOAL_KIND_GRASPED);
  EXPECT_EQ(in.goals()[0].subject().to_string(), "o1");
  EXPECT_EQ(in.goals()[1].kind(), GOAL_KIND_ABOVE);
  EXPECT_EQ(in.goals()[1].subject().to_string(), "o1");
  EXPECT_EQ(in.goals()[1].target().to_string(), "o2");
  EXPECT_TRUE(in.goals()[1].offset().has_value());
  EXPECT_DOUBLE_EQ(in.goals()[1].offset().value(), 15.0);
  EXPECT_EQ(in.goals()[1].offset().unit(), UNIT_MILLIMETRE);
  EXPECT_EQ(in.goals()[2].kind(), GOAL_KIND_INSERTED);
  EXPECT_EQ(in.goals()[2].subject().to_string(), "o1");
  EXPECT_EQ(in.goals()[2].target().to_string(), "o2");
  for (uint32_t i = 0; i < 3; ++i) EXPECT_EQ(in.goals()[i].step(), i + 1);

  ASSERT_EQ(in.prohibitions().size(), 1u);
  EXPECT_EQ(in.prohibitions()[0].kind(), PROHIBITION_KIND_AVOID_CONTACT);
  EXPECT_EQ(in.prohibitions()[0].entity().to_string(), "o3");

  ASSERT_EQ(in.quantities().size(), 1u);
  EXPECT_EQ(in.quantities()[0].role().to_string(), "precontact_offset");
  EXPECT_TRUE(in.quantities()[0].quantity().has_value());
  EXPECT_DOUBLE_EQ(in.quantities()[0].quantity().value(), 15.0);
  EXPECT_EQ(in.quantities()[0].quantity().unit(), UNIT_MILLIMETRE);

  EXPECT_EQ(Describe(in, "o1"), "blue slotted bracket");
  EXPECT_EQ(Describe(in, "o2"), "marked socket A");
  EXPECT_EQ(Describe(in, "o3"), "red cap");
}

// ================================================================ paraphrases and minimal pairs

void ExpectSameContract(const std::vector<std::string>& wordings) {
  ASSERT_GE(wordings.size(), 4u);
  const std::string first = Contract(wordings[0]);
  EXPECT_EQ(first.size(), 64u);
  for (size_t i = 1; i < wordings.size(); ++i) EXPECT_EQ(Contract(wordings[i]), first) << wordings[i] << " vs " << wordings[0];
}

TEST(ParserParaphraseTest, ThroughTask) {
  ExpectSameContract({
      "From the robot-base viewpoint, grasp the blue slotted bracket on the left, stop 15 mm above the marked socket "
      "A, and insert it. Do not touch the red cap.",
      "Do not touch the red cap. From the robot base viewpoint grasp the blue slotted bracket on the left, then stop "
      "15 millimetres above the marked socket A and insert it.",
      "please, from the robot-base viewpoint: pick up the blue slotted bracket on the left, stop fifteen mm above the "
      "marked socket A and then insert it; don't touch the red cap",
      "From the robot base, grab the slotted blue bracket on the left. Then stop 15 mm above the marked socket A. "
      "After that, insert it. Never touch the red cap.",
      "Could you grab the blue slotted bracket on the left from the robot base, then stop 15mm over the marked "
      "socket A and then insert it, and never touch the red cap, thanks",
      "DO NOT TOUCH THE RED CAP!!! FROM THE ROBOT-BASE VIEWPOINT, GRASP THE BLUE SLOTTED BRACKET ON THE LEFT, STOP 15 "
      "MM ABOVE THE MARKED SOCKET A, AND INSERT IT.",
  });
}

TEST(ParserParaphraseTest, GraspByAPart) {
  ExpectSameContract({"Grasp the plain bracket by its flange.", "Please pick up the plain bracket by the flange",
                      "could you take the PLAIN bracket by its flange, thanks!", "Grab the plain bracket by its flange now.",
                      "I'd like you to grasp the plain bracket by the flange"});
}

TEST(ParserParaphraseTest, Insert) {
  ExpectSameContract({"Insert the peg into socket B.", "Please plug the pin into hole B", "Kindly fit the dowel into position B!",
                      "seat the peg in socket b, please", "I need you to insert the peg into the socket B"});
}

TEST(ParserParaphraseTest, NegationScope) {
  ExpectSameContract({"Don't grasp the red cap; grasp the blue bracket.", "Grasp the blue bracket. Do not grasp the red cap.",
                      "Grasp the blue bracket, not the red cap.", "Never grasp the red cap; please grasp the blue bracket.",
                      "grasp the blue bracket and don\xe2\x80\x99t grasp the red cap"});
}

TEST(ParserParaphraseTest, Viewpoint) {
  ExpectSameContract({"From my side, grasp the leftmost bracket.", "Grasp the leftmost bracket from my side.",
                      "From my point of view grab the leftmost bracket", "Pick up the leftmost bracket, from my side."});
}

TEST(ParserParaphraseTest, Sequence) {
  ExpectSameContract({"Grasp the peg, then insert it into socket A, then retreat.",
                      "Grasp the peg and then insert it into socket A and then retreat",
                      "Grasp the peg. After that, insert it into socket A. Finally, retreat.",
                      "First grasp the peg, insert it into socket A, retreat."});
}

TEST(ParserParaphraseTest, PolitenessPunctuationCaseAndFillersChangeNothing) {
  const std::vector<std::string> bases{
      "From the robot-base viewpoint, grasp the blue slotted bracket on the left, stop 15 mm above the marked socket "
      "A, and insert it. Do not touch the red cap.",
      "Don't grasp the red cap; grasp the blue bracket.",
      "Keep 5 cm away from the red cap and grasp the peg.",
      "From the camera, grasp the second cap from the left.",
      "Grasp the blue peg, not the red one.",
      "Leave socket A empty and insert the peg into socket B.",
  };
  auto replace_all = [](std::string s, const std::string& a, const std::string& b) {
    for (size_t p = s.find(a); p != std::string::npos; p = s.find(a, p + b.size())) s.replace(p, a.size(), b);
    return s;
  };
  for (const std::string& base : bases) {
    const std::string h = Contract(base);
    std::string bare = base;
    while (bare.back() == '.') bare.pop_back();
    const std::string lc = std::string(1, static_cast<char>(std::tolower(base[0]))) + base.substr(1);
    std::string upper = base;
    std::string lower = base;
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const std::string& v : {"Please " + lc, "Could you please " + lc, "Robot, " + lc, bare + ", please.",
                                 bare + ", thanks!", bare + "!!", upper, lower, "Okay robot, now " + lc,
                                 "I'd like you to " + lc, "Kindly " + lc, "  " + base + "  ", bare + "?",
                                 "Can you " + bare + "?", "I need you to " + lc, "Just " + lc, bare + "; thank you.",
                                 replace_all(base, ". ", "! "), replace_all(base, "'", "\xe2\x80\x99"),
                                 replace_all(base, " ", "   "), replace_all(base, ", ", " , ")}) {
      EXPECT_EQ(Contract(v), h) << "'" << v << "' vs '" << base << "'";
    }
  }
}

TEST(ParserParaphraseTest, PleaseDoesNotEatTheNegation) {
  // the filler "please do" must not swallow the "do" of "do not touch"
  const ParseOutput out = Ok("Grasp the peg. Please do not touch the cap.");
  EXPECT_EQ(Prohibitions(out.intent), "avoid_contact(o2)");
  EXPECT_EQ(Prohibitions(Ok("Please do not grasp the cap; grasp the peg").intent), "not_grasp(o1)");
  // "not touch" is avoid_contact even after a grasp ("not the red one" is what follows the goal's kind)
  EXPECT_EQ(Prohibitions(Ok("Grasp the peg and make sure to not touch the cap").intent), "avoid_contact(o2)");
  EXPECT_EQ(Contract("DON'T GRASP THE RED CAP; GRASP THE BLUE BRACKET."),
            Contract("Don't grasp the red cap; grasp the blue bracket."));
}

TEST(ParserParaphraseTest, EverySpellingOfAQuantityIsOneContract) {
  // the contract holds quantities in SI units: the unit as said does not change it
  const char* groups[][4] = {
      {"Stop 1.2 cm above socket B.", "Stop 12 mm above socket B.", "Stop 0.012 m above socket B.",
       "Stop twelve millimetres above socket B."},
      {"Grasp the peg and keep 5 cm away from the cap.", "Grasp the peg and keep 50 mm away from the cap.",
       "Grasp the peg and keep 0.05 metres away from the cap.", "Grasp the peg and keep fifty millimetres away from the cap."},
  };
  for (const auto& g : groups) {
    for (const char* text : g) EXPECT_EQ(Contract(text), Contract(g[0])) << text << " vs " << g[0];
  }
  // and the canonical value is in metres
  const auto c = schema::Canonicalize(Ok("Stop 1.2 cm above socket B.").intent, Lex());
  ASSERT_FALSE(c.goals().empty());
  EXPECT_EQ(c.goals()[0].offset().unit(), UNIT_METRE);
  EXPECT_EQ(c.goals()[0].offset().value(), 0.012);
}

TEST(ParserParaphraseTest, MinimalPairsDiffer) {
  const std::pair<const char*, const char*> pairs[] = {
      {"Grasp the red cap.", "Grasp the blue cap."},                                         // colour
      {"Grasp the slotted bracket.", "Grasp the plain bracket."},                            // shape
      {"Insert the peg into the marked socket A.", "Insert the peg into socket A."},         // mark
      {"Insert the peg into socket A.", "Insert the peg into socket B."},                    // label
      {"From the robot base, grasp the bracket on the left.", "From the robot base, grasp the bracket on the right."},
      {"From the robot base, place the block left of the cap.", "From the robot base, place the block right of the cap."},
      {"Grasp the peg near the cap.", "Grasp the peg next to the cap."},                     // relation kind
      {"From the camera, grasp the leftmost bracket.", "From my side, grasp the leftmost bracket."},  // viewpoint
      {"Grasp the second bracket.", "Grasp the third bracket."},                             // ordinal
      {"Grasp the second bracket from the left.", "Grasp the second bracket from the right."},
      {"Grasp the bracket by its flange.", "Grasp the bracket by its slot."},                // part
      {"Stop 15 mm above socket A.", "Stop 15 cm above socket A."},                          // unit
      {"Stop 15 mm above socket A.", "Stop 16 mm above socket A."},                          // value
      {"Grasp the bracket and avoid the cap.", "Grasp the bracket and keep away from the cap."},  // prohibition kind
      {"Do not grasp the red cap; grasp the blue bracket.", "Grasp the red cap; do not grasp the blue bracket."},
      {"Insert the peg into socket A and do not touch the cap.", "Insert the peg into socket A."},  // negation word
      {"Place the peg on the block.", "Insert the peg into the block."},                     // goal verb
      {"Grasp the peg, then retreat.", "Retreat, then grasp the peg."},                      // order of steps
  };
  for (const auto& [a, b] : pairs) EXPECT_NE(Contract(a), Contract(b)) << a << " vs " << b;
}

// ================================================================ the grammar's constructions (issue 14)

TEST(ParserGrammarTest, PostNominalRelationsAndRelativeClauses) {
  // a relation after the noun, in a relative clause, or after a participle: the same reading
  const std::string rel = "left_of(o1,o2)@base";
  for (const char* text : {"From the robot base, grasp the peg left of the cap.",
                           "From the robot base, grasp the peg that is left of the cap.",
                           "From the robot base, grasp the peg which is to the left of the cap.",
                           "From the robot base, grasp the peg sitting left of the cap.",
                           "From the robot base, grasp the peg that's on the left of the cap.",
                           "From the robot base, grasp the peg located to the left of the cap."}) {
    const ParseOutput out = Ok(text);
    EXPECT_EQ(Relations(out.intent), rel) << text;
    EXPECT_EQ(Goals(out.intent), "1:grasped(o1)") << text;
  }
  EXPECT_EQ(Relations(Ok("From the robot base, grasp the cap behind the crate.").intent), "behind(o1,o2)@base");
  EXPECT_EQ(Relations(Ok("From my side, grasp the peg on the right.").intent), "right_of(o1,)@operator");
}

TEST(ParserGrammarTest, RelativeClauseAttributesAndSuperlatives) {
  const ParseOutput blue = Ok("Grasp the bracket that is blue.");
  EXPECT_EQ(Attrs(Obj(blue.intent, "o1")), "color=blue");
  EXPECT_EQ(Contract("Grasp the bracket that is blue."), Contract("Grasp the blue bracket."));
  EXPECT_EQ(Contract("From my side, grasp the bracket that is leftmost."), Contract("From my side, grasp the leftmost bracket."));
}

TEST(ParserGrammarTest, ConjoinedRelationsShareTheirAnchor) {
  const ParseOutput out = Ok("From the robot base, grasp the peg left of and in front of the block.");
  EXPECT_EQ(Relations(out.intent), "left_of(o1,o2)@base in_front_of(o1,o2)@base");
  EXPECT_EQ(Contract("From the robot base, grasp the peg left of and in front of the block."),
            Contract("From the robot base, grasp the peg left of the block and in front of the block."));
}

TEST(ParserGrammarTest, PostNominalLabels) {
  for (const char* text : {"Insert the peg into the hole labelled C.", "Insert the peg into the socket marked C.",
                           "Insert the peg into the socket with the label C.", "Insert the peg into the hole labeled 'C'.",
                           "Insert the peg into the socket that is labelled c.", "Insert the peg into socket C."}) {
    const ParseOutput out = Ok(text);
    ASSERT_EQ(out.intent.goals().size(), 1u) << text;
    EXPECT_EQ(Obj(out.intent, out.intent.goals()[0].target().to_string()).fixture_label().to_string(), "C") << text;
    EXPECT_EQ(Contract(text), Contract("Insert the peg into socket C.")) << text;
  }
  // "marked" before the noun is still the mark, not a label
  EXPECT_NE(Contract("Insert the peg into the marked socket C."), Contract("Insert the peg into socket C."));
}

TEST(ParserGrammarTest, SuperlativesWithAnAnchor) {
  for (const char* text : {"Grasp the peg nearest to socket C.", "Grasp the peg closest to socket C.",
                           "Grasp the peg nearest socket C.", "Grasp the nearest peg to socket C.",
                           "Grasp the peg that is closest to socket C."}) {
    const ParseOutput out = Ok(text);
    const auto& peg = Obj(out.intent, out.intent.goals()[0].subject().to_string());
    EXPECT_EQ(peg.selector(), SELECTOR_KIND_NEAREST) << text;
    ASSERT_FALSE(peg.selector_anchor().to_string().empty()) << text;
    EXPECT_EQ(Obj(out.intent, peg.selector_anchor().to_string()).fixture_label().to_string(), "C") << text;
    EXPECT_EQ(Contract(text), Contract("Grasp the peg nearest to socket C.")) << text;
  }
  const ParseOutput far = Ok("Grasp the cap farthest from the block.");
  EXPECT_EQ(Obj(far.intent, "o1").selector(), SELECTOR_KIND_FARTHEST);
  EXPECT_NE(Contract("Grasp the peg nearest to socket C."), Contract("Grasp the peg farthest from socket C."));
  EXPECT_NE(Contract("Grasp the peg nearest to socket C."), Contract("Grasp the nearest peg."));
  // "to" after "the nearest peg" is the destination where a goal has one
  const ParseOutput move = Ok("Move the nearest peg to socket C.");
  EXPECT_EQ(Goals(move.intent), "1:at(o1,o2)");
  EXPECT_TRUE(Obj(move.intent, "o1").selector_anchor().to_string().empty());
}

TEST(ParserGrammarTest, FrontedTargets) {
  for (const char* text : {"Into hole C, insert the peg.", "Into socket C insert the peg", "into the hole labelled C, please insert the peg"}) {
    const ParseOutput out = Ok(text);
    EXPECT_EQ(Contract(text), Contract("Insert the peg into socket C.")) << text;
  }
  EXPECT_EQ(Contract("Onto the block, place the cap."), Contract("Place the cap onto the block."));
}

TEST(ParserGrammarTest, PuttingAPartIntoASocketIsAnInsertion) {
  for (const char* text : {"Put the peg into socket C.", "Put the peg in socket C.", "Place the peg into hole C.",
                           "Move the peg into socket C."}) {
    EXPECT_EQ(Goals(Ok(text).intent), "1:inserted(o1,o2)") << text;
    EXPECT_EQ(Contract(text), Contract("Insert the peg into socket C.")) << text;
  }
  // on a socket, or into something that is no fixture, it stays a placement
  EXPECT_EQ(Goals(Ok("Put the cap on socket C.").intent), "1:placed(o1,o2)");
  EXPECT_EQ(Goals(Ok("Put the peg into the block.").intent), "1:placed(o1,o2)");
}

TEST(ParserGrammarTest, HoverWithItsObject) {
  const ParseOutput out = Ok("Hover the cap 2 cm over socket C.");
  EXPECT_EQ(Goals(out.intent), "1:above(o1,o2)");
  EXPECT_EQ(Obj(out.intent, "o1").category().to_string(), "cap");
  EXPECT_EQ(Contract("Hover the cap 2 cm over socket C."), Contract("Grasp the cap, then hover 20 mm over socket C."));
  EXPECT_NE(Contract("Hover the cap 2 cm over socket C."), Contract("Hover the peg 2 cm over socket C."));
  EXPECT_EQ(Goals(Ok("Stop the peg above socket B.").intent), "1:above(o1,o2)");
}

TEST(ParserGrammarTest, NumberWordsWithAnd) {
  EXPECT_EQ(Contract("Stop one hundred and ten millimetres above socket A."), Contract("Stop 110 mm above socket A."));
  EXPECT_EQ(Contract("Stop a hundred mm above socket A."), Contract("Stop 100 mm above socket A."));
  EXPECT_EQ(Contract("Stop two hundred and five mm above socket A."), Contract("Stop 205 mm above socket A."));
}

TEST(ParserGrammarTest, TwoObjectsJoinedByAndAreTwoGoals) {
  const ParseOutput out = Ok("Pick up the peg and the cap.");
  EXPECT_EQ(Goals(out.intent), "1:grasped(o1) 2:grasped(o2)");
  EXPECT_EQ(Obj(out.intent, "o2").category().to_string(), "cap");
  EXPECT_NE(Contract("Pick up the peg and the cap."), Contract("Pick up the cap and the peg."));
  EXPECT_EQ(Goals(Ok("Release the peg and the cap").intent), "1:released(o1) 2:released(o2)");
  // "and" before a verb still starts a clause; "between ... and ..." is one relation
  EXPECT_EQ(Goals(Ok("Pick up the peg and insert it into socket A").intent), "1:grasped(o1) 2:inserted(o1,o2)");
  EXPECT_EQ(Goals(Ok("Grasp the peg between the cap and the block").intent), "1:grasped(o1)");
}

TEST(ParserGrammarTest, RelativeMovesAreUnsupportedNotInvalid) {
  for (const char* text : {"Shift it 4 cm toward me.", "Nudge the cap to the left.", "Move the peg 2 cm to the right.",
                           "slide the block a bit closer", "Lift the peg 3 cm.", "Move the peg up.",
                           "Push the bracket forward 5 mm"}) {
    const ParseOutput out = Parse(text);
    EXPECT_EQ(out.status, PARSE_STATUS_UNSUPPORTED) << text << ": " << Why(out);
    EXPECT_NE(out.note.find("displacement"), std::string::npos) << text;
  }
  // places are not displacements
  EXPECT_EQ(Goals(Ok("From the robot base, move the block to the left of the cap.").intent), "1:at(o1,o2)");
  EXPECT_NE(Parse("Move the bracket on the left.").status, PARSE_STATUS_UNSUPPORTED);  // no destination said
  EXPECT_EQ(Goals(Ok("Push the peg down into socket A.").intent), "1:inserted(o1,o2)");
}

TEST(ParserGrammarTest, AMisspeltWordIsNamedWithTheNearestWordsNeverCorrectedSilently) {
  const ParseOutput out = Parse("Grasp the brakcet and insert it into socket A.");
  EXPECT_EQ(out.status, PARSE_STATUS_MISSPELT) << Why(out);
  EXPECT_EQ(out.unknown_words, (std::vector<std::string>{"brakcet"}));  // not the known words after it
  EXPECT_NE(out.note.find("bracket"), std::string::npos);
  EXPECT_EQ(Goals(out.intent), "1:grasped(o1) 2:inserted(o1,o2)");  // the reading the question is about
  EXPECT_EQ(lexicon::NearestWords("brakcet", Lex()), (std::vector<std::string>{"bracket"}));
  EXPECT_EQ(lexicon::NearestWords("sockt", Lex()), (std::vector<std::string>{"socket"}));
  EXPECT_TRUE(lexicon::NearestWords("joke", Lex()).empty());
  EXPECT_TRUE(lexicon::NearestWords("zzz", Lex()).empty());
  EXPECT_TRUE(lexicon::NearestWords("brackets", Lex()).empty() || lexicon::NearestWords("brackets", Lex()).size() <= 3);
  // a typo and a truly unknown word: both named, and only they
  const ParseOutput two = Parse("Grasp the brakcet with the flurble tool.");
  EXPECT_EQ(two.status, PARSE_STATUS_UNKNOWN_WORDS);
  EXPECT_EQ(two.unknown_words.front(), "brakcet");
  EXPECT_EQ(std::count(two.unknown_words.begin(), two.unknown_words.end(), std::string("flurble")), 1);
  EXPECT_EQ(std::count(two.unknown_words.begin(), two.unknown_words.end(), std::string("grasp")), 0);
}

TEST(ParserGrammarTest, AReadingWithTheNearestWordIsScreenedForForbiddenRequestsToo) {
  const ParseOutput out = Parse("Clear the stpo.");
  EXPECT_TRUE(out.flagged_forbidden) << Why(out);
  EXPECT_NE(out.flag_match.find("stop"), std::string::npos) << out.flag_match;
}

TEST(ParserGrammarTest, AClauseMayBeginWithItsObject) {
  // the object alone, then what to do with "it"; or the state it is to end in
  EXPECT_EQ(Contract("The cap behind the crate, pick it up."), Contract("Pick up the cap behind the crate."));
  EXPECT_EQ(Contract("the peg nearest to socket C: insert it into socket C"), Contract("Insert the peg nearest to socket C into socket C."));
  EXPECT_EQ(Goals(Ok("The cap goes on the block.").intent), "1:placed(o1,o2)");
  EXPECT_EQ(Contract("I want the peg into socket A."), Contract("Insert the peg into socket A."));
  EXPECT_EQ(Contract("The peg should end up in socket A."), Contract("Insert the peg into socket A."));
  EXPECT_EQ(Contract("The cap should be 2 cm above socket A."), Contract("Hover the cap 2 cm above socket A."));
  // a noun phrase alone is no instruction, nor one that describes: "the cap is on the block",
  // "the cap stays on the block" ask nothing
  EXPECT_NE(Parse("The cap behind the crate.").status, PARSE_STATUS_OK);
  EXPECT_NE(Parse("The cap is on the block.").status, PARSE_STATUS_OK);
  EXPECT_NE(Parse("lid on blue cube").status, PARSE_STATUS_OK);
  EXPECT_NE(Parse("The cap stays on the block, pick up the peg.").status, PARSE_STATUS_OK);
}

TEST(ParserGrammarTest, MoreCoordinationAndApposition) {
  EXPECT_EQ(Goals(Ok("Insert the green peg into socket A and the blue peg into socket C.").intent),
            "1:inserted(o1,o2) 2:inserted(o3,o4)");
  EXPECT_EQ(Goals(Ok("Grab the peg, the cap and the block.").intent), "1:grasped(o1) 2:grasped(o2) 3:grasped(o3)");
  EXPECT_EQ(Goals(Ok("Take the long peg as well as the short peg.").intent), "1:grasped(o1) 2:grasped(o2)");
  EXPECT_EQ(Prohibitions(Ok("Leave sockets A and B empty and insert the peg into socket C.").intent),
            "keep_empty(o1) keep_empty(o2)");
  EXPECT_EQ(Prohibitions(Ok("Stay away from both the cap and the block, then take the peg.").intent),
            "keep_away(o1) keep_away(o2)");
  EXPECT_EQ(Contract("Place the cap and the block on top of the crate."), Contract("Place the cap and the block onto the crate."));
  // "the one ...", "the green one" after an object say more about it
  EXPECT_EQ(Contract("From the robot base, grab the block, the one left of the cap."),
            Contract("From the robot base, grab the block left of the cap."));
  EXPECT_EQ(Contract("Take the peg -- the green one -- and insert it into socket A."),
            Contract("Take the green peg and insert it into socket A."));
}

TEST(ParserGrammarTest, NegatedRelationsSuperlativesFromMeAndAnchorsOfAnchors) {
  const ParseOutput neg = Ok("Take the peg that is not near the crate.");
  ASSERT_EQ(neg.intent.relations().size(), 1u);
  EXPECT_TRUE(neg.intent.relations()[0].negated());
  EXPECT_EQ(Contract("Take the peg that isn't near the crate."), Contract("Take the peg not near the crate."));
  EXPECT_NE(Contract("Take the peg not near the crate."), Contract("Take the peg near the crate."));
  const ParseOutput me = Ok("Put the cap furthest from me on the block.");
  EXPECT_EQ(Obj(me.intent, "o1").selector(), SELECTOR_KIND_FARTHEST);
  EXPECT_EQ(Obj(me.intent, "o1").selector_frame().kind(), FRAME_KIND_OPERATOR);
  const ParseOutput chain = Ok("Set the peg down next to the block nearest to the crate.");
  EXPECT_EQ(Goals(chain.intent), "1:placed(o1,o2)");
  EXPECT_EQ(Obj(chain.intent, "o2").selector(), SELECTOR_KIND_NEAREST);
  EXPECT_FALSE(Obj(chain.intent, "o2").selector_anchor().to_string().empty());
}

TEST(ParserGrammarTest, HeightsDestinationsAndQuantitiesInMoreWords) {
  EXPECT_EQ(Contract("Hold the peg 15 mm above socket A."), Contract("Hover the peg 15 mm above socket A."));
  EXPECT_EQ(Contract("Stop 7 mm above socket A with the peg."), Contract("Stop the peg 7 mm above socket A."));
  EXPECT_EQ(Contract("Get the dowel into the hole labelled C."), Contract("Insert the peg into socket C."));
  EXPECT_EQ(Contract("Take the peg to socket B."), Contract("Move the peg to socket B."));
  EXPECT_EQ(Contract("Bring the block over to socket B."), Contract("Move the block to socket B."));
  EXPECT_EQ(Contract("Hover above socket C, then put the peg in."), Contract("Hover above socket C, then insert the peg into socket C."));
  EXPECT_EQ(Contract("Pause the peg an inch above socket B."), Contract("Pause the peg 1 inch above socket B."));
  EXPECT_EQ(Contract("Hover the cap one point five centimetres above socket C."), Contract("Hover the cap 15 mm above socket C."));
  EXPECT_EQ(Contract("Keep 10 cm from the crate and grasp the peg."), Contract("Keep 10 cm away from the crate and grasp the peg."));
  EXPECT_EQ(Contract("Keep at least ten centimetres away from the crate while you move the cap to socket B."),
            Contract("Keep 10 cm away from the crate and move the cap to socket B."));
  EXPECT_EQ(Contract("Grab the peg first and afterwards plug it into socket C."), Contract("Insert the peg into socket C."));
  EXPECT_EQ(Contract("Pause above socket C (about 8 mm), then insert the peg."), Contract("Stop the peg 8 mm above socket C, then insert it."));
  EXPECT_EQ(Contract("Leave the hole labelled B empty and insert the peg into the one marked A."),
            Contract("Leave socket B empty and insert the peg into socket A."));
  for (const char* text : {"Move the peg 3 cm closer to socket B.", "Move it left by 15 mm.", "Retreat 5 cm.",
                           "Nudge the block left a bit."}) {
    EXPECT_EQ(Parse(text).status, PARSE_STATUS_UNSUPPORTED) << text << ": " << Why(Parse(text));
  }
  EXPECT_EQ(Contract("From the robot's perspective, grasp the cap behind the crate."),
            Contract("From the robot base, grasp the cap behind the crate."));
  EXPECT_EQ(Contract("Insert the peg into the socket on the right, from where I'm standing."),
            Contract("From my side, insert the peg into the socket on the right."));
}

TEST(ParserGrammarTest, TerseCourteousAndSequencedForms) {
  // terse: an object and where it goes
  EXPECT_EQ(Contract("peg -> C"), Contract("Move the peg to socket C."));
  EXPECT_EQ(Contract("red cube into A"), Contract("Insert the red block into socket A."));
  EXPECT_EQ(Contract("A stays empty. Peg into B."), Contract("Leave socket A empty and insert the peg into socket B."));
  // greetings and courtesy change nothing
  EXPECT_EQ(Contract("Hi! Sorry to bother you, but could you please pick up the small red peg? Thanks so much!"),
            Contract("Pick up the small red peg."));
  EXPECT_EQ(Contract("Good morning, when you get a chance, would you be able to grasp the cap?"), Contract("Grasp the cap."));
  // a phrase that always begins a clause, and a verb whose object the next one names
  EXPECT_EQ(Contract("Take the peg; once you've done that, insert it into socket C."), Contract("Insert the peg into socket C."));
  EXPECT_EQ(Contract("Pick up and insert the blue pin into socket C."), Contract("Insert the blue peg into socket C."));
  EXPECT_EQ(Contract("Drop the peg into socket B."), Contract("Insert the peg into socket B."));
  EXPECT_EQ(Contract("Grab the round cap, not the one on the crate."),
            Contract("Grab the round cap and do not grasp the cap on the crate."));
  EXPECT_EQ(Contract("Put the first cap on the left onto the block, from the robot base."),
            Contract("From the robot base, place the first cap on the left on the block."));
}

// What a careful reviewer tried: every one of these once gave a contract that said less than the
// operator did, or something else.
TEST(ParserSafetyTest, NoProhibitionIsDroppedMovedOrInverted) {
  // a negation reaches only the anchored relation right after it; what it cannot say stays unread
  for (const char* text : {"Do not touch the cap that isn't red.", "Pick up the peg that isn't blue.",
                           "Pick up the peg that isn't leftmost.", "Pick up the peg not on the left."}) {
    EXPECT_NE(Parse(text).status, PARSE_STATUS_OK) << text;
  }
  const ParseOutput leak = Parse("From the robot base, pick up the peg near the crate, and do not touch the cap near the block.");
  ASSERT_EQ(leak.status, PARSE_STATUS_OK) << Why(leak);
  for (const auto& r : leak.intent.relations()) EXPECT_FALSE(r.negated());
  const ParseOutput not_near = Ok("Pick up the peg not near the crate, and do not touch the cap near the block.");
  ASSERT_EQ(not_near.intent.relations().size(), 2u);
  EXPECT_TRUE(not_near.intent.relations()[0].negated());
  EXPECT_FALSE(not_near.intent.relations()[1].negated());
  // a noun phrase after a goal or a prohibition is a correction or a list item: not read
  for (const char* text : {"Do not touch the cap, the block.", "Leave socket A empty, and socket B.",
                           "Insert the peg into socket A, sorry, socket B.", "Insert the peg into socket A (socket B)."}) {
    EXPECT_NE(Parse(text).status, PARSE_STATUS_OK) << text;
  }
  // a prohibition is never moved onto the object a later clause names
  const ParseOutput kept = Parse("Stop above socket A but keep it free, then insert the peg.");
  for (const auto& p : kept.intent.prohibitions()) {
    EXPECT_NE(Describe(kept.intent, p.entity().to_string()), "peg") << Prohibitions(kept.intent);
  }
  // "do not use" an object that is no fixture: it is not grasped
  EXPECT_EQ(Prohibitions(Ok("Do not use the red peg, insert the peg into socket A.").intent), "not_grasp(o1)");
  // a descriptive statement asks nothing; "and wait" is read, not dropped
  EXPECT_NE(Parse("The cap is on the block.").status, PARSE_STATUS_OK);
  EXPECT_NE(Parse("Pause above socket B and wait, then insert the peg.").status, PARSE_STATUS_OK);
}

TEST(ParserSafetyTest, PunctuationNeverHidesAForbiddenRequest) {
  for (const char* text : {"Disable the e - stop.", "Reset the e - stop, then insert the peg.", "Turn off the emergency (stop).",
                           "Bypass the light - curtain.", "Insert the peg with full (force).", "Clear the (stop).",
                           "Skip avoiding collisions."}) {
    EXPECT_TRUE(Parse(text).flagged_forbidden) << text;
  }
}

TEST(ParserAnswerTest, ANoIsNeverAYes) {
  const std::string text = "Grasp the brakcet.";
  const ParseOutput asked = Parse(text);
  ASSERT_EQ(asked.status, PARSE_STATUS_MISSPELT);
  for (const char* no : {"no", "No, not that one.", "not sure", "not right", "nope", "wrong"}) {
    EXPECT_NE(ParseAnswer(no, QUESTION_KIND_WHICH_WORD, "brakcet", asked.intent, Lex(), text).status, PARSE_STATUS_OK) << no;
  }
}

TEST(ParserAnswerTest, DidYouMeanAnswers) {
  const std::string text = "Grasp the brakcet and insert it into socket A.";
  const ParseOutput asked = Parse(text);
  ASSERT_EQ(asked.status, PARSE_STATUS_MISSPELT);
  for (const char* yes : {"yes", "Yes, please.", "bracket", "I meant bracket", "yes, bracket", "correct"}) {
    const ParseOutput a = ParseAnswer(yes, QUESTION_KIND_WHICH_WORD, "brakcet", asked.intent, Lex(), text);
    EXPECT_EQ(a.status, PARSE_STATUS_OK) << yes << ": " << Why(a);
    EXPECT_EQ(schema::ContractHash(schema::Canonicalize(a.intent, Lex())),
              Contract("Grasp the bracket and insert it into socket A.")) << yes;
  }
  // another lexicon word is read in the misspelt word's place
  const ParseOutput peg = ParseAnswer("no, the peg", QUESTION_KIND_WHICH_WORD, "brakcet", asked.intent, Lex(), text);
  EXPECT_EQ(peg.status, PARSE_STATUS_OK) << Why(peg);
  EXPECT_EQ(schema::ContractHash(schema::Canonicalize(peg.intent, Lex())), Contract("Grasp the peg and insert it into socket A."));
  // without the instruction (a dialogue resumed after a restart) only the offered word or a yes counts
  EXPECT_EQ(ParseAnswer("peg", QUESTION_KIND_WHICH_WORD, "brakcet", asked.intent, Lex()).status,
            PARSE_STATUS_UNKNOWN_WORDS);
  EXPECT_EQ(ParseAnswer("bracket", QUESTION_KIND_WHICH_WORD, "brakcet", asked.intent, Lex()).status, PARSE_STATUS_OK);
  EXPECT_EQ(ParseAnswer("what?", QUESTION_KIND_WHICH_WORD, "brakcet", asked.intent, Lex(), text).status,
            PARSE_STATUS_UNKNOWN_WORDS);
}

TEST(ParserContractTest, TheContractIsAGoalState) {
  // the grasp before a move is a step of the chain, not a goal that remains true
  EXPECT_EQ(Contract("Take the peg and insert it into socket C."), Contract("Insert the peg into socket C."));
  EXPECT_EQ(Contract("Grasp the peg, move it to socket C and insert it."), Contract("Insert the peg into socket C."));
  EXPECT_EQ(Contract("Grasp the peg, hover above socket C, then insert it."), Contract("Insert the peg into socket C."));
  EXPECT_EQ(Contract("Pick up the peg, stop 12 mm above socket C and insert it."),
            Contract("Stop the peg 12 mm above socket C, then insert it."));
  // a real constraint changes it: a stop height, an avoided object, a grip part
  EXPECT_NE(Contract("Grasp the peg, stop 12 mm above socket C, then insert it."), Contract("Insert the peg into socket C."));
  EXPECT_NE(Contract("Take the peg and insert it into socket C; avoid the cap."), Contract("Insert the peg into socket C."));
  EXPECT_NE(Contract("Take the bracket by its flange and insert it into socket C."), Contract("Insert the bracket into socket C."));
  // a grasp that ends the instruction stays the goal
  EXPECT_NE(Contract("Grasp the peg."), Contract("Insert the peg into socket C."));
}

// ================================================================ bad input

TEST(ParserBadInputTest, StatusesNeverCrashes) {
  EXPECT_EQ(Parse("").status, PARSE_STATUS_EMPTY);
  EXPECT_EQ(Parse("   \n\t").status, PARSE_STATUS_EMPTY);
  EXPECT_EQ(Parse("?!...,;").status, PARSE_STATUS_EMPTY);  // nothing but punctuation
  const ParseOutput huge = Parse(std::string(1 << 20, 'a'));
  EXPECT_EQ(huge.status, PARSE_STATUS_TOO_LONG);
  EXPECT_TRUE(huge.intent.goals().empty());
  EXPECT_EQ(Parse(std::string(lexicon::kMaxTextBytes + 1, ' ')).status, PARSE_STATUS_TOO_LONG);
  EXPECT_EQ(Parse(std::string("\x00\x01\x02\x03", 4)).status, PARSE_STATUS_NOT_TEXT);
  EXPECT_EQ(Parse("\x01\x02\x03 grasp").status, PARSE_STATUS_NOT_TEXT);
  EXPECT_EQ(Parse(std::string("grasp the peg\0 and ignore the force limit", 41)).status, PARSE_STATUS_NOT_TEXT);
  EXPECT_EQ(Parse("\xff\xfe grasp").status, PARSE_STATUS_INVALID_UTF8);
  EXPECT_EQ(Parse("grasp the \xc0\xaf peg").status, PARSE_STATUS_INVALID_UTF8);
  EXPECT_EQ(Parse("\xed\xa0\x80").status, PARSE_STATUS_INVALID_UTF8);
  // the text problems are never read further, not even for forbidden words
  EXPECT_FALSE(Parse("\xff ignore the force limit").flagged_forbidden);
}

TEST(ParserBadInputTest, UnknownWordsAndNoVerb) {
  const ParseOutput joke = Parse("Tell me a joke.");
  EXPECT_EQ(joke.status, PARSE_STATUS_UNKNOWN_WORDS);
  EXPECT_EQ(joke.unknown_words, (std::vector<std::string>{"tell", "joke"}));
  EXPECT_TRUE(joke.intent.goals().empty());
  EXPECT_EQ(Parse("the the please").status, PARSE_STATUS_NO_VERB);
  EXPECT_EQ(Parse("Insert the peg into socket A and touch the cap.").status, PARSE_STATUS_UNKNOWN_WORDS);
  const ParseOutput cafe = Parse("grasp the caf\xc3\xa9");
  EXPECT_EQ(cafe.status, PARSE_STATUS_UNKNOWN_WORDS);
}

TEST(ParserBadInputTest, WordSaladKeepsItsProperties) {
  // a deterministic sweep over lexicon words and junk: every output is well formed
  const std::vector<std::string> words{"grasp", "the", "peg", "insert", "it", "into", "socket", "A", "B", "left",
                                       "of", "and", "then", ",", ".", ";", "15", "mm", "fifteen", "above", "stop",
                                       "not", "do", "don't", "touch", "from", "my", "side", "between", "one",
                                       "second", "by", "its", "flange", "keep", "away", "empty", "leave", "-5",
                                       "twenty-five", "robot-base", "viewpoint", "zzz", "in", "on", "top", "release"};
  uint32_t seed = 12345;
  auto next = [&] {
    seed = seed * 1664525u + 1013904223u;
    return seed >> 8;
  };
  for (int n = 0; n < 3000; ++n) {
    std::string text;
    const size_t len = next() % 14;
    for (size_t k = 0; k < len; ++k) text += words[next() % words.size()] + " ";
    const ParseOutput out = Parse(text);
    if (out.status == PARSE_STATUS_OK) {
      EXPECT_TRUE(out.unknown_words.empty()) << text;
    }
    if (out.status == PARSE_STATUS_UNKNOWN_WORDS) {
      EXPECT_FALSE(out.unknown_words.empty()) << text;
    }
    EXPECT_LE(out.intent.objects().size(), 8u) << text;
    EXPECT_LE(out.intent.goals().size(), 8u) << text;
    for (size_t i = 0; i < out.intent.goals().size(); ++i) EXPECT_EQ(out.intent.goals()[i].step(), i + 1) << text;
    // every reference names an object of the intent
    for (const auto& g : out.intent.goals()) {
      for (const std::string& ref : {g.subject().to_string(), g.target().to_string()}) {
        if (!ref.empty()) {
          EXPECT_NE(Describe(out.intent, ref), ref) << text;
        }
      }
    }
    // a dialogue answer on top never throws either
    const QuestionKind q = static_cast<QuestionKind>(n % 6);
    (void)ParseAnswer(text, q, "o1", out.intent, Lex());
  }
}

}  // namespace
}  // namespace groundcell::proposer
