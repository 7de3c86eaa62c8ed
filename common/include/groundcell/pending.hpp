// Records a gate received but cannot judge yet, because evidence it needs (its instruction
// record, a scene snapshot, a later frame that could still arrive by the use time) is not in.
// Each waits at most until its own expiry on the wall clock (prov.expires_wall_ns: the budget of
// the gate's stage, docs/architecture.md "Deadlines"); a record that expires, on arrival or while
// waiting, is handed to `expired` (the gate refuses it with deadline_missed) and is never judged
// with half its evidence. Nothing waits for ever and nothing is dropped.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <utility>

#include "groundcell/clock.hpp"

namespace groundcell {

template <typename T>
class Pending {
 public:
  /** judge(record) returns false while the record cannot be judged yet. */
  using Judge = std::function<bool(const T&)>;
  /** expired(record): its expiry passed before it could be judged. */
  using Expire = std::function<void(const T&)>;

  /** `fallback_ns`: how long a record without an expiry of its own may wait. */
  Pending(Judge judge, Expire expired, int64_t fallback_ns)
      : judge_(std::move(judge)), expired_(std::move(expired)), fallback_ns_(fallback_ns) {}

  /** Judges a new record now, refuses it if it has already expired, or keeps it until its expiry. */
  void Offer(const T& record) {
    const int64_t now = WallNowNs();
    const int64_t expires = ExpiryOf(record, now);
    if (now >= expires) {
      expired_(record);
    } else if (!judge_(record)) {
      waiting_.push_back({record, expires, MonotonicNowNs()});
    }
  }

  /** Tries every kept record again (new evidence came in, or time passed); refuses those past their expiry. */
  void Retry() {
    const int64_t now = WallNowNs();
    auto waiting = std::move(waiting_);
    waiting_.clear();
    for (Waiting& w : waiting) {
      if (now >= w.expires_wall_ns) {
        expired_(w.record);
      } else if (!judge_(w.record)) {
        waiting_.push_back(std::move(w));
      }
    }
  }

  size_t size() const { return waiting_.size(); }
  /** Monotonic time since which the oldest kept record has waited; 0 when none waits. */
  int64_t oldest_since_ns() const { return waiting_.empty() ? 0 : waiting_.front().since_ns; }

 private:
  struct Waiting {
    T record;
    int64_t expires_wall_ns;
    int64_t since_ns;
  };
  int64_t ExpiryOf(const T& record, int64_t now) const {
    const int64_t e = record.prov().expires_wall_ns();
    return e > 0 ? e : now + fallback_ns_;
  }

  Judge judge_;
  Expire expired_;
  int64_t fallback_ns_;
  std::deque<Waiting> waiting_;
};

}  // namespace groundcell
