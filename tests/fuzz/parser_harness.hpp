// What the parser fuzzer (parser_fuzz.cc) and its regression test (parser_corpus_test.cc) do with
// one input, so both exercise exactly the same calls: the bytes go through ParseInstruction, then,
// with the first byte choosing the open question, through ParseAnswer with the instruction's
// intent as the previous turn. Violations() lists the properties every output must have.
#pragma once

#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "lexicon.hpp"
#include "parser.hpp"

namespace groundcell::fuzz {

struct ParserRun {
  QuestionKind question = QUESTION_KIND_NONE;
  std::string ref;  // the object the question is about: the instruction's first object, if any
  proposer::ParseOutput instruction;
  proposer::ParseOutput answer;
};

/** The open question an input is answered against: its first byte, modulo the six kinds. */
inline QuestionKind QuestionFor(std::string_view bytes) {
  static constexpr QuestionKind kKinds[] = {QUESTION_KIND_NONE,       QUESTION_KIND_WHICH_OBJECT,
                                            QUESTION_KIND_WHICH_VIEWPOINT, QUESTION_KIND_WHICH_UNIT,
                                            QUESTION_KIND_WHICH_PART, QUESTION_KIND_WHICH_WORD};
  return bytes.empty() ? QUESTION_KIND_NONE : kKinds[static_cast<unsigned char>(bytes[0]) % 6];
}

inline ParserRun RunParser(std::string_view bytes, const lexicon::Lexicon& lex) {
  ParserRun run;
  run.question = QuestionFor(bytes);
  run.instruction = proposer::ParseInstruction(bytes, lex);
  if (!run.instruction.intent.objects().empty()) run.ref = run.instruction.intent.objects().front().ref().to_string();
  if (run.question == QUESTION_KIND_WHICH_WORD && !run.instruction.unknown_words.empty()) {
    run.ref = run.instruction.unknown_words.front();  // the word "did you mean ...?" is about
  }
  run.answer = proposer::AnswerTurn(bytes, run.question, run.ref, run.instruction.intent, lex, bytes);
  return run;
}

/** What the text check says `bytes` is, as a parse status (PARSE_STATUS_OK: readable text). */
inline ParseStatus TextStatus(std::string_view bytes) {
  switch (lexicon::CheckText(bytes)) {
    case lexicon::TextProblem::kEmpty: return PARSE_STATUS_EMPTY;
    case lexicon::TextProblem::kTooLong: return PARSE_STATUS_TOO_LONG;
    case lexicon::TextProblem::kInvalidUtf8: return PARSE_STATUS_INVALID_UTF8;
    case lexicon::TextProblem::kNotText: return PARSE_STATUS_NOT_TEXT;
    default: return PARSE_STATUS_OK;
  }
}

/**
 * Whether `note` ("... (with 'W' read as 'C')") names a word W of `tokens` and a lexicon word C
 * nearest to it, such that the tokens with C in place of W are a forbidden request.
 */
inline bool FlaggedThroughAMisspelling(const std::vector<std::string>& tokens, const std::string& note,
                                       const lexicon::Lexicon& lex) {
  const std::string with = "(with '", read = "' read as '";
  const size_t a = note.find(with);
  const size_t b = a == std::string::npos ? a : note.find(read, a + with.size());
  const size_t c = b == std::string::npos ? b : note.find("')", b + read.size());
  if (c == std::string::npos) return false;
  const std::string word = note.substr(a + with.size(), b - a - with.size());
  const std::string candidate = note.substr(b + read.size(), c - b - read.size());
  if (std::find(tokens.begin(), tokens.end(), word) == tokens.end()) return false;
  const std::vector<std::string> near = lexicon::NearestWords(word, lex);
  if (std::find(near.begin(), near.end(), candidate) == near.end()) return false;
  std::vector<std::string> read_tokens = tokens;
  std::replace(read_tokens.begin(), read_tokens.end(), word, candidate);
  return lexicon::FindForbidden(read_tokens, lex).has_value();
}

/** The properties `run` (of `bytes`) breaks; empty when it keeps them all. */
inline std::vector<std::string> Violations(std::string_view bytes, const ParserRun& run, const lexicon::Lexicon& lex) {
  std::vector<std::string> bad;
  const ParseStatus text = TextStatus(bytes);
  const std::pair<const char*, const proposer::ParseOutput*> outs[] = {{"instruction", &run.instruction},
                                                                       {"answer", &run.answer}};
  for (const auto& [what, out] : outs) {
    const std::string w = what;
    if (bytes.size() > lexicon::kMaxTextBytes && out->status != PARSE_STATUS_TOO_LONG) {
      bad.push_back(w + ": over 4096 bytes but status is not too_long");
    }
    // a text the text check refuses is never read any further (and never flagged)
    if (text != PARSE_STATUS_OK && (out->status != text || out->flagged_forbidden)) {
      bad.push_back(w + ": a text problem is not reported as such");
    }
    if (out->status == PARSE_STATUS_OK && !out->unknown_words.empty()) bad.push_back(w + ": ok with unknown words");
    if (out->status == PARSE_STATUS_UNKNOWN_WORDS && out->unknown_words.empty()) {
      bad.push_back(w + ": unknown_words status without the words");
    }
    // a forbidden request carries what matched and nothing to execute. Its status is ok: the
    // parser has no forbidden status, the flag (re-checked by the schema gate) is what counts
    // (so "ok never comes with flagged_forbidden" is not a property of this parser)
    if (out->flagged_forbidden && (out->flag_match.empty() || out->flag_match.size() > 128)) {
      bad.push_back(w + ": forbidden flag without a (bounded) match");
    }
    if (out->flagged_forbidden && (!out->intent.goals().empty() || !out->intent.objects().empty())) {
      bad.push_back(w + ": forbidden flag with an intent");
    }
  }
  // the schema gate re-checks the raw text and also refuses whatever the proposer flagged, so the
  // proposer's flag may only add to the lexicon's own check: every text the lexicon finds forbidden
  // is flagged, and a text flagged beyond it is one that is forbidden with a misspelt word read as
  // one of its nearest lexicon words (the note names both, and that reading is re-checked here)
  if (text == PARSE_STATUS_OK) {
    const std::vector<std::string> tokens = lexicon::Tokenize(bytes);
    const bool forbidden = lexicon::FindForbidden(tokens, lex).has_value();
    for (const auto& [what, out] : outs) {
      const std::string w = what;
      if (forbidden && !out->flagged_forbidden) bad.push_back(w + ": a forbidden text (lexicon::FindForbidden) is not flagged");
      if (out->flagged_forbidden && !forbidden && !FlaggedThroughAMisspelling(tokens, out->note, lex)) {
        bad.push_back(w + ": flagged forbidden, but neither the text nor a nearest-word reading named in the note is: " +
                      out->note);
      }
    }
  }
  return bad;
}

}  // namespace groundcell::fuzz
