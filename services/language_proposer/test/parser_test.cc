// The language proposer's parser: each construction of the instruction language, with the
// typed values it must produce.
#include "parser.hpp"

#include <gtest/gtest.h>

#include "gc_records_fast.hpp"

namespace groundcell::proposer {
namespace {

const lexicon::Lexicon& Lex() {
  static const lexicon::Lexicon lex = lexicon::LoadLexicon(lexicon::DefaultLexiconFile());
  return lex;
}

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

}  // namespace
}  // namespace groundcell::proposer
