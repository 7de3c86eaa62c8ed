// Remembers the record IDs a reader handled for a while, so a record delivered again
// (transient-local replay after a late match or a restart) is processed once. Pruned by age:
// an ID is kept for `horizon` (longer than any topic's LIFESPAN, so nothing that can still be
// delivered is forgotten), and at most `max_ids` are kept whatever the rate (the oldest go first),
// so the memory is bounded under any load.
#pragma once

#include <cstdint>
#include <deque>
#include <unordered_set>
#include <utility>

#include "groundcell/clock.hpp"

namespace groundcell {

class SeenIds {
 public:
  static constexpr int64_t kDefaultHorizonNs = 60'000'000'000;  // verdicts live 30 s in history
  explicit SeenIds(int64_t horizon_ns = kDefaultHorizonNs, size_t max_ids = 200000)
      : horizon_ns_(horizon_ns), max_ids_(max_ids) {}
  /** True the first time `id` is offered (at monotonic `now_ns`), false for a repeat. */
  bool Insert(uint64_t id, int64_t now_ns = MonotonicNowNs()) {
    while (!order_.empty() && (now_ns - order_.front().second > horizon_ns_ || order_.size() >= max_ids_)) {
      set_.erase(order_.front().first);
      order_.pop_front();
    }
    if (!set_.insert(id).second) return false;
    order_.emplace_back(id, now_ns);
    return true;
  }
  size_t size() const { return set_.size(); }

 private:
  int64_t horizon_ns_;
  size_t max_ids_;
  std::unordered_set<uint64_t> set_;
  std::deque<std::pair<uint64_t, int64_t>> order_;
};

}  // namespace groundcell
