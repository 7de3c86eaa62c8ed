// What every approval console shares, without DDS (issue "Approval, simulated execution and
// independent evaluation", item 2): the decision record a console publishes for a request, and
// the scripted console's policy (a suite case's `approve:`), so that the scripted and the web
// console decide through the same record on the same topic.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "gc_records_fast.hpp"

namespace groundcell::console {

/**
 * The decision `approver` takes at console `console` on `request`, bound to the content hash
 * `shown_sha256` (what the console showed: the request's own hash, unless a test forges one).
 * Its ID depends on the request, approver, decision and hash only, so a replayed run decides
 * with the same IDs; its provenance is the request's turn and dialogue.
 */
groundcell::ApprovalDecision MakeDecision(const groundcell::ApprovalRequest& request, const std::string& console,
                                          const std::string& approver, Decision decision,
                                          const std::string& shown_sha256, const std::string& comment,
                                          int64_t now_wall_ns);

/** A scripted console's instruction for one case (suite `approve:`, docs/formats/suite.md). */
struct ScriptedApproval {
  /** approve | deny | timeout (never decide) | wrong_hash (approve another hash) | late (approve after the timeout) */
  std::string decision = "approve";
  double after_s = 0;       // the decision comes this long after the request (a person reviewing)
  std::string scene;        // a scene directory observed again during the review, before the decision ("": none)
  std::string approver;     // who decides ("": the console's own approver)
  std::string deny_reason;  // deny: the reason from the console's closed list
};

/** The reasons a person may give for a deny (the web console's closed list; the scripted console uses them too). */
const std::vector<std::string>& DenyReasons();

/**
 * When a scripted console acts on a request opened at `opened_wall_ns` that expires at
 * `expires_wall_ns`: after `after_s` for approve, deny and wrong_hash; half a second past the
 * expiry for late; never (nullopt) for timeout.
 */
std::optional<int64_t> ScriptedDecisionTime(const ScriptedApproval& a, int64_t opened_wall_ns, int64_t expires_wall_ns);

/** `hash` with its last hex digit changed: a decision for content nobody was shown. */
std::string OtherHash(const std::string& hash);

}  // namespace groundcell::console
