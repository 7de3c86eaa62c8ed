// The geometry gate process: proposals (gc/proposal) in, projections (gc/projected) or verdicts
// out. The scene is the newest snapshot of the proposal's session that arrived by its use time
// (waited for, bounded, like the gates before it). A proposal whose lineage does not show every
// upstream gate, or whose content no longer matches its content hash, is refused.
#pragma once

#include "geometry_gate_core.hpp"
#include "projection_cache.hpp"
#include "groundcell/gate_inbox.hpp"
#include "groundcell/scene_store.hpp"
#include "groundcell/service.hpp"

namespace groundcell::geometry {

class GeometryGate : public Service {
 public:
  static constexpr const char* kName = "geometry_gate";
  static constexpr Stage kStage = STAGE_GEOMETRY;

  explicit GeometryGate(ServiceContext& ctx);
  std::chrono::milliseconds TickPeriod() const override { return std::chrono::milliseconds(20); }
  void Tick() override;

 private:
  bool TryProject(const groundcell::Proposal& p);
  void Refuse(const groundcell::Proposal& p, const std::string& why);
  void PublishVerdict(const groundcell::Proposal& p, Reason reason, const std::string& detail,
                      const std::optional<Eigen::Isometry3d>& pose, const std::string& pair);

  ServiceContext& ctx_;
  GeometryCore core_;
  AnswerWriter<groundcell::Projected> projected_;
  AnswerWriter<groundcell::GateVerdict> verdicts_;
  AnswerWriter<groundcell::SecurityEvent> security_;
  SceneStore scenes_;
  GateInbox<groundcell::Proposal> pending_;
  ProjectionCache cache_;  // --param projection_cache=N decisions kept (0: every proposal planned)
  std::vector<Subscription> subs_;
};

}  // namespace groundcell::geometry
