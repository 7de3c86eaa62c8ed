#include "groundcell/cell_config.hpp"

#include <algorithm>

#include "gc_records_fast.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/yaml_config.hpp"

namespace groundcell {

bool CellConfig::SpeakerAuthorized(const std::string& speaker) const {
  return std::find(speakers.begin(), speakers.end(), speaker) != speakers.end();
}

bool CellConfig::GoalAllowed(GoalKind g) const {
  return std::find(allowed_goals.begin(), allowed_goals.end(), g) != allowed_goals.end();
}

std::string DefaultCellFile() { return SourceRoot() + "/cells/default.yaml"; }

CellConfig LoadCell(const std::string& path) {
  YamlMap root(LoadYamlFile(path), path, "");
  CellConfig c;
  c.file = path;
  c.id = root.String("cell");
  if (c.id.empty() || c.id.size() > 32) root.Fail("cell", "a cell id is 1 to 32 characters");
  c.version = static_cast<int>(root.Int("version"));
  if (c.version < 1) root.Fail("version", "must be 1 or more");
  c.speakers = root.StringList("speakers");
  for (const auto& s : c.speakers) {
    if (s.empty() || s.size() > 32) root.Fail("speakers", "speaker names are 1 to 32 characters");
  }
  const std::string vp = root.String("default_viewpoint");
  if (!idl::FromString(vp, c.default_viewpoint) || c.default_viewpoint == FRAME_KIND_OBJECT) {
    root.Fail("default_viewpoint", "expected base, operator, camera or none, found '" + vp + "'");
  }
  for (const std::string& g : root.StringList("allowed_goals")) {
    GoalKind k{};
    if (!idl::FromString(g, k) || k == GOAL_KIND_NONE) root.Fail("allowed_goals", "unknown goal '" + g + "'");
    c.allowed_goals.push_back(k);
  }
  root.Finish();
  return c;
}

}  // namespace groundcell
