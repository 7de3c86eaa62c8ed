// Splitting a cluster of points at its concave creases with PCL's supervoxels and LCCP (locally
// convex connected patches, Stein et al. 2014): objects that touch, stack or lean on each other
// meet in a concave crease, while each object's own surface is locally convex (a bowl's smooth
// inside turns by only a few degrees from one patch to the next). PCL stays in the .cpp.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace groundcell::perception {

struct LccpParams {
  float voxel_m = 0.01f;            // supervoxel voxel resolution (7.5 mm: the same counts, 35 % slower)
  float seed_m = 0.03f;             // supervoxel seed resolution
  float concavity_tolerance_deg = 10.0f;
  uint32_t min_segment_supervoxels = 3;
};

/**
 * A segment label per point (camera frame, metres), 1-based; 0 for points no supervoxel took.
 * Segments smaller than min_segment_supervoxels are merged into a neighbour by LCCP.
 */
std::vector<uint32_t> LccpLabels(const std::vector<Eigen::Vector3f>& points, const std::vector<cv::Vec3b>& bgr,
                                 const LccpParams& params = {});

}  // namespace groundcell::perception
