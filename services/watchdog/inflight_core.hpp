// Turns in flight, without DDS (docs/architecture.md, "Deadlines"): for every turn the furthest
// record seen, the stage that must answer it and by when (the record's expiry). A turn ends with
// a verdict or with a record of the path's terminal stage; a turn whose stage did not answer by
// the expiry (plus a grace for the gate's own deadline_missed to arrive) is due to be closed by
// the watchdog: deadline_missed, or gate_unavailable when that stage's service is lost.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <utility>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "gcidl_fast/pipeline.h"

namespace groundcell::watchdog {

class InflightCore {
 public:
  /** `terminal`: the furthest deployed stage, whose output ends a turn (e.g. geometry -> gc/projected). */
  explicit InflightCore(Stage terminal, size_t max_turns = 50000) : terminal_(terminal), max_turns_(max_turns) {}

  /**
   * A record of `topic` (instruction, answer or a pipeline topic) with its provenance and lineage;
   * `read_late_ns`: how long it took from its write to this watchdog (the DDS source timestamp).
   */
  void OnRecord(std::string_view topic, uint64_t id, const groundcell::Provenance& prov,
                const std::vector<groundcell::GatePass>& lineage, int64_t now_wall_ns, int64_t read_late_ns = 0);
  /** A verdict: its turn is over. */
  void OnVerdict(const groundcell::Provenance& prov, int64_t now_wall_ns);

  /** A turn whose holder did not answer in time. */
  struct Due {
    Stage waiting_on = STAGE_NONE;  // the stage that had to answer
    std::string topic;              // where its record was
    uint64_t record = 0;            // the record it held
    groundcell::Provenance prov;    // that record's provenance (turn, deadline, expiry)
    std::vector<groundcell::GatePass> lineage;
  };
  /**
   * Turns whose expiry passed more than `grace_ns` ago, plus how late the watchdog received the
   * turn's own records (a turn read late is answered late: its gate's verdict is likely behind
   * it in the same queue), at most `max`; they are forgotten once returned. A due turn waiting
   * on stage S is held back until `hold_until(S)` (S's service just joined, or a writer matched
   * just now: records it wrote may still be on their way), but never past the turn's deadline
   * plus `grace_ns`.
   */
  using HoldUntil = std::function<int64_t(Stage)>;
  std::vector<Due> TakeDue(int64_t now_wall_ns, int64_t grace_ns, size_t max = SIZE_MAX,
                           const HoldUntil& hold_until = nullptr);

  size_t in_flight() const { return turns_.size(); }

 private:
  struct Turn {
    Due held;
    int64_t expires_wall_ns = 0;
    int position = -1;         // PathPosition of the record held
    int64_t read_late_ns = 0;  // the most any of its records took from publication to this watchdog
  };
  void Forget(uint64_t turn, int64_t now_wall_ns);

  Stage terminal_;
  size_t max_turns_;
  std::unordered_map<uint64_t, Turn> turns_;
  std::unordered_set<uint64_t> closed_;  // ended turns: later records of them change nothing
  std::deque<std::pair<uint64_t, int64_t>> closed_order_;  // (turn, when it ended): kept 60 s, at most max_turns_
};

}  // namespace groundcell::watchdog
