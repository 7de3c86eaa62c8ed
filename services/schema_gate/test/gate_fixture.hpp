// What the schema gate's in-process tests share: the shipped lexicon, the gate over the default
// cell, and the candidate the language proposer publishes for a parse.
#pragma once

#include <string>

#include "gc_records_fast.hpp"
#include "parser.hpp"
#include "schema_gate_core.hpp"

namespace groundcell::schema::testing {

inline const lexicon::Lexicon& Lex() {
  static const lexicon::Lexicon lex = lexicon::LoadLexicon(lexicon::DefaultLexiconFile());
  return lex;
}

inline const SchemaGateCore& Gate() {
  static const SchemaGateCore gate(LoadCell(DefaultCellFile()), Lex());
  return gate;
}

/** The candidate the language proposer publishes for a parse (bounded as its node bounds it). */
inline groundcell::ProposerCandidate CandidateOf(const proposer::ParseOutput& out) {
  groundcell::ProposerCandidate c;
  c.proposer("language_proposer");
  c.status(out.status);
  c.intent(out.intent);
  c.flagged_forbidden(out.flagged_forbidden);
  c.flag_match(out.flag_match.substr(0, 128));
  for (size_t i = 0; i < out.unknown_words.size() && i < 16; ++i) c.unknown_words().push_back(out.unknown_words[i].substr(0, 32));
  c.note(out.note.substr(0, 256));
  return c;
}

}  // namespace groundcell::schema::testing
