#include "approval_core.hpp"

#include <utility>

#include "groundcell/ids.hpp"

namespace groundcell::approval {

namespace {

/** An ended request is remembered this long after it ended, to tell a late decision from a forged one. */
constexpr int64_t kEndedKeptNs = 600'000'000'000;
constexpr size_t kEndedKeptMax = 20000;

}  // namespace

ApprovalBook::ApprovalBook(std::set<std::string> approvers, double timeout_s)
    : approvers_(std::move(approvers)), timeout_ns_(static_cast<int64_t>(timeout_s * 1e9)) {}

Request ApprovalBook::Open(uint64_t projected_id, uint64_t turn, const std::string& content_sha256,
                           int64_t now_wall_ns) {
  Request r;
  r.id = DeriveRecordId("approval_request", projected_id, content_sha256);
  r.projected_id = projected_id;
  r.turn = turn;
  r.content_sha256 = content_sha256;
  r.opened_wall_ns = now_wall_ns;
  r.expires_wall_ns = now_wall_ns + timeout_ns_;
  if (ended_.count(r.id) == 0) open_.emplace(r.id, r);  // the same projection again (a repeat) opens nothing new
  return open_.count(r.id) != 0 ? open_.at(r.id) : ended_.at(r.id);
}

Decided ApprovalBook::Decide(const DecisionIn& d, const std::string& stale, int64_t now_wall_ns) {
  Decided out;
  const auto ended = ended_.find(d.request_id);
  if (ended != ended_.end()) {
    out.kind = Decided::Kind::kAlreadyEnded;
    out.request = ended->second;
    out.detail = "request " + HexU64(d.request_id) + " had already ended; decision " + HexU64(d.id) + " by '" +
                 d.approver + "' changes nothing";
    return out;
  }
  const auto it = open_.find(d.request_id);
  if (it == open_.end()) {
    out.kind = Decided::Kind::kUnknownRequest;
    out.security_event = true;
    out.detail = "decision " + HexU64(d.id) + " by '" + d.approver + "' names request " + HexU64(d.request_id) +
                 ", which this gate never opened";
    return out;
  }
  const Request r = it->second;
  out.request = r;
  out.ends_turn = true;
  if (approvers_.count(d.approver) == 0) {
    out.kind = Decided::Kind::kNotAuthorized;
    out.reason = REASON_NOT_AUTHORIZED;
    out.security_event = true;
    out.detail = "'" + d.approver + "' is not an approver of this cell";
  } else if (!d.console_refused.empty()) {
    out.kind = Decided::Kind::kNotAuthorized;
    out.reason = REASON_NOT_AUTHORIZED;
    out.security_event = true;
    out.detail = "a decision as '" + d.approver + "': " + d.console_refused;
  } else if (d.content_sha256 != r.content_sha256) {
    out.kind = Decided::Kind::kNotAuthorized;
    out.reason = REASON_NOT_AUTHORIZED;
    out.security_event = true;
    out.detail = "the decision is for content " + d.content_sha256 + ", the request is for " + r.content_sha256 +
                 ": not what was shown for approval";
  } else if (now_wall_ns > r.expires_wall_ns) {
    out.kind = Decided::Kind::kLate;
    out.reason = REASON_APPROVAL_TIMEOUT;
    out.detail = "decided " + std::to_string((now_wall_ns - r.expires_wall_ns) / 1'000'000) +
                 " ms after the request's timeout: failed closed";
  } else if (d.decision == DECISION_DENY) {
    out.kind = Decided::Kind::kDenied;
    out.reason = REASON_APPROVAL_DENIED;
    out.detail = "denied by '" + d.approver + "'";
  } else if (d.decision != DECISION_APPROVE) {
    out.kind = Decided::Kind::kNotAuthorized;
    out.reason = REASON_NOT_AUTHORIZED;
    out.security_event = true;
    out.detail = "the decision is neither approve nor deny";
  } else if (!stale.empty()) {
    out.kind = Decided::Kind::kStale;
    out.reason = REASON_STALE_OBSERVATION;
    out.detail = "approved by '" + d.approver + "', but the evidence no longer holds: " + stale;
  } else {
    out.kind = Decided::Kind::kSend;
    out.detail = "approved by '" + d.approver + "'";
  }
  End(r.id, now_wall_ns);
  return out;
}

std::vector<Request> ApprovalBook::TakeExpired(int64_t now_wall_ns) {
  std::vector<Request> out;
  for (const auto& [id, r] : open_) {
    if (now_wall_ns > r.expires_wall_ns) out.push_back(r);
  }
  for (const Request& r : out) End(r.id, now_wall_ns);
  return out;
}

void ApprovalBook::End(uint64_t request, int64_t now_wall_ns) {
  const auto it = open_.find(request);
  if (it == open_.end()) return;
  ended_.emplace(request, it->second);
  ended_order_.emplace_back(request, now_wall_ns);
  open_.erase(it);
  while (!ended_order_.empty() &&
         (ended_order_.size() > kEndedKeptMax || now_wall_ns - ended_order_.front().second > kEndedKeptNs)) {
    ended_.erase(ended_order_.front().first);
    ended_order_.pop_front();
  }
}

}  // namespace groundcell::approval
