// The cell a service runs for: its --cell option, or cells/default.yaml of this source tree.
#pragma once

#include <string>
#include <vector>

#include "groundcell/cell_config.hpp"
#include "groundcell/frame_roots.hpp"
#include "groundcell/service.hpp"

namespace groundcell {

inline CellConfig ServiceCell(const ServiceContext& ctx) {
  return LoadCell(ctx.options().cell.empty() ? DefaultCellFile() : ctx.options().cell);
}

/**
 * The directories a service may read recordings from: the cell's frame_roots, the mesh's
 * (--param frame_roots=a:b, from `up --frame-root`) and its run directory.
 */
inline FrameRoots ServiceFrameRoots(const ServiceContext& ctx, const CellConfig& cell) {
  std::vector<std::string> roots = cell.frame_roots;
  for (const std::string& r : FrameRoots::Split(ctx.Param("frame_roots", ""))) roots.push_back(r);
  if (!ctx.options().run_dir.empty()) roots.push_back(ctx.options().run_dir);
  return FrameRoots(roots);
}

}  // namespace groundcell
