// The cell a service runs for: its --cell option, or cells/default.yaml of this source tree.
#pragma once

#include "groundcell/cell_config.hpp"
#include "groundcell/service.hpp"

namespace groundcell {

inline CellConfig ServiceCell(const ServiceContext& ctx) {
  return LoadCell(ctx.options().cell.empty() ? DefaultCellFile() : ctx.options().cell);
}

}  // namespace groundcell
