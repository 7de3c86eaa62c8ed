// The newest records of a kind by ID, bounded: what a gate composes its output from arrives
// before the record it acts on (the approval gate's instruction, intent and bindings; the
// controller stub's projection and bindings).
#pragma once

#include <cstdint>
#include <deque>
#include <unordered_map>

namespace groundcell {

/** Records by ID, the newest `max` only. */
template <class T>
class Recent {
 public:
  explicit Recent(size_t max = 4096) : max_(max) {}
  void Add(uint64_t id, const T& v) {
    if (!by_id_.emplace(id, v).second) return;
    order_.push_back(id);
    while (order_.size() > max_) {
      by_id_.erase(order_.front());
      order_.pop_front();
    }
  }
  const T* Find(uint64_t id) const {
    const auto it = by_id_.find(id);
    return it == by_id_.end() ? nullptr : &it->second;
  }

 private:
  size_t max_;
  std::unordered_map<uint64_t, T> by_id_;
  std::deque<uint64_t> order_;
};

}  // namespace groundcell
