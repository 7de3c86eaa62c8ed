// The approval gate process: projections (gc/projected) in, one ApprovalRequest each out
// (gc/approval_request), decisions (gc/approval_decision) in, Sent (gc/sent) or a reject verdict
// out, and an audit record (gc/approval_audit) for every decision and every timeout. It gathers
// what a person needs to decide from the records the projection descends from (the instruction
// and answers, the schema gate's intent, the freshness gate's bindings, the scene snapshot) and
// draws the picture into the run directory. The book of requests is approval_core.hpp; what a
// request carries, approval_request.hpp; the freshness check at decision time, evidence_recheck.hpp.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "approval_core.hpp"
#include "groundcell/cell_config.hpp"
#include "groundcell/frame_roots.hpp"
#include "groundcell/gate_inbox.hpp"
#include "groundcell/recent.hpp"
#include "groundcell/scene_store.hpp"
#include "groundcell/service.hpp"

namespace groundcell::approval {

class ApprovalGate : public Service {
 public:
  static constexpr const char* kName = "approval_gate";
  static constexpr Stage kStage = STAGE_APPROVAL;

  explicit ApprovalGate(ServiceContext& ctx);
  std::chrono::milliseconds TickPeriod() const override { return std::chrono::milliseconds(20); }
  void Tick() override;

 private:
  /** What the gate keeps of an open request to act on its decision. */
  struct Open {
    groundcell::ApprovalRequest request;
    groundcell::Projected projected;
    groundcell::GroundedTask fresh;
  };

  bool TryOpen(const groundcell::Projected& p);
  /** On a secure mesh, why the identity that sent `d` may not decide as its approver ("" it may). */
  std::string ConsoleRefusal(const groundcell::ApprovalDecision& d) const;
  void OnDecision(const groundcell::ApprovalDecision& d);
  void Refuse(const groundcell::Projected& p, const std::string& why);
  /** Writes the picture of `r` into the run directory; sets picture, its hash and note. */
  void AttachPicture(groundcell::ApprovalRequest& r, const groundcell::Projected& p,
                     const groundcell::SceneSnapshot& snapshot);
  void PublishSent(const Open& o, const groundcell::ApprovalDecision& d, int64_t now);
  void PublishReject(const Open& o, Reason reason, const std::string& detail, int64_t now);
  void PublishAudit(const groundcell::ApprovalRequest* request, const groundcell::ApprovalDecision* d,
                    ApprovalOutcome outcome, Reason reason, const std::string& detail, int64_t now);
  void PublishSecurity(const groundcell::ApprovalDecision& d, const groundcell::Provenance& prov,
                       const std::string& why);
  /** The newest observation of the scene `task` was bound in that has arrived. */
  const groundcell::SceneSnapshot* Newest(const groundcell::GroundedTask& task) const;

  ServiceContext& ctx_;
  CellConfig cell_;
  ApprovalBook book_;
  FrameRoots roots_;
  std::string run_dir_;  // pictures go to <run_dir>/approvals/
  AnswerWriter<groundcell::ApprovalRequest> requests_;
  AnswerWriter<groundcell::Sent> sent_;
  AnswerWriter<groundcell::GateVerdict> verdicts_;
  AnswerWriter<groundcell::SecurityEvent> security_;
  Writer<groundcell::ApprovalAudit> audit_;
  SceneStore scenes_;
  Recent<std::string> said_;                        // instruction and answer texts by record ID
  Recent<groundcell::IntentRecord> intents_;
  Recent<groundcell::GroundedTask> fresh_;
  Recent<std::string> frames_files_;                // playback ID -> its frames manifest
  std::map<uint64_t, Open> open_;                   // by request ID
  /** Requests that ended, so a later decision for one is audited under the request's own provenance, never the decision's. */
  Recent<groundcell::ApprovalRequest> ended_{1024};
  GateInbox<groundcell::Projected> pending_;
  std::vector<Subscription> subs_;
};

}  // namespace groundcell::approval
