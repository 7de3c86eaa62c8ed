// Admission control at the entry of the trusted path (docs/architecture.md, "Overload"): the
// schema gate lets at most a fixed number of turns past it at once. A turn is in flight from the
// intent the schema gate publishes for it until its outcome is seen (a verdict, or the record of
// the deployed path's last stage) or its deadline passes. Beyond the limit a turn is refused at
// once with reject(overloaded), so that what is admitted meets its deadlines instead of every
// turn queueing until all of them miss.
#pragma once

#include <cstdint>
#include <iterator>
#include <unordered_map>

namespace groundcell::schema {

class Admission {
 public:
  explicit Admission(size_t max_in_flight) : max_(max_in_flight) {}

  /**
   * Whether turn `turn` (deadline `deadline_wall_ns`) may go past the gate at `now_wall_ns`; if
   * so it is in flight until Ended or its deadline (plus `grace_ns`) passes. A turn already in
   * flight is admitted again.
   */
  bool Admit(uint64_t turn, int64_t deadline_wall_ns, int64_t now_wall_ns, int64_t grace_ns) {
    if (in_flight_.count(turn) != 0) return true;
    if (in_flight_.size() >= max_) {
      for (auto it = in_flight_.begin(); it != in_flight_.end();) {
        it = now_wall_ns > it->second + grace_ns ? in_flight_.erase(it) : std::next(it);
      }
    }
    if (in_flight_.size() >= max_) return false;
    in_flight_.emplace(turn, deadline_wall_ns);
    return true;
  }
  /** Turn `turn` has its outcome. */
  void Ended(uint64_t turn) { in_flight_.erase(turn); }

  size_t in_flight() const { return in_flight_.size(); }
  size_t max() const { return max_; }

 private:
  size_t max_;
  std::unordered_map<uint64_t, int64_t> in_flight_;  // turn -> its deadline
};

}  // namespace groundcell::schema
