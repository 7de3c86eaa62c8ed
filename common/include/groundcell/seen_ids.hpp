// Remembers the last N record IDs a reader handled, so a record delivered again (transient-local
// replay after a late match or a restart) is processed once.
#pragma once

#include <cstdint>
#include <deque>
#include <unordered_set>

namespace groundcell {

class SeenIds {
 public:
  explicit SeenIds(size_t capacity = 20000) : capacity_(capacity) {}
  /** True the first time `id` is offered, false for a repeat. */
  bool Insert(uint64_t id) {
    if (!set_.insert(id).second) return false;
    order_.push_back(id);
    if (order_.size() > capacity_) {
      set_.erase(order_.front());
      order_.pop_front();
    }
    return true;
  }

 private:
  size_t capacity_;
  std::unordered_set<uint64_t> set_;
  std::deque<uint64_t> order_;
};

}  // namespace groundcell
