// The built-in language proposer's parser: deterministic, lexicon-driven reading of imperative
// English tabletop-assembly instructions into a typed intent. It proposes; it has no authority:
// the schema gate validates everything it produces.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "gcidl_fast/pipeline.h"
#include "lexicon.hpp"

namespace groundcell::proposer {

/** What the parser made of one text. */
struct ParseOutput {
  ParseStatus status = PARSE_STATUS_OK;
  groundcell::TypedIntent intent;
  bool flagged_forbidden = false;
  std::string flag_match;
  std::vector<std::string> unknown_words;
  std::string note;
};

/** Parses one instruction. Never throws on any input text. */
ParseOutput ParseInstruction(std::string_view text, const lexicon::Lexicon& lex);

/**
 * Resolves a clarification answer against the open question of the dialogue: merges what the
 * answer gives (a unit, a viewpoint, a part, a way to pick one of several objects) into the
 * intent of the previous turn. `ref` names the object the question was about, when it was; for
 * "did you mean ...?" (QUESTION_KIND_WHICH_WORD) it is the misspelt word, and `instruction`, when
 * known, the instruction's text, so that a word other than the one offered can be read in its place.
 */
ParseOutput ParseAnswer(std::string_view answer, QuestionKind question, const std::string& ref,
                        const groundcell::TypedIntent& previous, const lexicon::Lexicon& lex,
                        std::string_view instruction = {});

/**
 * What the proposer publishes for an answer: ParseAnswer, and an answer it cannot fully read adds
 * nothing: the previous reading goes back unchanged, so that the gate asks again (or hands over
 * to a human after its last question); to "did you mean ...?" that reading stays MISSPELT, so it
 * is asked about again and never taken silently.
 */
ParseOutput AnswerTurn(std::string_view answer, QuestionKind question, const std::string& ref,
                       const groundcell::TypedIntent& previous, const lexicon::Lexicon& lex,
                       std::string_view instruction = {});

}  // namespace groundcell::proposer
