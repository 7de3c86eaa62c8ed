// The scene renderer: turns a recorded scene's truth (scene.yaml, docs/formats/scene.md) into the
// frames a depth camera would record — colour, 16-bit depth with a Kinect-like noise model, and a
// truth-id image for scoring — by per-pixel ray casting from the cell's first camera. Same input,
// same bytes: the noise comes from a seeded generator of its own.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "groundcell/asset_library.hpp"
#include "groundcell/cell_config.hpp"
#include "groundcell/frames_manifest.hpp"
#include "groundcell/scene_config.hpp"

namespace groundcell::render {

/** Truth ids of the truth image: what each pixel shows. */
constexpr uint16_t kTruthBackground = 0;       // table, floor, nothing
constexpr uint16_t kTruthObjectBase = 1;       // 1 + i: scene.objects[i]
constexpr uint16_t kTruthFixtureBase = 1000;   // 1000 + k: cell.fixtures[k] (and an unknown occupant in it)
constexpr uint16_t kTruthOccluderBase = 2000;  // 2000 + j: scene.occluders[j]

/** The table top: a slab `kTableMargin` larger than the workspace on every side, top at z = 0. */
constexpr double kTableMargin = 0.10;
constexpr double kTableThickness = 0.04;
/** The floor under the table (base z). */
constexpr double kFloorZ = -0.75;

/** One rendered observation. */
struct RenderedFrame {
  double at_s = 0;
  cv::Mat bgr;       // CV_8UC3
  cv::Mat depth_mm;  // CV_16UC1, 0 = no return
  cv::Mat truth;     // CV_16UC1, truth ids (kTruth*)
};

/** A scene directory loaded with the cell and asset library it names. */
struct LoadedScene {
  AssetLibrary assets;
  SceneConfig scene;
  CellConfig cell;
};

/**
 * Loads <dir>/scene.yaml against the assets of `asset_dir` and the cell it names. Throws Error
 * naming the directory when it or its scene.yaml is missing, ConfigError for a bad file.
 */
LoadedScene LoadSceneDir(const std::string& dir, const std::string& asset_dir = DefaultAssetDir());

/** The scene after its first `count` events (each moves one object). */
SceneConfig SceneAfterEvents(const SceneConfig& scene, size_t count);

/** The scene as it is at time `t_s`: every event with at <= t_s applied. */
SceneConfig SceneAtTime(const SceneConfig& scene, double t_s);

/**
 * Renders one frame at captured_at and one more per event (after that event's move), seen by
 * the cell's first camera. Throws Error when the cell has no camera or an asset is missing.
 */
std::vector<RenderedFrame> RenderScene(const SceneConfig& scene, const CellConfig& cell, const AssetLibrary& assets);

/** Renders the truth of one scene state (no events applied) at `at_s`, with noise seeded by `frame_index`. */
RenderedFrame RenderState(const SceneConfig& scene, const CellConfig& cell, const AssetLibrary& assets, double at_s,
                          uint32_t frame_index);

/**
 * Renders the scene and writes rgb_%04d.png, depth_%04d.png, truth_%04d.png and frames.yaml into
 * `out_dir` (created with its parents). The files are written into a temporary sibling directory
 * that then replaces `out_dir`, so a failure never leaves half a directory. Throws Error.
 */
FramesManifest WriteRenderedScene(const SceneConfig& scene, const CellConfig& cell, const AssetLibrary& assets,
                                  const std::string& out_dir);

/**
 * Frames for perception. A recording whose scene.yaml lists `frames` gives ManifestFromScene,
 * written to cache_dir/frames.yaml; a synthetic scene is rendered into cache_dir, again only
 * when the cache is missing or was rendered from different inputs (scene, cell, assets, renderer).
 */
FramesManifest EnsureFrames(const SceneConfig& scene, const CellConfig& cell, const AssetLibrary& assets,
                            const std::string& cache_dir);

}  // namespace groundcell::render
