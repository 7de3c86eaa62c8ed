// Freshness gate logic without DDS. Every piece of evidence of a grounded task carries event,
// arrival and use times; the gate rejects with stale_observation when
// - an observation is older at its use time than the cell's limit for its evidence kind, on the
//   recording clock (event to use time) or on the wall clock (observed to used, which counts
//   arrival delays and stalls on the way),
// - evidence arrived after it was used,
// - the calibration generation is older than the cell's, or
// - a newer observation (observed by the use time, even if it arrived too late for grounding)
//   moved, lost or changed a bound entity.
// Evidence that was within its wall-clock limit when the turn began, or is past it while a newer
// observation within the limit is at hand, aged while the record waited in the mesh: that is
// reject(deadline_missed), the mesh's delay, never stale_observation.
#pragma once

#include <string>
#include <vector>

#include "gc_records_fast.hpp"
#include "groundcell/cell_config.hpp"

namespace groundcell::freshness {

struct FreshnessInput {
  const groundcell::GroundedTask* task = nullptr;
  const groundcell::SceneSnapshot* bound = nullptr;        // the snapshot grounding used (nullptr: lost)
  std::vector<const groundcell::SceneSnapshot*> observed;  // every snapshot observed by the use time
  double use_time_s = 0;
  int64_t use_wall_ns = 0;  // when the gate uses the evidence on the wall clock (0: judge the recording clock only)
  /**
   * When the turn began: its instruction or answer was said (wall clock; 0: unknown). Evidence
   * within its limit then, or older evidence while a newer observation of the scene within its
   * limit is at hand (the camera is alive, the binding came late), aged while the record waited
   * in the mesh: that is the mesh's delay, reject(deadline_missed), not stale evidence.
   */
  int64_t said_wall_ns = 0;
};

struct FreshnessDecision {
  bool pass = false;
  Reason reason = REASON_NONE;
  std::string detail;
  std::vector<std::string> stale;                  // one line per stale piece of evidence
  std::vector<std::string> aged_in_mesh;           // fresh when the turn began, past its wall-clock limit at use
  std::vector<groundcell::EvidenceLink> evidence;  // the task's links with their use time
  double max_age_s = 0;                            // oldest evidence at use time (recording clock)
  double max_wall_age_s = 0;                       // oldest evidence when used (wall clock)
};

/** A bound instance that moved more than this between observations makes the binding stale. */
inline constexpr double kMoveTolerance_m = 0.02;

class FreshnessCore {
 public:
  explicit FreshnessCore(CellConfig cell);
  FreshnessDecision Evaluate(const FreshnessInput& in) const;
  const CellConfig& cell() const { return cell_; }

 private:
  CellConfig cell_;
};

}  // namespace groundcell::freshness
