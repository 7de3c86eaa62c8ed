// Perception logic without DDS: one recorded frame (RGB-D images or an organised cloud) -> a
// SceneSnapshot with the table plane, object instances (2D box and mask, 3D pose with covariance,
// size, colour, category candidates from the asset library, visibility), socket occupancy and
// spatial relations in explicit frames. Base-frame quantities exist only for a calibrated
// recording; an uncalibrated one gets camera-frame results and every base quantity missing.
//
// Conventions of the snapshot it fills:
// - table: n.x = d in the camera frame with n pointing up out of the table (towards the camera),
//   so d < 0 for a table in front of the camera and the height of a point p is n.p - d. (PCL's
//   ax + by + cz + e = 0 form of the same plane has the same n and e = -d.)
// - instance pose / pose_camera: the centre of the estimated box (footprint rectangle on the
//   plane, from its bottom to its top), z axis = table normal, x axis = the footprint's long
//   axis, turned into the best-fitting asset's frame when one fits (its x, and which end is +x);
//   size = (extent along x, along y, height). The far side is never seen from one view, so
//   shape_estimated is always true. pose_covariance (6x6 row-major over x y z roll pitch yaw) is
//   in the frame of `pose` when it is valid, else of `pose_camera`.
// - fixtures (calibrated only): instance_id = kFixtureIdBase + 1 + index in the cell's fixtures.
#pragma once

#include <cstdint>
#include <memory>

#include <opencv2/core.hpp>

#include "gc_records_fast.hpp"
#include "groundcell/asset_library.hpp"
#include "groundcell/cell_config.hpp"
#include "frame_reader.hpp"
#include "groundcell/frames_manifest.hpp"

namespace groundcell::perception {

/** Fixture observations use instance IDs above every perceived instance's: kFixtureIdBase + 1 + k. */
inline constexpr uint32_t kFixtureIdBase = 60000;

/** How the points above the table are split into objects (docs/perception-eval.md measures each). */
enum class Segmentation {
  kEuclidean,  // connected within 2 cm: touching objects stay one
  kLccp,       // each Euclidean cluster split at concave creases by PCL's supervoxels + LCCP (default)
};

struct PerceiverOptions {
  Segmentation segmentation = Segmentation::kLccp;
};

/** The perception of one recording: frames in order, instance IDs stable across its frames. Not thread-safe. */
class Perceiver {
 public:
  /** Throws Error when a calibrated manifest names a camera the cell does not have. */
  Perceiver(const FramesManifest& manifest, const CellConfig& cell, const AssetLibrary& assets,
            PerceiverOptions options = {});
  ~Perceiver();
  Perceiver(Perceiver&&) noexcept;
  Perceiver& operator=(Perceiver&&) noexcept;

  struct Result {
    groundcell::SceneSnapshot snapshot;  // id, prov, playback_id, scene and arrival_time_s are the caller's
    cv::Mat labels;                      // CV_16UC1: instance_id per pixel, 0 = none
    double elapsed_ms = 0;               // wall time of Process
  };

  /**
   * Perceives one frame. Instances are tracked across the frames of this Perceiver by 3D position
   * (then by colour and category for an object that moved), so an ID names the same object.
   * Throws Error when the images do not match the manifest (size, pixel types).
   */
  Result Process(const ManifestFrame& frame, const FrameImages& images);

  /**
   * Perceives one frame with a given segmentation instead of its own: `objects` (CV_32SC1, the
   * manifest's size) holds an object number per pixel, 0 = none. The plane, the height cut and
   * every rule after segmentation (box, pose, colour, category, tracking) are Process's, so an
   * evaluation can tell segmentation errors from the others. Objects of under 20 kept pixels are
   * dropped; fragments are not grown or merged.
   */
  Result ProcessSegmented(const ManifestFrame& frame, const FrameImages& images, const cv::Mat& objects);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace groundcell::perception
