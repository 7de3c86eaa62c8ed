// How many clarification questions each dialogue has had, counted over every gate's clarify
// verdicts (by verdict ID, so a replayed verdict is not counted twice). Bounded: the oldest
// dialogues are forgotten first.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <set>
#include <string>

namespace groundcell {

class DialogueQuestions {
 public:
  explicit DialogueQuestions(size_t max_dialogues = 20000) : max_(max_dialogues) {}

  void Count(const std::string& dialogue, uint64_t verdict_id) {
    auto it = asked_.find(dialogue);
    if (it == asked_.end()) {
      it = asked_.emplace(dialogue, std::set<uint64_t>{}).first;
      order_.push_back(dialogue);
      if (order_.size() > max_) {
        asked_.erase(order_.front());
        order_.pop_front();
      }
    }
    it->second.insert(verdict_id);
  }

  uint32_t Asked(const std::string& dialogue) const {
    const auto it = asked_.find(dialogue);
    return it == asked_.end() ? 0 : static_cast<uint32_t>(it->second.size());
  }

 private:
  size_t max_;
  std::map<std::string, std::set<uint64_t>> asked_;
  std::deque<std::string> order_;
};

}  // namespace groundcell
