#include "console_core.hpp"

#include <vector>

#include "groundcell/ids.hpp"
#include "groundcell/provenance.hpp"

namespace groundcell::console {

groundcell::ApprovalDecision MakeDecision(const groundcell::ApprovalRequest& request, const std::string& console,
                                          const std::string& approver, Decision decision,
                                          const std::string& shown_sha256, const std::string& comment,
                                          int64_t now_wall_ns) {
  groundcell::ApprovalDecision d;
  d.parent_id(request.id());
  d.console(Bounded(console, 32));
  d.approver(Bounded(approver, 32));
  d.decision(decision);
  d.content_sha256(Bounded(shown_sha256, 64));
  d.comment(Bounded(comment, 256));
  d.prov(MakeProvenance(console, request.prov().root_id(), request.prov().dialogue().to_string(),
                        request.prov().versions(), request.prov().use_time_s()));
  d.prov().turn_id(request.prov().turn_id());
  d.prov().published_wall_ns(now_wall_ns);
  d.id(DeriveRecordId("approval_decision", request.id(),
                      approver + "\n" + std::to_string(static_cast<int>(decision)) + "\n" + shown_sha256));
  return d;
}

const std::vector<std::string>& DenyReasons() {
  static const std::vector<std::string> r{"wrong object",     "wrong target",       "path too close",
                                          "scene changed",    "unsafe force",       "not now",
                                          "instruction misread"};
  return r;
}

std::optional<int64_t> ScriptedDecisionTime(const ScriptedApproval& a, int64_t opened_wall_ns,
                                            int64_t expires_wall_ns) {
  if (a.decision == "timeout") return std::nullopt;
  if (a.decision == "late") return expires_wall_ns + 500'000'000;
  return opened_wall_ns + static_cast<int64_t>(a.after_s * 1e9);
}

std::string OtherHash(const std::string& hash) {
  if (hash.empty()) return "0";
  std::string h = hash;
  h.back() = h.back() == '0' ? '1' : '0';
  return h;
}

}  // namespace groundcell::console
