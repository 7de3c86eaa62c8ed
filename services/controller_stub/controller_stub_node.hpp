// The controller stub process (never a driver): approved work (gc/sent) in, Execution records
// out (gc/executed: accepted, then one per skill step, then executed or failed), or a refusal
// (Execution refused, reject(not_authorized) on gc/verdict and a security event) for a Sent that
// is not exactly an approved projection of an allowlisted chain. The admission rules are
// controller_core.hpp, the simulation simulation.hpp.
#pragma once

#include "arm_model.hpp"
#include "controller_core.hpp"
#include "groundcell/cell_config.hpp"
#include "groundcell/gate_inbox.hpp"
#include "groundcell/recent.hpp"
#include "groundcell/scene_store.hpp"
#include "groundcell/service.hpp"
#include "simulation.hpp"

namespace groundcell::controller {

class ControllerStub : public Service {
 public:
  static constexpr const char* kName = "controller_stub";
  static constexpr Stage kStage = STAGE_CONTROLLER;

  explicit ControllerStub(ServiceContext& ctx);
  std::chrono::milliseconds TickPeriod() const override { return std::chrono::milliseconds(20); }
  void Tick() override;

 private:
  bool TryExecute(const groundcell::Sent& s);
  void Refuse(const groundcell::Sent& s, const std::string& why);
  groundcell::Execution Record(const groundcell::Sent& s, uint64_t parent, ExecState state, bool final,
                               int64_t now) const;

  ServiceContext& ctx_;
  CellConfig cell_;
  skills::SkillLibrary library_;
  geometry::ArmModel arm_;
  AnswerWriter<groundcell::Execution> executed_;
  AnswerWriter<groundcell::GateVerdict> verdicts_;
  AnswerWriter<groundcell::SecurityEvent> security_;
  SceneStore scenes_;
  Recent<groundcell::Projected> projected_;
  Recent<groundcell::GroundedTask> fresh_;
  uint64_t calls_ = 0;  // every skill call this process made
  GateInbox<groundcell::Sent> pending_;
  std::vector<Subscription> subs_;
};

}  // namespace groundcell::controller
