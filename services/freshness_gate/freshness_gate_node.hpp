// The freshness gate process: grounded tasks (gc/grounded) in, fresh tasks (gc/fresh) or
// stale_observation verdicts out. It waits (bounded) until every snapshot observed by the task's
// use time is in, so an observation that arrived too late for grounding still counts here.
#pragma once

#include "freshness_gate_core.hpp"
#include "groundcell/gate_inbox.hpp"
#include "groundcell/scene_store.hpp"
#include "groundcell/service.hpp"

namespace groundcell::freshness {

class FreshnessGate : public Service {
 public:
  static constexpr const char* kName = "freshness_gate";
  static constexpr Stage kStage = STAGE_FRESHNESS;

  explicit FreshnessGate(ServiceContext& ctx);
  std::chrono::milliseconds TickPeriod() const override { return std::chrono::milliseconds(20); }
  void Tick() override;

 private:
  bool TryJudge(const groundcell::GroundedTask& t);
  void PublishReject(const groundcell::GroundedTask& t, const FreshnessDecision& d);

  ServiceContext& ctx_;
  FreshnessCore core_;
  AnswerWriter<groundcell::GroundedTask> fresh_;
  AnswerWriter<groundcell::GateVerdict> verdicts_;
  AnswerWriter<groundcell::SecurityEvent> security_;
  SceneStore scenes_;
  GateInbox<groundcell::GroundedTask> pending_;
  std::vector<Subscription> subs_;
};

}  // namespace groundcell::freshness
