// The approval gate's book of requests (issue "Approval, simulated execution and independent
// evaluation"; docs/architecture.md, "Approval"): plain logic, no DDS. A projection with complete
// lineage opens a request bound to the SHA-256 of the exact projected record, open until the
// cell's approval timeout. A decision sends the work only when it names an open request, carries
// that request's hash, comes from an approver the cell authorises, approves, and arrives while the
// evidence still holds; everything else ends the request closed, or, for a request already ended,
// changes nothing and is only audited.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "gc_records_fast.hpp"

namespace groundcell::approval {

/** One request for a person's decision. */
struct Request {
  uint64_t id = 0;            // the ApprovalRequest record's ID
  uint64_t projected_id = 0;  // the Projected it asks about
  uint64_t turn = 0;
  std::string content_sha256;  // of the exact projected record
  int64_t opened_wall_ns = 0;
  int64_t expires_wall_ns = 0;  // opened + the cell's approval timeout: no decision by then fails closed
};

/** A decision as the console published it (ApprovalDecision). */
struct DecisionIn {
  uint64_t id = 0;
  uint64_t request_id = 0;  // the request it names (its parent)
  std::string approver;
  Decision decision = DECISION_NONE;
  std::string content_sha256;  // the hash the console showed
  std::string console_refused;  // secure mesh: why the identity that sent it may not decide as `approver` ("" it may)
};

/** What a decision led to. */
struct Decided {
  enum class Kind {
    kSend,            // approved: the gate publishes Sent
    kDenied,          // reject(approval_denied)
    kNotAuthorized,   // reject(not_authorized) and a security event: unknown approver or another hash
    kStale,           // reject(stale_observation): the evidence no longer holds at decision time
    kLate,            // the request's timeout had passed: reject(approval_timeout), the decision audited
    kAlreadyEnded,    // the request had ended: nothing changes, the decision is audited
    kUnknownRequest,  // names no request this gate opened: a security event, no turn to end
  };
  Kind kind = Kind::kUnknownRequest;
  Reason reason = REASON_NONE;  // the turn's reject reason; REASON_NONE for kSend and for audit-only kinds
  bool security_event = false;
  bool ends_turn = false;       // whether this is the turn's outcome
  std::optional<Request> request;
  std::string detail;
};

class ApprovalBook {
 public:
  /** `approvers`: the names the cell authorises; `timeout_s`: its approval timeout. */
  ApprovalBook(std::set<std::string> approvers, double timeout_s);

  /** Opens the request for projection `projected_id` (hash `content_sha256`) of turn `turn` at `now_wall_ns`. */
  Request Open(uint64_t projected_id, uint64_t turn, const std::string& content_sha256, int64_t now_wall_ns);

  /**
   * Judges decision `d` at `now_wall_ns`. `stale`: why the request's evidence no longer holds
   * (a newer observation moved a bound entity, or its age passed the limit while the person
   * decided), as the gate found it just now; empty when it holds.
   */
  Decided Decide(const DecisionIn& d, const std::string& stale, int64_t now_wall_ns);

  /** Requests whose timeout has passed with no decision: each ends in reject(approval_timeout). */
  std::vector<Request> TakeExpired(int64_t now_wall_ns);

  size_t open() const { return open_.size(); }

 private:
  void End(uint64_t request, int64_t now_wall_ns);

  std::set<std::string> approvers_;
  int64_t timeout_ns_;
  std::map<uint64_t, Request> open_;
  std::map<uint64_t, Request> ended_;                // kept so a later decision is told apart and audited
  std::deque<std::pair<uint64_t, int64_t>> ended_order_;  // (request, wall ns when it ended)
};

}  // namespace groundcell::approval
