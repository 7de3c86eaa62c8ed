// Reading a pose from a YAML mapping: xyz (metres) and a rotation given as rpy_deg [roll, pitch,
// yaw], yaw_deg alone, or, for cameras, look_at [x, y, z] (the optical z axis points at the
// target, image down as close to -z of the parent frame as possible).
#pragma once

#include "groundcell/cell_config.hpp"
#include "groundcell/yaml_config.hpp"

namespace groundcell {

RigidPose ReadPose(YamlMap& m, bool allow_look_at);

}  // namespace groundcell
