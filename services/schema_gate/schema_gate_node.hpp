// The schema gate process: candidates in; typed intents (gc/intent) or verdicts (gc/verdict) and
// security events (gc/security) out. It reads the instruction and answer records itself, so the
// speaker and the text it checks never come from the (untrusted) proposer.
#pragma once

#include <deque>
#include <utility>
#include <map>
#include <set>
#include <string>

#include "admission.hpp"
#include "groundcell/dialogue_questions.hpp"
#include "groundcell/gate_inbox.hpp"
#include "groundcell/service.hpp"
#include "schema_gate_core.hpp"

namespace groundcell::schema {

class SchemaGate : public Service {
 public:
  static constexpr const char* kName = "schema_gate";
  static constexpr Stage kStage = STAGE_SCHEMA;

  explicit SchemaGate(ServiceContext& ctx);
  std::chrono::milliseconds TickPeriod() const override { return std::chrono::milliseconds(50); }
  void Tick() override;

 private:
  struct Said {
    std::string speaker;
    std::string text;
    std::string dialogue;
    uint64_t root = 0;
    uint64_t turn = 0;             // the instruction or answer itself
    int64_t deadline_wall_ns = 0;  // the turn's deadline, from the record as said (never the proposer's word)
    uint64_t question = 0;         // for an answer: the question (clarify verdict) it replies to
    std::string unauthorized;      // on a secure mesh: why its publisher may not speak as its speaker ("" may)
  };
  /** On a secure mesh, why an instruction's or answer's speaker is not bound to the identity that signed it, or "". */
  template <class T>
  std::string SpeakerRefusal(const T& said) const {
    if (!ctx_.lineage().secure()) return "";
    if (std::string bad = ctx_.lineage().CheckPublisher(said); !bad.empty()) return bad;
    const std::string who = said.prov().publisher().to_string();
    if (core_.cell().MaySpeakAs(who, said.speaker().to_string())) return "";
    return "identity " + who + " may not speak as '" + said.speaker().to_string() + "' in cell " + core_.cell().id +
           " (speaker_identities)";
  }
  /** Judges a candidate whose instruction or answer record is in; false while it is not. */
  bool TryJudge(const groundcell::ProposerCandidate& c);
  void Refuse(const groundcell::ProposerCandidate& c);
  void Remember(uint64_t id, Said s);
  /** The candidate's provenance with the turn and deadline of the record it answers (if known) and an expiry within the schema budget. */
  groundcell::Provenance TurnOf(const groundcell::ProposerCandidate& c, const Said* said) const;
  void PublishVerdict(const groundcell::ProposerCandidate& c, const SchemaDecision& d, uint32_t asked);
  /** The proposer's pass of candidate `c`, which this gate writes and signs. */
  groundcell::GatePass ProposerPass(const groundcell::ProposerCandidate& c) const;
  /** Follows the outcomes of admitted turns: verdicts, and the record of the deployed path's last stage. */
  void FollowOutcomes();

  ServiceContext& ctx_;
  SchemaGateCore core_;
  groundcell::VersionTuple versions_;
  AnswerWriter<groundcell::IntentRecord> intents_;
  AnswerWriter<groundcell::GateVerdict> verdicts_;
  AnswerWriter<groundcell::SecurityEvent> security_;
  std::map<uint64_t, Said> said_;             // instruction and answer records by ID
  std::deque<std::pair<uint64_t, int64_t>> said_order_;  // (record, monotonic ns when seen): kept 60 s
  DialogueQuestions questions_;  // clarify verdicts per dialogue, by any gate
  GateInbox<groundcell::ProposerCandidate> pending_;  // candidates that came before their record
  Admission admission_;
  bool path_ends_here_ = false;  // the deployment ends at this gate: a turn ends with its intent
  std::vector<Subscription> subs_;
};

}  // namespace groundcell::schema
