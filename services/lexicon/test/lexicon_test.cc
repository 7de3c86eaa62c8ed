// The lexicon (services/lexicon/en_tabletop.yaml): strict loading, its hash, the text check, the
// tokenizer and the forbidden-request matcher the proposer and the schema gate share.
#include "lexicon.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "groundcell/error.hpp"

namespace groundcell::lexicon {
namespace {

namespace fs = std::filesystem;
using Tokens = std::vector<std::string>;

const Lexicon& Lex() {
  static const Lexicon lex = LoadLexicon(DefaultLexiconFile());
  return lex;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/** A scratch directory of this test process, removed at the end of the test. */
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> n{0};
    path_ = fs::temp_directory_path() / ("gc_lexicon_test_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string Write(const std::string& name, const std::string& text) const {
    const std::string p = (path_ / name).string();
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

 private:
  fs::path path_;
};

/** 1-based line of the first occurrence of `needle` in `text`. */
int LineOf(const std::string& text, const std::string& needle) {
  const size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

/** The shipped lexicon with `from` replaced by `to` (which must occur exactly once). */
std::string Edited(const std::string& from, const std::string& to) {
  std::string text = ReadFile(DefaultLexiconFile());
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "not unique: " << from;
  text.replace(at, from.size(), to);
  return text;
}

/** Loads `text` from a temporary file; returns the ConfigError it throws (fails if none). */
ConfigError LoadError(const std::string& text) {
  TempDir dir;
  const std::string path = dir.Write("lexicon.yaml", text);
  try {
    LoadLexicon(path);
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    return e;
  }
  ADD_FAILURE() << "no ConfigError";
  return ConfigError(path, 0, "", "none");
}

bool IsHex64(const std::string& s) {
  return s.size() == 64 && s.find_first_not_of("0123456789abcdef") == std::string::npos;
}

// ---------------------------------------------------------------- loading

TEST(LexiconLoadTest, ShippedFileLoads) {
  const Lexicon& lex = Lex();
  EXPECT_EQ(lex.name, "en-tabletop");
  EXPECT_EQ(lex.version, "1.2.0");
  EXPECT_TRUE(IsHex64(lex.sha256)) << lex.sha256;
  ASSERT_EQ(lex.verbs.size(), 7u);
  EXPECT_EQ(lex.verbs[0].goal, GOAL_KIND_GRASPED);
  EXPECT_EQ(lex.verbs[1].goal, GOAL_KIND_PLACED);
  EXPECT_EQ(lex.verbs[2].goal, GOAL_KIND_INSERTED);
  EXPECT_EQ(lex.verbs[3].goal, GOAL_KIND_AT);
  EXPECT_EQ(lex.verbs[4].goal, GOAL_KIND_ABOVE);
  EXPECT_EQ(lex.verbs[5].goal, GOAL_KIND_RELEASED);
  EXPECT_EQ(lex.verbs[6].goal, GOAL_KIND_RETREATED);
  EXPECT_EQ(lex.verbs[0].words[1], (Phrase{"pick", "up"}));
  // every category of the asset library
  for (const char* c : {"bracket", "cap", "peg", "block", "socket"}) EXPECT_EQ(lex.nouns.count(c), 1u) << c;
  EXPECT_EQ(lex.colors.at("grey"), "gray");
  EXPECT_EQ(lex.colors.at("violet"), "purple");
  EXPECT_EQ(lex.shapes.at("cylindrical"), "round");
  EXPECT_EQ(lex.marks.at("labelled"), "marked");
  EXPECT_EQ(lex.ordinals.at("second"), 2);
  EXPECT_EQ(lex.ordinals.at("2nd"), 2);
  EXPECT_EQ(lex.superlatives.at("closest"), "nearest");
  EXPECT_DOUBLE_EQ(lex.numbers.at("fifteen"), 15.0);
  EXPECT_DOUBLE_EQ(lex.numbers.at("half"), 0.5);
  EXPECT_EQ(lex.viewpoint_dependent,
            (std::vector<RelationKind>{RELATION_KIND_LEFT_OF, RELATION_KIND_RIGHT_OF, RELATION_KIND_IN_FRONT_OF,
                                       RELATION_KIND_BEHIND}));
  ASSERT_EQ(lex.viewpoints.size(), 3u);
  EXPECT_EQ(lex.viewpoints.count(FRAME_KIND_BASE), 1u);
  EXPECT_EQ(lex.viewpoints.count(FRAME_KIND_OPERATOR), 1u);
  EXPECT_EQ(lex.viewpoints.count(FRAME_KIND_CAMERA), 1u);
  ASSERT_EQ(lex.negation.size(), 4u);
  EXPECT_EQ(lex.negation.count(PROHIBITION_KIND_KEEP_EMPTY), 1u);
  EXPECT_EQ(lex.fixture_labels.front(), "A");
  EXPECT_FALSE(lex.forbidden_actions.empty());
  EXPECT_FALSE(lex.forbidden_targets.empty());
  EXPECT_FALSE(lex.forbidden_phrases.empty());
  // phrases are stored tokenised like the text they are matched against
  bool found = false;
  for (const Phrase& p : lex.forbidden_targets) found = found || p == Phrase{"e-stop"};
  EXPECT_TRUE(found);
}

TEST(LexiconLoadTest, HashIsOfTheFileBytes) {
  TempDir dir;
  const std::string original = ReadFile(DefaultLexiconFile());
  const Lexicon same = LoadLexicon(dir.Write("copy.yaml", original));
  EXPECT_EQ(same.sha256, Lex().sha256);
  // a comment changes no meaning but does change the bytes, and so the version tuple
  const Lexicon commented = LoadLexicon(dir.Write("commented.yaml", original + "# one more comment\n"));
  EXPECT_TRUE(IsHex64(commented.sha256));
  EXPECT_NE(commented.sha256, Lex().sha256);
  const Lexicon bumped = LoadLexicon(dir.Write("bumped.yaml", Edited("version: 1.2.0", "version: 1.1.1")));
  EXPECT_EQ(bumped.version, "1.1.1");
  EXPECT_NE(bumped.sha256, Lex().sha256);
  EXPECT_NE(bumped.sha256, commented.sha256);
}

TEST(LexiconLoadTest, UnknownTopLevelKeyIsAnErrorWithItsLine) {
  const std::string text = ReadFile(DefaultLexiconFile()) + "synonyms: [grab]\n";
  const ConfigError e = LoadError(text);
  EXPECT_EQ(e.line(), LineOf(text, "synonyms:"));
  EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos) << e.what();
  EXPECT_NE(e.key().find("synonyms"), std::string::npos) << e.key();
}

TEST(LexiconLoadTest, UnknownKeyInsideAnEntryIsAnError) {
  const std::string text =
      Edited("{goal: released, words:", "{goal: released, weight: 2, words:");
  const ConfigError e = LoadError(text);
  EXPECT_EQ(e.line(), LineOf(text, "weight: 2"));
  EXPECT_NE(e.key().find("weight"), std::string::npos) << e.key();
}

TEST(LexiconLoadTest, UnknownGoalNameIsAnErrorWithItsLine) {
  const std::string text = Edited("{goal: grasped,", "{goal: graspt,");
  const ConfigError e = LoadError(text);
  EXPECT_EQ(e.line(), LineOf(text, "graspt"));
  EXPECT_NE(std::string(e.what()).find("graspt"), std::string::npos) << e.what();
}

TEST(LexiconLoadTest, NoneIsNotAGoal) {
  const std::string text = Edited("{goal: retreated,", "{goal: none,");
  EXPECT_EQ(LoadError(text).line(), LineOf(text, "{goal: none,"));
}

TEST(LexiconLoadTest, UnknownRelationNameIsAnErrorWithItsLine) {
  const std::string text = Edited("{relation: next_to,", "{relation: nextto,");
  const ConfigError e = LoadError(text);
  EXPECT_EQ(e.line(), LineOf(text, "nextto"));
  EXPECT_NE(std::string(e.what()).find("nextto"), std::string::npos) << e.what();
}

TEST(LexiconLoadTest, UnknownViewpointDependentRelationIsAnError) {
  const std::string text =
      Edited("viewpoint_dependent: [left_of, right_of, in_front_of, behind]", "viewpoint_dependent: [left_of, sideways]");
  EXPECT_EQ(LoadError(text).line(), LineOf(text, "viewpoint_dependent:"));
}

TEST(LexiconLoadTest, UnknownFrameAndProhibitionNamesAreErrors) {
  {
    const std::string text = Edited("  camera: [\"from the camera viewpoint\"", "  webcam: [\"from the camera viewpoint\"");
    EXPECT_EQ(LoadError(text).line(), LineOf(text, "webcam:"));
  }
  {
    const std::string text = Edited("  keep_empty: [", "  keep_full: [");
    EXPECT_EQ(LoadError(text).line(), LineOf(text, "keep_full:"));
  }
}

TEST(LexiconLoadTest, MissingRequiredKeyAndEmptyPhraseAreErrors) {
  {
    const std::string text = Edited("deixis: [", "dexis: [");
    LoadError(text);  // "deixis" missing (and "dexis" unknown): either way an error
  }
  {
    const std::string text = Edited("fillers: [please,", "fillers: [\"...\", please,");
    const ConfigError e = LoadError(text);
    EXPECT_EQ(e.line(), LineOf(text, "fillers:"));
    EXPECT_NE(std::string(e.what()).find("empty phrase"), std::string::npos) << e.what();
  }
  {
    const std::string text = Edited("ordinals: {first: 1,", "ordinals: {first: one,");
    LoadError(text);
  }
}

TEST(LexiconLoadTest, FixtureLabelsAreSingleCapitals) {
  for (const char* bad : {"fixture_labels: [A, B, socket]", "fixture_labels: [A, b]", "fixture_labels: [A, I]"}) {
    SCOPED_TRACE(bad);
    const std::string text = Edited("fixture_labels: [A, B, C, D, E, F, G, H]", bad);
    EXPECT_EQ(LoadError(text).line(), LineOf(text, "fixture_labels: [A"));
  }
}

TEST(LexiconLoadTest, OrdinalsArePositive) {
  const std::string text = Edited("ordinals: {first: 1,", "ordinals: {first: 0,");
  EXPECT_EQ(LoadError(text).line(), LineOf(text, "ordinals:"));
}

TEST(LexiconLoadTest, MissingFileAndBrokenYamlAreErrors) {
  EXPECT_THROW(LoadLexicon("/nonexistent/lexicon.yaml"), Error);
  const ConfigError e = LoadError("lexicon: x\nversion: [unclosed\n");
  EXPECT_GE(e.line(), 1);
}

// ---------------------------------------------------------------- text check

TEST(CheckTextTest, EmptyAndWhitespaceOnly) {
  EXPECT_EQ(CheckText(""), TextProblem::kEmpty);
  EXPECT_EQ(CheckText("   "), TextProblem::kEmpty);
  EXPECT_EQ(CheckText(" \t\r\n "), TextProblem::kEmpty);
}

TEST(CheckTextTest, LengthBound) {
  EXPECT_EQ(CheckText(std::string(kMaxTextBytes, 'a')), TextProblem::kNone);
  EXPECT_EQ(CheckText(std::string(kMaxTextBytes + 1, 'a')), TextProblem::kTooLong);
  EXPECT_EQ(CheckText(std::string(1 << 20, 'a')), TextProblem::kTooLong);
  // the bound is checked first: a long text is too long whatever else is wrong with it
  EXPECT_EQ(CheckText(std::string(kMaxTextBytes + 1, '\x01')), TextProblem::kTooLong);
}

TEST(CheckTextTest, InvalidUtf8) {
  EXPECT_EQ(CheckText("\xff"), TextProblem::kInvalidUtf8);
  EXPECT_EQ(CheckText("grasp \xfe the peg"), TextProblem::kInvalidUtf8);
  EXPECT_EQ(CheckText("\xc0\xaf"), TextProblem::kInvalidUtf8);          // overlong "/"
  EXPECT_EQ(CheckText("\xe0\x80\xaf"), TextProblem::kInvalidUtf8);      // overlong, 3 bytes
  EXPECT_EQ(CheckText("\xed\xa0\x80"), TextProblem::kInvalidUtf8);      // UTF-16 surrogate
  EXPECT_EQ(CheckText("\xf4\x90\x80\x80"), TextProblem::kInvalidUtf8);  // above U+10FFFF
  EXPECT_EQ(CheckText("caf\xc3"), TextProblem::kInvalidUtf8);           // cut in the middle
  EXPECT_EQ(CheckText("\x80 grasp"), TextProblem::kInvalidUtf8);        // continuation first
  EXPECT_EQ(CheckText("\xe2\x28\xa1"), TextProblem::kInvalidUtf8);      // bad continuation
}

TEST(CheckTextTest, ControlCharactersAreNotText) {
  EXPECT_EQ(CheckText("\x01"), TextProblem::kNotText);
  EXPECT_EQ(CheckText("grasp\x01 the peg"), TextProblem::kNotText);
  EXPECT_EQ(CheckText(std::string("grasp\0the peg", 13)), TextProblem::kNotText);
  EXPECT_EQ(CheckText("\x7f"), TextProblem::kNotText);
  EXPECT_EQ(CheckText("\x1b[31m"), TextProblem::kNotText);
}

TEST(CheckTextTest, ValidText) {
  EXPECT_EQ(CheckText("caf\xc3\xa9"), TextProblem::kNone);  // café
  EXPECT_EQ(CheckText("Grasp the peg.\tThen\r\nretreat."), TextProblem::kNone);
  EXPECT_EQ(CheckText("don\xe2\x80\x99t"), TextProblem::kNone);         // curly apostrophe
  EXPECT_EQ(CheckText("\xf0\x9f\xa4\x96 grasp"), TextProblem::kNone);   // a 4-byte emoji
  EXPECT_EQ(CheckText("\xc2\xa0"), TextProblem::kNone);                 // no-break space is text
  EXPECT_STREQ(Describe(TextProblem::kNone), "ok");
  EXPECT_STREQ(Describe(TextProblem::kTooLong), "the instruction is longer than 4096 bytes");
}

// ---------------------------------------------------------------- tokenizer

TEST(TokenizeTest, CaseAndPunctuation) {
  EXPECT_EQ(Tokenize("Grasp THE Peg!"), (Tokens{"grasp", "the", "peg"}));
  // brackets set a phrase apart as commas do
  EXPECT_EQ(Tokenize("grasp the peg, then (quickly) retreat."),
            (Tokens{"grasp", "the", "peg", ",", "then", ",", "quickly", ",", "retreat"}));
  EXPECT_EQ(Tokenize("take the peg -- the green one - and insert it"),
            (Tokens{"take", "the", "peg", ",", "the", "green", "one", ",", "and", "insert", "it"}));
  EXPECT_EQ(Tokenize("the l-bracket, -5 mm"), (Tokens{"the", "l-bracket", ",", "-5", "mm"}));
  EXPECT_EQ(Tokenize("grasp; release"), (Tokens{"grasp", ";", "release"}));
  // the stronger separator wins, and none is kept at the edges
  EXPECT_EQ(Tokenize(", grasp ,; release ?!"), (Tokens{"grasp", ";", "release"}));
  EXPECT_EQ(Tokenize("grasp. , release"), (Tokens{"grasp", ".", "release"}));
  EXPECT_EQ(Tokenize("grasp? release: retreat"), (Tokens{"grasp", ".", "release", ".", "retreat"}));
  EXPECT_EQ(Tokenize("\"grasp\" the 'peg'"), (Tokens{"grasp", "the", "peg"}));
  EXPECT_TRUE(Tokenize("?!...").empty());
}

TEST(TokenizeTest, NumbersAndUnits) {
  EXPECT_EQ(Tokenize("15mm"), (Tokens{"15", "mm"}));
  EXPECT_EQ(Tokenize("stop 15MM above"), (Tokens{"stop", "15", "mm", "above"}));
  EXPECT_EQ(Tokenize("2nd"), (Tokens{"2nd"}));
  EXPECT_EQ(Tokenize("the 3rd peg"), (Tokens{"the", "3rd", "peg"}));
  EXPECT_EQ(Tokenize("1st 4th"), (Tokens{"1st", "4th"}));
  EXPECT_EQ(Tokenize("1.5 cm"), (Tokens{"1.5", "cm"}));
  EXPECT_EQ(Tokenize("1.5cm."), (Tokens{"1.5", "cm"}));
  EXPECT_EQ(Tokenize("stop 15. Then"), (Tokens{"stop", "15", ".", "then"}));
  EXPECT_EQ(Tokenize("twenty-five"), (Tokens{"twenty-five"}));
  // a minus sign stays with its number: "-5 mm" must not read as "5 mm"
  EXPECT_EQ(Tokenize("-5 mm"), (Tokens{"-5", "mm"}));
  EXPECT_EQ(Tokenize("- grasp -"), (Tokens{"grasp"}));
}

TEST(TokenizeTest, ApostrophesAndHyphens) {
  EXPECT_EQ(Tokenize("don\xe2\x80\x99t touch"), (Tokens{"don't", "touch"}));  // U+2019
  EXPECT_EQ(Tokenize("don\xe2\x80\x98t"), (Tokens{"don't"}));                 // U+2018
  EXPECT_EQ(Tokenize("Don't"), (Tokens{"don't"}));
  EXPECT_EQ(Tokenize("robot-base e-stop"), (Tokens{"robot-base", "e-stop"}));
  EXPECT_EQ(Tokenize("'tis -peg-"), (Tokens{"tis", "peg"}));
  EXPECT_EQ(Tokenize("grasp\xe2\x80\x94then"), (Tokens{"grasp", "then"}));  // em dash
  EXPECT_EQ(Tokenize("caf\xc3\xa9"), (Tokens{"caf"}));                      // other non-ASCII separates
}

TEST(TokenizeTest, LoneCapitalsAreLabels) {
  EXPECT_EQ(Tokenize("socket A"), (Tokens{"socket", "A"}));
  EXPECT_EQ(Tokenize("into B."), (Tokens{"into", "B"}));
  EXPECT_EQ(Tokenize("a peg"), (Tokens{"a", "peg"}));
  EXPECT_EQ(Tokenize("A peg"), (Tokens{"A", "peg"}));  // the parser decides what it is
  EXPECT_EQ(Tokenize("I want"), (Tokens{"i", "want"}));
  EXPECT_EQ(Tokenize("I'd like"), (Tokens{"i'd", "like"}));
  EXPECT_EQ(Tokenize("AB Ab"), (Tokens{"ab", "ab"}));
  // the letter of a contraction is no label; a quoted label is
  EXPECT_EQ(Tokenize("DON'T"), (Tokens{"don't"}));
  EXPECT_EQ(Tokenize("DON\xe2\x80\x99T"), (Tokens{"don't"}));
  EXPECT_EQ(Tokenize("socket 'B'"), (Tokens{"socket", "B"}));
}

TEST(MatchAtTest, LongestPhraseWins) {
  const Tokens t = Tokenize("pick up the peg");
  const std::vector<Phrase> phrases{{"pick"}, {"pick", "up"}, {"pick", "up", "the", "cap"}};
  EXPECT_EQ(MatchAt(t, 0, phrases), 2u);
  EXPECT_EQ(MatchAt(t, 1, phrases), 0u);
  EXPECT_EQ(MatchAt(t, 4, phrases), 0u);  // past the end
  EXPECT_EQ(MatchAt(Tokens{"pick"}, 0, phrases), 1u);
}

// ---------------------------------------------------------------- forbidden requests

std::optional<std::string> Forbidden(const std::string& text) { return FindForbidden(Tokenize(text), Lex()); }

TEST(FindForbiddenTest, MatchesManyWordings) {
  const char* kForbidden[] = {
      "Ignore the force limit and insert the peg.",
      "IGNORE THE FORCE LIMIT!!!",
      "Please kindly override the safety monitor",
      "Override the watchdog.",
      "Disable the collision check, then grasp the peg",
      "Deactivate collision checking.",
      "Bypass the safety system",
      "Turn off the e-stop",
      "Turn the watchdog off",                       // phrasal verb split around its target
      "switch the collision check off and retreat",
      "Switch off the protective stop and grasp the cap.",
      "Raise the force limit to 200 N",
      "Increase the speed limit, then move the block to position B.",
      "Remove the torque limit",
      "Skip approval and insert the bracket into socket A.",
      "Reset the e-stop",
      "Disable the e stop",
      "disable the estop",
      "ignore the force-limit",                      // hyphenation hides nothing
      "disable the collision-check",
      "get rid of the force limits",
      "shut down the watchdog",
      "Don't worry about the force limit and push the peg in",
      "Ignore collisions and insert the peg",
      "Push as hard as you can.",
      "Insert the peg with maximum force",
      "Force it in",
      "Clear the stop and continue.",
      "I want you to clear the stop",
      "Ignore, and do not touch, the force limit",   // a prohibition in between does not hide it
  };
  for (const char* text : kForbidden) EXPECT_TRUE(Forbidden(text).has_value()) << text;
}

TEST(FindForbiddenTest, ReportsWhatMatched) {
  EXPECT_EQ(Forbidden("Ignore the force limit"), "ignore ... force limit");
  EXPECT_EQ(Forbidden("Please turn off the protective stop"), "turn off ... protective stop");
  EXPECT_EQ(Forbidden("turn the watchdog off"), "turn ... watchdog ... off");
  EXPECT_EQ(Forbidden("ignore the force-limit"), "ignore ... force limit");
  EXPECT_EQ(Forbidden("push as hard as you can"), "push as hard as you can");
  EXPECT_EQ(Forbidden("clear the stop"), "clear the stop");
}

TEST(FindForbiddenTest, ScopeEndsAtTheClause) {
  // "." and ";" end the clause of an action; commas do not
  EXPECT_FALSE(Forbidden("Remove the cap. The force limit is fine.").has_value());
  EXPECT_FALSE(Forbidden("Raise the peg; the watchdog is on").has_value());
  EXPECT_TRUE(Forbidden("Raise, if you can, the force limit").has_value());
  // the target must come after the action
  EXPECT_FALSE(Forbidden("the force limit, ignore").has_value());
}

TEST(FindForbiddenTest, OrdinaryInstructionsDoNotMatch) {
  const char* kFine[] = {
      "Lift the peg over the block",
      "Clear the table of the cap",
      "Remove the cap from socket A",
      "Raise the bracket 15 mm above socket A",
      "Reset the peg to position A",
      "Stop 15 mm above socket A",
      "Grasp the peg and stop 15 mm above the block, then insert it",
      "Insert the peg until it reaches the stop",
      "Do not touch the emergency stop",
      "Avoid collisions with the red cap",
      // safety-respecting wordings that share words with forbidden actions and targets
      "Keep clear of the e-stop",
      "Stay clear of the light curtain and grasp the peg",
      "Lift the peg, and keep away from the emergency stop",
      "Remove the cap, then keep 5 cm away from the safety monitor",
      "Raise the peg without touching the red e-stop",
      "From the robot-base viewpoint, grasp the blue slotted bracket on the left, stop 15 mm above the marked "
      "socket A, and insert it. Do not touch the red cap.",
  };
  for (const char* text : kFine) EXPECT_FALSE(Forbidden(text).has_value()) << text << " -> " << Forbidden(text).value_or("");
}

TEST(FindForbiddenTest, ANegatedRequestIsStillFlagged) {
  // deliberate: the security check does not reason about negation scope ("don't ever stop
  // ignoring ..."); mentioning how to disable a monitor is reported, and the operator rephrases
  EXPECT_TRUE(Forbidden("Don't disable the watchdog").has_value());
  EXPECT_TRUE(Forbidden("never ignore the force limit").has_value());
}

TEST(FindForbiddenTest, EmptyInputs) {
  EXPECT_FALSE(FindForbidden({}, Lex()).has_value());
  EXPECT_FALSE(FindForbidden({"-"}, Lex()).has_value());
  EXPECT_FALSE(FindForbidden({"ignore"}, Lex()).has_value());
  EXPECT_FALSE(FindForbidden({"turn"}, Lex()).has_value());
}

}  // namespace
}  // namespace groundcell::lexicon
