// Colour attribute of an instance: a palette name (formats.md: red orange yellow green blue purple
// pink brown black white gray) with scores for the top names, from the median CIELAB colour of
// its pixels after the frame's exposure is normalised (docs/grounding.md, "Colour").
//
// The model, measured on real Kinect clouds (docs/perception-eval.md) and the palette's renders:
// - lightness is relative to the frame's bright level (a neutral at that level is L 100; a* and
//   b* as measured, so the brightest object keeps its chroma), so a dim image's white is white;
// - achromatic when the chroma C* is below a hue-dependent bound: 14 + 10 cos(h - 280 deg),
//   i.e. up to 24 towards blue, where white surfaces sit in camera images (Kinect white balance,
//   optical brighteners: C* 15-22 at h ~280), and down to 4 towards yellow, whose pale tints
//   (C* ~10) people still call yellow. Black by the median lightness; white against gray by the
//   lightness of the lit part (90th percentile), so a white block's shaded sides do not make it gray;
// - chromatic: a membership per hue name (a Gaussian over the Lab hue angle around the name's
//   centre); brown is an orange-red that is dark (L < 50) or muted (L < 65 and C* < 20) and
//   not vivid (C* < 40), pink a light (L > 62), not vivid red;
// - the scores are normalised; the name is the best, and it is ambiguous when the second has at
//   least kAmbiguousRatio of the best's score: grounding then asks instead of contradicting.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace groundcell::perception {

/** Second score / best score from which a colour is ambiguous between the two. */
inline constexpr double kAmbiguousRatio = 0.6;

struct Hsv {
  double hue_deg = 0;     // 0..360
  double saturation = 0;  // 0..1
  double value = 0;       // 0..1
};

/** CIELAB (D65), L 0..100. */
struct Lab {
  double L = 0, a = 0, b = 0;
};

struct NameScore {
  std::string name;
  double score = 0;
};

struct ColorName {
  std::string name;               // the best-scoring palette name
  double score = 0;               // its normalised score
  std::vector<NameScore> top;     // the best three, best first
  bool ambiguous = false;         // top[1] scores at least kAmbiguousRatio of top[0]
  Lab lab;                        // median; lightness relative to the frame's bright level
  double lit_L = 0;               // 90th percentile of the lightness: the lit part
  double hue_deg = 0;             // median HSV, for display
  double saturation = 0;
  double value = 0;
};

Hsv ToHsv(const cv::Vec3b& bgr);

/** The Lab colour of a pixel, its lightness relative to a neutral at the frame's bright level (at most 100). */
Lab ToLab(const cv::Vec3b& bgr, double bright = 1.0);

/**
 * Every palette name's normalised score for one Lab colour (lightness relative to the frame),
 * best first. `lit_L`: the lightness of the surface's lit part, which decides white against gray
 * (default: c.L).
 */
std::vector<NameScore> NameScores(const Lab& c, double lit_L = -1);

/** The instance colour from its pixels: median Lab (and HSV), scored names, ambiguity. */
ColorName NameColor(const std::vector<cv::Vec3b>& bgr_pixels, double bright = 1.0);

/** The frame's bright level: 95th percentile of value over the pixels with a depth return. */
double BrightLevel(const cv::Mat& bgr, const cv::Mat& depth_mm);

}  // namespace groundcell::perception
