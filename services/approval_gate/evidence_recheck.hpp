// The approval gate's freshness check at decision time (issue "Approval, simulated execution and
// independent evaluation", item 1): a person may take many seconds to decide, and the scene may
// change meanwhile. Approval sends only while the newest observation of the scene is within its
// limit and still shows every bound object and socket as it was bound. Plain logic, no DDS.
#pragma once

#include <cstdint>
#include <string>

#include "gc_records_fast.hpp"
#include "groundcell/cell_config.hpp"

namespace groundcell::approval {

/** A bound object that moved more than this since it was bound no longer holds (the freshness gate's tolerance). */
inline constexpr double kMovedAtDecision_m = 0.02;

/**
 * Why the evidence of `task` (the freshness gate's task: bindings) no longer holds at
 * `now_wall_ns`, or "" when it does. `bound`: the snapshot the task was bound in (nullptr:
 * forgotten); `newest`: the newest observation of its scene that has arrived (nullptr: none).
 * Stale when no observation is at hand, when the newest one is older than the cell's instance
 * limit (nothing shows the objects are still where they were), or when it lost or moved a bound
 * object, or changed a bound socket's occupancy.
 */
std::string StaleAtDecision(const groundcell::GroundedTask& task, const groundcell::SceneSnapshot* bound,
                            const groundcell::SceneSnapshot* newest, const CellConfig& cell, int64_t now_wall_ns);

}  // namespace groundcell::approval
