// The scene snapshots a gate has received, by session (SceneSnapshot.scene), in frame order.
// Snapshots of one session come in frame order with non-decreasing event and arrival times, so
// a gate can tell when no frame it has not yet received could change its answer ("settled").
#pragma once

#include <deque>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "gc_records_fast.hpp"

namespace groundcell {

class SceneStore {
 public:
  explicit SceneStore(size_t max_sessions = 512) : max_sessions_(max_sessions) {}

  /**
   * Keeps a snapshot; a repeat (same session and frame) is ignored. A snapshot of a later playback
   * of the session (another playback_id, observed later on the wall clock: the recording seen
   * again, as a live camera sees the scene again) replaces every frame of the earlier one; until
   * that playback is complete the session is not settled. Returns false for a repeat or for an
   * earlier playback arriving late.
   */
  bool Add(const groundcell::SceneSnapshot& s);

  struct Lookup {
    const groundcell::SceneSnapshot* snapshot = nullptr;  // newest that arrived by the use time
    bool settled = false;                                 // no frame still to come could have arrived by the use time
  };
  /** The newest snapshot of `session` whose arrival time is at or before `use_time_s`. */
  Lookup LatestArrived(const std::string& session, double use_time_s) const;

  /** Every snapshot of `session` observed (event time) at or before `use_time_s`, and whether that list is settled. */
  std::vector<const groundcell::SceneSnapshot*> ObservedBy(const std::string& session, double use_time_s,
                                                           bool* settled) const;

  bool Has(const std::string& session) const { return sessions_.count(session) != 0; }

  /** What has arrived of `session`, for a gate to say what it waited for: "3 of 4 frames of scene session 'x'". */
  std::string Progress(const std::string& session) const;

  /**
   * A kept snapshot by its record ID, also one a later playback replaced (the last 256 of those:
   * a task bound to it is still judged against it); nullptr if unknown or forgotten.
   */
  const groundcell::SceneSnapshot* ById(uint64_t id) const;

 private:
  /** Frames 0..n-1 all present; returns n. */
  static size_t Contiguous(const std::map<uint32_t, groundcell::SceneSnapshot>& frames);

  size_t max_sessions_;
  std::map<std::string, std::map<uint32_t, groundcell::SceneSnapshot>> sessions_;
  std::deque<std::string> order_;
  std::map<uint64_t, std::pair<std::string, uint32_t>> by_id_;  // record ID -> session, frame
  std::unordered_map<uint64_t, groundcell::SceneSnapshot> retired_;  // replaced by a later playback
  std::deque<uint64_t> retired_order_;
};

}  // namespace groundcell
