// The grounding gate process: typed intents (gc/intent) in, grounded tasks (gc/grounded) or
// verdicts (gc/verdict) out. It binds each intent to the newest scene snapshot of its
// instruction's session that had arrived by the intent's use time; it reads the session from the
// instruction record itself and waits (bounded) until the snapshots that could matter are in.
#pragma once

#include <deque>
#include <utility>
#include <map>
#include <string>

#include "groundcell/dialogue_questions.hpp"
#include "groundcell/gate_inbox.hpp"
#include "groundcell/scene_store.hpp"
#include "groundcell/service.hpp"
#include "grounding_gate_core.hpp"

namespace groundcell::grounding {

class GroundingGate : public Service {
 public:
  static constexpr const char* kName = "grounding_gate";
  static constexpr Stage kStage = STAGE_GROUNDING;

  explicit GroundingGate(ServiceContext& ctx);
  std::chrono::milliseconds TickPeriod() const override { return std::chrono::milliseconds(20); }
  void Tick() override;

 private:
  /** The scene session `session` of the dialogue begun by instruction `root`. */
  void RememberSession(uint64_t root, const std::string& session);
  /** Grounds the intent now if its evidence is settled; false if it must wait. */
  bool TryGround(const groundcell::IntentRecord& r);
  /** Whether to wait for a newer observation than `s`, which is past its wall-clock limit (see .cpp). */
  bool WaitForNewerObservation(const groundcell::IntentRecord& r, const groundcell::SceneSnapshot& s);
  void PublishVerdict(const groundcell::IntentRecord& r, const GroundingDecision& d, uint32_t asked);
  /** What the intent still waits for, for the log of an input that expired waiting. */
  std::string WaitingFor(const groundcell::IntentRecord& r) const;

  ServiceContext& ctx_;
  GroundingCore core_;
  AnswerWriter<groundcell::GroundedTask> grounded_;
  AnswerWriter<groundcell::GateVerdict> verdicts_;
  AnswerWriter<groundcell::SecurityEvent> security_;
  std::map<uint64_t, std::string> session_of_;  // instruction ID -> scene session
  std::deque<std::pair<uint64_t, int64_t>> session_order_;  // (root, monotonic ns when seen): kept 120 s
  SceneStore scenes_;
  DialogueQuestions questions_;
  GateInbox<groundcell::IntentRecord> pending_;
  std::vector<Subscription> subs_;
};

}  // namespace groundcell::grounding
