#include "color_naming.hpp"

#include <algorithm>
#include <cmath>

namespace groundcell::perception {
namespace {

constexpr double kPi = 3.14159265358979323846;

double Median(std::vector<double>& v) {
  if (v.empty()) return 0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

std::string HueName(double hue) {
  if (hue < 15 || hue >= 345) return "red";
  if (hue < 40) return "orange";
  if (hue < 70) return "yellow";
  if (hue < 170) return "green";
  if (hue < 260) return "blue";
  return "purple";
}

}  // namespace

Hsv ToHsv(const cv::Vec3b& bgr) {
  const double b = bgr[0] / 255.0, g = bgr[1] / 255.0, r = bgr[2] / 255.0;
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b}), c = mx - mn;
  Hsv out;
  out.value = mx;
  out.saturation = mx > 0 ? c / mx : 0;
  if (c > 0) {
    double h = 0;
    if (mx == r) {
      h = 60.0 * std::fmod((g - b) / c + 6.0, 6.0);
    } else if (mx == g) {
      h = 60.0 * ((b - r) / c + 2.0);
    } else {
      h = 60.0 * ((r - g) / c + 4.0);
    }
    out.hue_deg = h >= 360.0 ? h - 360.0 : h;
  }
  return out;
}

std::string PaletteName(const Hsv& c, double bright) {
  if (c.value < kBlackValue) return "black";
  if (c.saturation < kLowSaturation) {
    return c.value >= kWhiteValue || c.value >= kWhiteRelative * bright ? "white" : "gray";
  }
  return HueName(c.hue_deg);
}

ColorName NameColor(const std::vector<cv::Vec3b>& bgr_pixels, double bright) {
  ColorName out;
  if (bgr_pixels.empty()) return out;
  std::vector<Hsv> hsv(bgr_pixels.size());
  std::vector<double> s(hsv.size()), v(hsv.size());
  size_t chromatic = 0;
  for (size_t i = 0; i < hsv.size(); ++i) {
    hsv[i] = ToHsv(bgr_pixels[i]);
    s[i] = hsv[i].saturation;
    v[i] = hsv[i].value;
    if (hsv[i].saturation >= kLowSaturation && hsv[i].value >= kBlackValue) ++chromatic;
  }
  out.saturation = Median(s);
  out.value = Median(v);
  // circular median of the hue: deviations from the saturation-weighted mean direction
  const bool use_chromatic = chromatic >= std::max<size_t>(10, hsv.size() / 5);
  double cx = 0, cy = 0;
  for (const Hsv& p : hsv) {
    if (use_chromatic && !(p.saturation >= kLowSaturation && p.value >= kBlackValue)) continue;
    cx += p.saturation * std::cos(p.hue_deg * kPi / 180);
    cy += p.saturation * std::sin(p.hue_deg * kPi / 180);
  }
  const double mean = std::atan2(cy, cx) * 180 / kPi;
  std::vector<double> dev;
  dev.reserve(hsv.size());
  for (const Hsv& p : hsv) {
    if (use_chromatic && !(p.saturation >= kLowSaturation && p.value >= kBlackValue)) continue;
    dev.push_back(std::remainder(p.hue_deg - mean, 360.0));
  }
  out.hue_deg = std::fmod(mean + Median(dev) + 720.0, 360.0);
  out.name = PaletteName({out.hue_deg, out.saturation, out.value}, bright);
  size_t agree = 0;
  for (const Hsv& p : hsv) agree += PaletteName(p, bright) == out.name ? 1 : 0;
  out.score = static_cast<double>(agree) / static_cast<double>(hsv.size());
  return out;
}

double BrightLevel(const cv::Mat& bgr, const cv::Mat& depth_mm) {
  std::vector<double> v;
  v.reserve(static_cast<size_t>(bgr.rows / 4 + 1) * (bgr.cols / 4 + 1));
  for (int y = 0; y < bgr.rows; y += 4) {
    const auto* c = bgr.ptr<cv::Vec3b>(y);
    const auto* d = depth_mm.ptr<uint16_t>(y);
    for (int x = 0; x < bgr.cols; x += 4) {
      if (d[x] != 0) v.push_back(std::max({c[x][0], c[x][1], c[x][2]}) / 255.0);
    }
  }
  if (v.empty()) return 1.0;
  const auto k = v.begin() + static_cast<std::ptrdiff_t>(0.95 * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), k, v.end());
  return std::max(*k, 0.05);
}

}  // namespace groundcell::perception
