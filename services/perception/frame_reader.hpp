// Reading one recorded frame: an rgb + depth image pair (OpenCV) or an organised PCD cloud (PCL,
// kept out of this header). Every frame that cannot be used is a groundcell::Error whose message
// starts with the file and says what is wrong; nothing is silently turned into an empty frame.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

#include "groundcell/frames_manifest.hpp"

namespace groundcell::perception {

/** One frame as images: the depth camera's view with colour registered to it. */
struct FrameImages {
  cv::Mat bgr;       // CV_8UC3
  cv::Mat depth_mm;  // CV_16UC1, 0 = no return
};

/** The pinhole intrinsics an organised cloud's own x/y imply: u = fx x/z + cx, v = fy y/z + cy. */
struct CloudIntrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double rms_px = 0;   // residual of the fit over both image axes
  size_t points = 0;   // points it was fitted over (finite, z > 0)
};

/** An organised cloud read and checked on its own, before any manifest is applied. */
struct CloudFrame {
  FrameImages images;
  cv::Mat labels;  // CV_32SC1 from a `label` field, empty when the cloud has none
  CloudIntrinsics intrinsics;
};

/** Least count of usable depth points a frame needs: below it the frame is an error, not an empty scene. */
size_t MinUsableDepthPoints(int width, int height);

/**
 * Reads an organised PCD (fields x y z as float32, colour as `rgba` U4 or `rgb` F4/U4, optional
 * `label` U4; camera optical frame, metres, NaN = invalid) and fits its intrinsics. Throws Error
 * naming the file and the problem: unreadable, not organised, a field missing or of the wrong type
 * or size, a non-numeric value in ASCII data (with its line), too few usable depth points (saying
 * whether they are NaN, zero, negative or beyond 65.5 m), no colour at all, or x/y that are not a
 * pinhole projection.
 */
CloudFrame ReadCloudFile(const std::string& path);

/**
 * Reads one frame of a manifest: rgb + depth files (PNG/TIFF, cv::IMREAD_UNCHANGED) or an
 * organised cloud (ReadCloudFile; z becomes depth in millimetres). Throws Error naming the file and
 * what is wrong: missing, unreadable, depth not 16-bit, too few usable depth pixels, size not the
 * manifest's width x height, or a cloud whose own x/y contradict the manifest's intrinsics (beyond
 * kIntrinsicsFocalTolerance and kIntrinsicsCentreTolerancePx; the message gives the fitted values).
 */
FrameImages ReadFrame(const ManifestFrame& frame, const FramesManifest& manifest);

/** How far the intrinsics in use may differ from those a cloud's x/y imply. */
inline constexpr double kIntrinsicsFocalTolerance = 0.002;   // relative, of fx and fy (about 1 px at 525)
inline constexpr double kIntrinsicsCentreTolerancePx = 0.5;  // cx, cy
inline constexpr double kPinholeMaxRmsPx = 0.5;              // above it the cloud is not a pinhole projection
inline constexpr uint64_t kMaxCloudSide = 8192;              // WIDTH and HEIGHT of a frame cloud, at most

}  // namespace groundcell::perception
