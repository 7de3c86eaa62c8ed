// The scene the mesh benchmarks show the gates: one calibrated snapshot of a session in the
// cell's camera, two blue slotted brackets (base y = +0.15 and -0.15), a red cap, the cell's
// fixtures with C occupied, the gripper empty and the tool ready; frame_count 1, observed at 0 s
// on the recording clock, arrived at 0.05 s.
#pragma once

#include <cstdint>
#include <string>

#include "gc_records_fast.hpp"
#include "groundcell/cell_config.hpp"

namespace groundcell::bench {

/** That snapshot, of session `session`, with record ID `id`. */
groundcell::SceneSnapshot CellSnapshot(const groundcell::CellConfig& cell, const std::string& session, uint64_t id);

}  // namespace groundcell::bench
