// The perception overlay: a frame with what perception made of it drawn on top.
#pragma once

#include <opencv2/core.hpp>

#include "groundcell/cell_config.hpp"
#include "groundcell/frames_manifest.hpp"
#include "perception_core.hpp"

namespace groundcell::render {

/**
 * The frame with each instance tinted and outlined, its box, ID, colour and best category
 * (`unknown` when no asset fits), and each fixture's occupancy where the cell's camera sees it.
 */
cv::Mat PerceptionOverlay(const cv::Mat& bgr, const perception::Perceiver::Result& r, const CellConfig& cell,
                          const FramesManifest& m);

}  // namespace groundcell::render
