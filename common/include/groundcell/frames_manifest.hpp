// The frames manifest (<dir>/frames.yaml, docs/formats/frames.md): what perception may read of a
// recording — its frames, camera, intrinsics, calibration and the robot's own gripper and tool
// state — and nothing of the truth. The renderer writes one for a synthetic scene; the CLI writes
// one from a real recording's scene.yaml. Loaded strictly.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "groundcell/scene_config.hpp"

namespace groundcell {

struct ManifestFrame {
  uint32_t index = 0;
  double at_s = 0;    // event time on the recording clock
  std::string rgb;    // absolute paths; "" when absent
  std::string depth;  // 16-bit millimetres, 0 = no return
  std::string cloud;  // organised PCD (camera optical frame, metres)
  std::string truth;  // renderer only: 16-bit truth-id image for scoring; perception never reads it
};

struct FramesManifest {
  std::string file;
  std::string recording;   // the scene's name
  std::string cell_file;   // absolute path
  std::string camera;      // camera id of the cell
  bool calibrated = true;  // false: `calibration: missing`, camera-frame results only
  uint32_t calibration_generation = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;
  std::string intrinsics_source;  // where fx..cy came from, for messages ("scene.yaml intrinsics:"); "" = this file
  bool gripper_holding = false;  // the robot's own state stream, not vision
  bool tool_ready = true;
  std::vector<ManifestFrame> frames;
};

/** Takes camera id, image size, intrinsics and calibration generation from a cell camera. */
void UseCamera(FramesManifest& manifest, const CameraConfig& camera);

/** Loads <file>; every frame file must exist. Throws ConfigError naming file, line and key. */
FramesManifest LoadFramesManifest(const std::string& file);

/** Writes the manifest atomically (temporary file, then rename). */
void WriteFramesManifest(const FramesManifest& manifest, const std::string& file);

/**
 * The manifest of a real recording whose scene.yaml lists its frames (rgb+depth or cloud):
 * camera and intrinsics from the scene or the cell, calibration as the scene says.
 */
FramesManifest ManifestFromScene(const SceneConfig& scene, const CellConfig& cell);

}  // namespace groundcell
