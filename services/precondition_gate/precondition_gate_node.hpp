// The precondition gate process: fresh grounded tasks (gc/fresh) in, skill-call proposals
// (gc/proposal) or verdicts out. Preconditions are decided against the newest scene snapshot
// that arrived by the task's use time; the gate waits (bounded) until no later frame could still
// arrive by then. Input whose lineage does not show every upstream gate is rejected, never judged.
#pragma once

#include "groundcell/gate_inbox.hpp"
#include "groundcell/scene_store.hpp"
#include "groundcell/service.hpp"
#include "precondition_gate_core.hpp"

namespace groundcell::precondition {

class PreconditionGate : public Service {
 public:
  static constexpr const char* kName = "precondition_gate";
  static constexpr Stage kStage = STAGE_PRECONDITION;

  explicit PreconditionGate(ServiceContext& ctx);
  std::chrono::milliseconds TickPeriod() const override { return std::chrono::milliseconds(20); }
  void Tick() override;

 private:
  bool TryJudge(const groundcell::GroundedTask& t);
  void PublishVerdict(const groundcell::GroundedTask& t, Outcome outcome, Reason reason, const std::string& detail,
                      const std::vector<std::string>& unsatisfied, const std::vector<std::string>& conflict);

  ServiceContext& ctx_;
  PreconditionCore core_;
  AnswerWriter<groundcell::Proposal> proposals_;
  AnswerWriter<groundcell::GateVerdict> verdicts_;
  AnswerWriter<groundcell::SecurityEvent> security_;
  SceneStore scenes_;
  GateInbox<groundcell::GroundedTask> pending_;
  std::vector<Subscription> subs_;
};

}  // namespace groundcell::precondition
