#include "inflight_core.hpp"

#include <algorithm>

#include "groundcell/deadlines.hpp"

namespace groundcell::watchdog {

namespace {
/** How long an ended turn is remembered: longer than any record of it can still arrive (verdicts: 30 s). */
constexpr int64_t kEndedHorizonNs = 60'000'000'000;
/** A turn's own reading delay is waited for up to this long: past it, the turn is closed late all the same. */
constexpr int64_t kMaxReadLateNs = 5'000'000'000;
}  // namespace

void InflightCore::Forget(uint64_t turn, int64_t now_wall_ns) {
  turns_.erase(turn);
  if (closed_.insert(turn).second) closed_order_.emplace_back(turn, now_wall_ns);
  while (!closed_order_.empty() && (closed_order_.size() > max_turns_ ||
                                    now_wall_ns - closed_order_.front().second > kEndedHorizonNs)) {
    closed_.erase(closed_order_.front().first);
    closed_order_.pop_front();
  }
}

void InflightCore::OnRecord(std::string_view topic, uint64_t id, const groundcell::Provenance& prov,
                            const std::vector<groundcell::GatePass>& lineage, int64_t now_wall_ns,
                            int64_t read_late_ns) {
  const uint64_t turn = prov.turn_id();
  if (turn == 0 || closed_.count(turn) != 0) return;  // a record from before deadlines, or of an ended turn
  const Stage next = ConsumerOf(topic);
  if (next == STAGE_NONE || next > terminal_) {  // the path's terminal record: the turn is over
    Forget(turn, now_wall_ns);
    return;
  }
  auto it = turns_.find(turn);
  if (it == turns_.end()) {
    if (turns_.size() >= max_turns_) return;  // bounded: the gates' own expiry checks still close it
    it = turns_.emplace(turn, Turn{}).first;
  } else if (PathPosition(topic) <= it->second.position) {
    return;  // an earlier stage's record arriving late: the turn is already further on
  }
  Turn& t = it->second;
  t.read_late_ns = std::max(t.read_late_ns, std::clamp<int64_t>(read_late_ns, 0, kMaxReadLateNs));
  t.position = PathPosition(topic);
  t.held.waiting_on = next;
  t.held.topic = std::string(topic);
  t.held.record = id;
  t.held.prov = prov;
  t.held.lineage = lineage;
  // a record without its own expiry is held to the turn's deadline (or to one budget from now)
  t.expires_wall_ns = prov.expires_wall_ns() > 0 ? prov.expires_wall_ns() : prov.deadline_wall_ns();
  if (t.expires_wall_ns == 0) t.expires_wall_ns = now_wall_ns + 2'000'000'000;
}

void InflightCore::OnVerdict(const groundcell::Provenance& prov, int64_t now_wall_ns) {
  if (prov.turn_id() != 0) Forget(prov.turn_id(), now_wall_ns);
}

std::vector<InflightCore::Due> InflightCore::TakeDue(int64_t now_wall_ns, int64_t grace_ns, size_t max,
                                                     const HoldUntil& hold_until) {
  std::vector<Due> due;
  for (const auto& [turn, t] : turns_) {
    if (due.size() >= max) break;
    if (now_wall_ns < t.expires_wall_ns + grace_ns + t.read_late_ns) continue;
    const int64_t deadline = t.held.prov.deadline_wall_ns();
    const int64_t hold = hold_until ? hold_until(t.held.waiting_on) : 0;
    if (now_wall_ns < hold && (deadline == 0 || now_wall_ns < deadline + grace_ns)) continue;
    due.push_back(t.held);
    // a record without its own expiry was held to the turn's deadline: say that one
    if (due.back().prov.expires_wall_ns() == 0) due.back().prov.expires_wall_ns(t.expires_wall_ns);
  }
  for (const Due& d : due) Forget(d.prov.turn_id(), now_wall_ns);
  return due;
}

}  // namespace groundcell::watchdog
