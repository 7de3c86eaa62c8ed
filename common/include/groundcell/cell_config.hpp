// The cell file (cells/<name>.yaml): what a cell declares. Loaded strictly.
#pragma once

#include <string>
#include <vector>

#include "gcidl_fast/types.h"

namespace groundcell {

struct CellConfig {
  std::string file;
  std::string id;
  int version = 1;
  std::vector<std::string> speakers;               // authorized speakers
  FrameKind default_viewpoint = FRAME_KIND_NONE;   // none: viewpoint-dependent words need a question
  std::vector<GoalKind> allowed_goals;             // the task vocabulary

  bool SpeakerAuthorized(const std::string& speaker) const;
  bool GoalAllowed(GoalKind g) const;
  /** "default@1": the cell part of the version tuple. */
  std::string VersionString() const { return id + "@" + std::to_string(version); }
};

/** Loads and validates a cell file; throws ConfigError naming file, line and key. */
CellConfig LoadCell(const std::string& path);
/** cells/default.yaml of this source tree. */
std::string DefaultCellFile();

}  // namespace groundcell
