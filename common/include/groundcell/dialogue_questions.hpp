// How many clarification questions each dialogue has had, counted over every gate's clarify
// verdicts (by verdict ID, so a replayed verdict is not counted twice), and which of them had an
// answer judged, so a question still open is known. Bounded by age and by
// count: a dialogue is forgotten 2 minutes after its first question (as the proposer forgets it),
// and at most `max_dialogues` are kept, the oldest forgotten first.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "groundcell/clock.hpp"

namespace groundcell {

class DialogueQuestions {
 public:
  static constexpr int64_t kHorizonNs = 120'000'000'000;
  explicit DialogueQuestions(size_t max_dialogues = 20000) : max_(max_dialogues) {}

  void Count(const std::string& dialogue, uint64_t verdict_id, int64_t now_ns = MonotonicNowNs()) {
    while (!order_.empty() && (order_.size() >= max_ || now_ns - order_.front().second > kHorizonNs)) {
      asked_.erase(order_.front().first);
      answered_.erase(order_.front().first);
      order_.pop_front();
    }
    auto it = asked_.find(dialogue);
    if (it == asked_.end()) {
      it = asked_.emplace(dialogue, std::set<uint64_t>{}).first;
      order_.emplace_back(dialogue, now_ns);
    }
    it->second.insert(verdict_id);
  }

  /** Whether `verdict_id` is a question asked in `dialogue` (not yet forgotten) with no answer judged. */
  bool Open(const std::string& dialogue, uint64_t verdict_id) const {
    const auto it = asked_.find(dialogue);
    if (it == asked_.end() || it->second.count(verdict_id) == 0) return false;
    const auto a = answered_.find(dialogue);
    return a == answered_.end() || a->second.count(verdict_id) == 0;
  }
  /** An answer to question `verdict_id` of `dialogue` was judged. */
  void Answered(const std::string& dialogue, uint64_t verdict_id) {
    if (asked_.count(dialogue) != 0) answered_[dialogue].insert(verdict_id);
  }

  uint32_t Asked(const std::string& dialogue) const {
    const auto it = asked_.find(dialogue);
    return it == asked_.end() ? 0 : static_cast<uint32_t>(it->second.size());
  }

 private:
  size_t max_;
  std::map<std::string, std::set<uint64_t>> asked_;
  std::map<std::string, std::set<uint64_t>> answered_;  // questions of each dialogue with an answer judged
  std::deque<std::pair<std::string, int64_t>> order_;  // (dialogue, monotonic ns of its first question)
};

}  // namespace groundcell
