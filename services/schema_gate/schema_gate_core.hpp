// Schema gate logic without DDS. The trusted gate between any proposer and grounding: it checks
// a proposer's candidate against the schema and the cell and returns either the canonical typed
// intent or a verdict with one reason code of PRODUCT.md section 2.
#pragma once

#include <string>
#include <vector>

#include "gcidl_fast/ops.h"
#include "gcidl_fast/pipeline.h"
#include "groundcell/cell_config.hpp"
#include "lexicon.hpp"

namespace groundcell::schema {

/** A candidate and what the gate knows independently of the proposer. */
struct SchemaInput {
  const groundcell::ProposerCandidate* candidate = nullptr;
  std::string speaker;         // from the instruction or answer record itself
  std::string text;            // raw text of that record, re-checked for forbidden requests
  uint32_t questions_asked = 0;  // clarify verdicts already in this dialogue, by any gate
  /**
   * For an answer: the question it replies to (its parent, a clarify verdict) when this gate saw
   * that question asked in the dialogue and no answer to it judged yet; 0 otherwise. A proposer
   * that says "no question is open" for such an answer lost the question in a restart.
   */
  uint64_t open_question = 0;
};

struct SchemaDecision {
  bool pass = false;
  groundcell::TypedIntent intent;  // canonical; set when pass
  std::string contract_sha256;     // set when pass
  Outcome outcome = OUTCOME_NONE;
  Reason reason = REASON_NONE;
  std::string question;
  QuestionKind question_kind = QUESTION_KIND_NONE;
  std::string question_ref;
  std::vector<std::string> conflict_set;
  std::vector<std::string> unsatisfied;
  std::string detail;
  SecurityKind security = SECURITY_KIND_NONE;  // a security event to publish, if not NONE
  std::string security_match;
};

/** At most this many questions in one dialogue; the next one becomes request_human. */
inline constexpr uint32_t kMaxQuestions = 2;

class SchemaGateCore {
 public:
  SchemaGateCore(CellConfig cell, lexicon::Lexicon lex);
  SchemaDecision Evaluate(const SchemaInput& in) const;
  const CellConfig& cell() const { return cell_; }
  const lexicon::Lexicon& lexicon() const { return lex_; }

 private:
  CellConfig cell_;
  lexicon::Lexicon lex_;
};

/**
 * The canonical form of an intent: references renamed in a fixed order (goal subjects and targets
 * by step, then relations, then prohibitions by kind and description), relations and prohibitions
 * sorted, the viewpoint kept only when something depends on it. Paraphrases meet here.
 */
/**
 * The goal state of a chain of goals: a step that the next goal on the same object performs
 * anyway is not a goal of its own. A grasp without a grip part before a move of the object, a
 * move to the target the next goal goes to, and the stop above a socket before the insertion
 * into it (its height becomes the insertion's offset) are dropped; steps are numbered again.
 * "Take the peg and insert it into socket C" is then "Insert the peg into socket C".
 */
std::vector<GoalPredicate> GoalState(const std::vector<GoalPredicate>& goals);

groundcell::TypedIntent Canonicalize(const groundcell::TypedIntent& intent, const lexicon::Lexicon& lex);
/** SHA-256 of the canonical JSON of an (already canonical) intent: the typed-contract hash. */
std::string ContractHash(const groundcell::TypedIntent& intent);
/** "blue slotted bracket", "socket A", "that one": a reference as people read it. */
std::string Describe(const groundcell::TypedIntent& intent, const std::string& ref);

}  // namespace groundcell::schema
