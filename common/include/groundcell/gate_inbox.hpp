// A gate's inputs that wait for evidence (Pending), with what every gate does around them: the
// heartbeat learns how many wait and since when, and an input whose expiry passes before it
// could be judged is refused with reject(deadline_missed) (docs/architecture.md, "Deadlines").
#pragma once

#include <string>

#include "gc_records_fast.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/deadlines.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/pending.hpp"
#include "groundcell/service.hpp"

namespace groundcell {

/**
 * Refuses `record` (an input with a lineage: intent, grounded task, proposal) whose expiry passed
 * while `stage` held it, `what` saying what the gate was doing: reject(deadline_missed), unless
 * the turn is the watchdog's to close: the grace after the expiry is over, or the input was
 * published before this process started (it waited on a run that was lost).
 */
template <class T, class VerdictWriter>
void RefuseExpired(ServiceContext& ctx, VerdictWriter& verdicts, Stage stage, const T& record,
                   const std::string& what) {
  const int64_t now = WallNowNs();
  ctx.progress().Expired();
  ctx.progress().Processed();
  // a record whose lineage is not whole gets no verdict, or a forged one could close a real turn
  if (const std::string bad = ctx.lineage().CheckRecord(record, stage, LineageParentOf(record)); !bad.empty()) {
    ctx.log().warn("expired {} {} dropped without a verdict: its lineage is not whole ({})",
                   idl::RecordTypeOf<T>().name, HexU64(record.id()), bad);
    return;
  }
  const std::string why = std::string(idl::RecordTypeOf<T>().name) + " " + HexU64(record.id()) + " " +
                          ExpiredDetail(record.prov(), now) + "; " + what;
  if (LeftToWatchdog(record.prov(), now)) {
    ctx.log().warn("expired, left to the watchdog to close: {}", why);
    return;
  }
  if (ctx.PublishedBeforeThisRun(record.prov().published_wall_ns())) {
    ctx.log().warn("expired, published before this process started: left to the watchdog to close: {}", why);
    return;
  }
  ctx.log().warn("deadline_missed: {}", why);
  verdicts.Write(
      MakeDeadlineVerdict(ctx.name(), stage, record.id(), record.prov(), record.lineage(), REASON_DEADLINE_MISSED, why, now));
}

template <class T>
class GateInbox {
 public:
  /** `judge` as Pending's; `refuse` is called for an input that expired; `fallback_s`: the wait of an input with no expiry. */
  GateInbox(ServiceContext& ctx, typename Pending<T>::Judge judge, typename Pending<T>::Expire refuse, double fallback_s)
      : ctx_(ctx), pending_(std::move(judge), std::move(refuse), static_cast<int64_t>(fallback_s * 1e9)) {}

  /** A new input: judged now, refused if already expired, or kept. */
  void Offer(const T& record) {
    pending_.Offer(record);
    Report();
  }
  /** Evidence came in or time passed: every kept input is tried again. */
  void Retry() {
    pending_.Retry();
    Report();
  }

 private:
  void Report() { ctx_.progress().SetPending(pending_.size(), pending_.oldest_since_ns()); }

  ServiceContext& ctx_;
  Pending<T> pending_;
};

}  // namespace groundcell
