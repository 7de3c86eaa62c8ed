// The language proposer process: instructions and clarification answers in, candidates out. It
// follows open questions on gc/verdict so that an answer is read against the question it answers.
#pragma once

#include <deque>
#include <map>
#include <string>
#include <unordered_map>

#include "groundcell/cell_config.hpp"
#include "groundcell/service.hpp"
#include "lexicon.hpp"
#include "parser.hpp"

namespace groundcell::proposer {

/** Parser identity in the version tuple. */
inline constexpr const char* kParserVersion = "gc-parser/1.0.0";

class LanguageProposer : public Service {
 public:
  static constexpr const char* kName = "language_proposer";
  static constexpr Stage kStage = STAGE_PROPOSER;

  explicit LanguageProposer(ServiceContext& ctx);
  std::chrono::milliseconds TickPeriod() const override { return std::chrono::milliseconds(50); }
  void Tick() override;

 private:
  struct Dialogue {
    uint64_t root = 0;
    groundcell::TypedIntent last;
    QuestionKind open = QUESTION_KIND_NONE;
    std::string ref;
    std::string text;  // the instruction as said (empty in a dialogue resumed after a restart)
    uint64_t question_id = 0;
    uint32_t asked = 0;  // clarification questions asked in the dialogue so far
    int64_t began_ns = 0;  // monotonic: a dialogue is forgotten kDialogueHorizon after it began
  };
  /** A clarify verdict as the proposer keeps it, to resume a dialogue after a restart. */
  struct Question {
    std::string dialogue;
    uint64_t root = 0;
    int64_t published_wall_ns = 0;
    groundcell::DialogueState state;
  };
  /** The dialogue of an answer that this run never saw begin, rebuilt from the question it answers; null if none is known. */
  Dialogue* Resume(const groundcell::ClarificationAnswer& a);
  void OnInstruction(const groundcell::Instruction& in);
  void OnAnswer(const groundcell::ClarificationAnswer& a, bool late);
  void OnVerdict(const groundcell::GateVerdict& v);
  /**
   * Publishes the candidate for record `said` (an instruction or answer, with provenance
   * `said_prov`); `asked`: the dialogue's clarification questions so far.
   */
  void Publish(uint64_t parent, uint64_t root, const groundcell::Provenance& said_prov, double use_time,
               const ParseOutput& out, uint32_t asked);
  Dialogue& DialogueOf(const std::string& id);

  ServiceContext& ctx_;
  lexicon::Lexicon lex_;
  Budgets budgets_;
  groundcell::VersionTuple versions_;
  AnswerWriter<groundcell::ProposerCandidate> out_;
  std::map<std::string, Dialogue> dialogues_;
  std::deque<std::string> dialogue_order_;
  std::deque<std::pair<groundcell::ClarificationAnswer, int64_t>> waiting_;  // answers before their question
  std::unordered_map<uint64_t, Question> questions_;  // clarify verdicts on the bus, by ID
  std::deque<uint64_t> question_order_;
  std::vector<Subscription> subs_;
};

}  // namespace groundcell::proposer
