// Colour attribute of an instance: median HSV over its mask and a palette name (formats.md:
// red orange yellow green blue purple black white gray). Low saturation decides white/gray/black
// by value before any hue is looked at: Kinect white balance makes white surfaces bluish
// (hue ~230 deg at saturation ~0.2), which a hue test alone would call blue.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace groundcell::perception {

/** Below this saturation a colour is achromatic (white, gray or black by value). */
inline constexpr double kLowSaturation = 0.25;
/** Below this value a colour is black whatever its hue. */
inline constexpr double kBlackValue = 0.2;
/** From this value an achromatic colour is white (gray below)... */
inline constexpr double kWhiteValue = 0.55;
/** ...or from this fraction of the frame's bright level (a dim Kinect image shows white at ~0.45). */
inline constexpr double kWhiteRelative = 0.8;

struct Hsv {
  double hue_deg = 0;     // 0..360
  double saturation = 0;  // 0..1
  double value = 0;       // 0..1
};

struct ColorName {
  std::string name;
  double score = 0;  // fraction of the mask's pixels that have this name themselves
  double hue_deg = 0;
  double saturation = 0;
  double value = 0;
};

Hsv ToHsv(const cv::Vec3b& bgr);

/**
 * The palette name of one HSV colour; `bright` is the frame's bright level (95th percentile of
 * value), against which an achromatic colour may be white although the image is dim.
 */
std::string PaletteName(const Hsv& c, double bright = 1.0);

/** Median HSV (circular median for hue, over the chromatic pixels) and its palette name. */
ColorName NameColor(const std::vector<cv::Vec3b>& bgr_pixels, double bright = 1.0);

/** The frame's bright level: 95th percentile of value over the pixels with a depth return. */
double BrightLevel(const cv::Mat& bgr, const cv::Mat& depth_mm);

}  // namespace groundcell::perception
