// Records a gate received but cannot judge yet, because evidence it needs (a scene snapshot, a
// later frame that could still arrive by the use time) is not in. Each waits until a deadline;
// then the gate judges it with what it has ("forced"), so nothing waits for ever and nothing is
// dropped.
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
  /** judge(record, forced) returns false while the record cannot be judged yet. */
  using Judge = std::function<bool(const T&, bool forced)>;

  Pending(int64_t wait_ns, Judge judge) : wait_ns_(wait_ns), judge_(std::move(judge)) {}

  /** Judges a new record now, or keeps it until its deadline. */
  void Offer(const T& record) {
    if (!judge_(record, false)) waiting_.push_back({record, MonotonicNowNs() + wait_ns_});
  }

  /** Tries every kept record again (new evidence came in, or time passed); `expire` forces those past their deadline. */
  void Retry(bool expire) {
    const int64_t now = MonotonicNowNs();
    auto waiting = std::move(waiting_);
    waiting_.clear();
    for (Waiting& w : waiting) {
      if (!judge_(w.record, expire && now >= w.deadline_ns)) waiting_.push_back(std::move(w));
    }
  }

  size_t size() const { return waiting_.size(); }

 private:
  struct Waiting {
    T record;
    int64_t deadline_ns;
  };
  int64_t wait_ns_;
  Judge judge_;
  std::deque<Waiting> waiting_;
};

}  // namespace groundcell
