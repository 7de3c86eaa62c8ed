// A recorded scene (<dir>/scene.yaml, ../shared/spec/formats.md "Recorded scene"): the truth
// (for the renderer and the evaluator only, never perception), later events, and the frames.
// Loaded strictly against the cell and the asset library it names.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "groundcell/asset_library.hpp"
#include "groundcell/cell_config.hpp"

namespace groundcell {

struct SceneObject {
  std::string id;
  std::string asset;
  std::array<int, 3> rgb{0, 0, 0};
  std::string color;  // palette name, or "" when given as [r, g, b]
  RigidPose pose;     // in base
};

struct FixtureState {
  std::string label;
  enum class Occupancy { kEmpty, kObject, kUnknownObject } occupancy = Occupancy::kEmpty;
  std::string occupied_by;  // object id when kObject
};

struct Occluder {
  Eigen::Vector3d box = Eigen::Vector3d::Zero();
  RigidPose pose;
};

struct SceneEvent {
  double at_s = 0;
  std::string move_id;
  RigidPose to;
};

struct SceneFrame {
  double at_s = 0;
  std::string camera;
  std::string rgb;    // absolute paths; "" when absent
  std::string depth;
  std::string cloud;
};

struct SceneConfig {
  std::string dir;
  std::string file;
  std::string name;
  std::string cell_file;
  double captured_at_s = 0;
  bool has_truth = false;
  std::vector<SceneObject> objects;
  std::vector<FixtureState> fixtures;
  std::vector<Occluder> occluders;
  std::optional<std::string> gripper_holding;  // object id; nullopt = empty
  bool tool_ready = true;
  std::vector<SceneEvent> events;
  std::vector<SceneFrame> frames;
  bool calibrated = true;  // `calibration: missing` -> false: every base-frame quantity is missing
  std::optional<std::array<double, 4>> intrinsics;  // fx, fy, cx, cy of a real recording
  std::optional<uint32_t> calibration_generation;  // of the extrinsic used at capture; default: the cell's

  const SceneObject* Object(const std::string& id) const;
};

/** The palette of formats.md: red, orange, yellow, green, blue, purple, pink, brown, black, white, gray. */
std::optional<std::array<int, 3>> PaletteColor(const std::string& name);

/** The palette's names, chromatic first, in the order above. */
const std::vector<std::string>& PaletteNames();

/** Loads <dir>/scene.yaml; the cell and assets it names must load too. Throws ConfigError. */
SceneConfig LoadScene(const std::string& dir, const AssetLibrary& assets);

}  // namespace groundcell
