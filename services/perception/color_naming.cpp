#include "color_naming.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include <opencv2/imgproc.hpp>

namespace groundcell::perception {
namespace {

constexpr double kPi = 3.14159265358979323846;

double Median(std::vector<double>& v) {
  if (v.empty()) return 0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

double Sigmoid(double x) {
  return 1.0 / (1.0 + std::exp(-x));
}

/** Angular distance of two hues in degrees, 0..180. */
double HueDistance(double h, double centre) {
  return std::abs(std::remainder(h - centre, 360.0));
}

double Bell(double h, double centre, double width) {
  const double d = HueDistance(h, centre) / width;
  return std::exp(-0.5 * d * d);
}

/** A hue name: the Lab hue angle of its centre and the width of its membership (degrees). */
struct HueName {
  const char* name;
  double centre, width;
};
// Centres near the palette's own Lab hues (red 36, orange 63, yellow 97, green 142, blue 297,
// purple 317); red is wide because camera reds run from magenta-red (~350) to scarlet (~40).
constexpr std::array<HueName, 6> kHues{{{"red", 25, 22},
                                        {"orange", 60, 13},
                                        {"yellow", 97, 20},
                                        {"green", 150, 25},
                                        {"blue", 285, 20},
                                        {"purple", 322, 13}}};

constexpr double kBlackL = 22;      // below: black
constexpr double kWhiteL = 80;      // lit lightness above: white (between: gray); relative to the frame
constexpr double kBrownL = 50;      // below, with a warm hue and a modest chroma: brown
constexpr double kBrownMaxC = 40;
constexpr double kMutedBrownL = 65, kMutedBrownC = 20;  // or below both: a muted tan or brown
constexpr double kBrownHue = 40, kBrownHueWidth = 18;
constexpr double kPinkL = 62;       // above, with a red hue and a modest chroma: pink
constexpr double kPinkMaxC = 55;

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

namespace {

/** Lab of 8-bit pixels, lightness relative to a neutral at the frame's bright level (a, b as measured). */
std::vector<Lab> ToLabs(const std::vector<cv::Vec3b>& bgr, double bright) {
  cv::Mat px(1, static_cast<int>(bgr.size()) + 1, CV_32FC3);
  for (size_t i = 0; i < bgr.size(); ++i) {
    auto& p = px.at<cv::Vec3f>(0, static_cast<int>(i));
    for (int c = 0; c < 3; ++c) p[c] = bgr[i][c] / 255.0f;
  }
  const float level = static_cast<float>(std::clamp(bright, 0.05, 1.0));
  px.at<cv::Vec3f>(0, static_cast<int>(bgr.size())) = cv::Vec3f(level, level, level);
  cv::cvtColor(px, px, cv::COLOR_BGR2Lab);
  const double scale = 100.0 / std::max(1.0f, px.at<cv::Vec3f>(0, static_cast<int>(bgr.size()))[0]);
  std::vector<Lab> out(bgr.size());
  for (size_t i = 0; i < bgr.size(); ++i) {
    const auto& l = px.at<cv::Vec3f>(0, static_cast<int>(i));
    out[i] = {std::min(100.0, l[0] * scale), l[1], l[2]};
  }
  return out;
}

}  // namespace

Lab ToLab(const cv::Vec3b& bgr, double bright) {
  return ToLabs({bgr}, bright).front();
}

std::vector<NameScore> NameScores(const Lab& c, double lit_L) {
  if (lit_L < 0) lit_L = c.L;
  const double chroma = std::hypot(c.a, c.b);
  const double hue = std::fmod(std::atan2(c.b, c.a) * 180.0 / kPi + 360.0, 360.0);
  const double achromatic_bound = 14.0 + 10.0 * std::cos((hue - 280.0) * kPi / 180.0);
  const double achromatic = Sigmoid((achromatic_bound - chroma) / 2.0);
  const double black = Sigmoid((kBlackL - c.L) / 3.0);
  const double white = Sigmoid((lit_L - kWhiteL) / 3.0);
  std::vector<NameScore> s;
  s.push_back({"black", achromatic * black});
  s.push_back({"white", achromatic * (1 - black) * white});
  s.push_back({"gray", achromatic * (1 - black) * (1 - white)});
  double total = 0;
  std::array<double, kHues.size()> mu{};
  for (size_t k = 0; k < kHues.size(); ++k) total += mu[k] = Bell(hue, kHues[k].centre, kHues[k].width);
  for (double& m : mu) m /= std::max(total, 1e-12);
  // brown: a warm colour that is dark, or of middle lightness and muted
  const double dark = std::max(Sigmoid((kBrownL - c.L) / 3.0),
                               Sigmoid((kMutedBrownL - c.L) / 3.0) * Sigmoid((kMutedBrownC - chroma) / 3.0)) *
                      Sigmoid((kBrownMaxC - chroma) / 5.0);
  const double light = Sigmoid((c.L - kPinkL) / 3.0) * Sigmoid((kPinkMaxC - chroma) / 5.0);
  const double chromatic = 1 - achromatic;
  s.push_back({"brown", chromatic * Bell(hue, kBrownHue, kBrownHueWidth) * dark});
  s.push_back({"pink", chromatic * (mu[0] + 0.5 * mu[5]) * light * (1 - dark)});
  for (size_t k = 0; k < kHues.size(); ++k) {
    double m = mu[k];
    const std::string name = kHues[k].name;
    if (name == "red" || name == "orange") m *= 1 - dark;
    if (name == "yellow") m *= 1 - 0.5 * dark;
    if (name == "red") m *= 1 - light;
    if (name == "purple") m *= 1 - 0.5 * light;
    s.push_back({name, chromatic * m});
  }
  double sum = 0;
  for (const NameScore& n : s) sum += n.score;
  for (NameScore& n : s) n.score /= std::max(sum, 1e-12);
  std::stable_sort(s.begin(), s.end(), [](const NameScore& a, const NameScore& b) { return a.score > b.score; });
  return s;
}

ColorName NameColor(const std::vector<cv::Vec3b>& bgr_pixels, double bright) {
  ColorName out;
  if (bgr_pixels.empty()) return out;
  std::vector<double> s(bgr_pixels.size()), v(bgr_pixels.size()), hue_x, hue_y;
  for (size_t i = 0; i < bgr_pixels.size(); ++i) {
    const Hsv h = ToHsv(bgr_pixels[i]);
    s[i] = h.saturation;
    v[i] = h.value;
    hue_x.push_back(h.saturation * std::cos(h.hue_deg * kPi / 180));
    hue_y.push_back(h.saturation * std::sin(h.hue_deg * kPi / 180));
  }
  const std::vector<Lab> labs = ToLabs(bgr_pixels, bright);
  std::vector<double> L(labs.size()), A(L.size()), B(L.size());
  for (size_t i = 0; i < L.size(); ++i) {
    L[i] = labs[i].L;
    A[i] = labs[i].a;
    B[i] = labs[i].b;
  }
  out.lab = {Median(L), Median(A), Median(B)};
  // an achromatic surface is judged by its lit part: a white block's shaded sides are not grey
  std::vector<double> lit = L;
  std::nth_element(lit.begin(), lit.begin() + static_cast<std::ptrdiff_t>(0.9 * (lit.size() - 1)), lit.end());
  out.lit_L = lit[static_cast<size_t>(0.9 * (lit.size() - 1))];
  out.saturation = Median(s);
  out.value = Median(v);
  double cx = 0, cy = 0;
  for (size_t i = 0; i < hue_x.size(); ++i) cx += hue_x[i], cy += hue_y[i];
  out.hue_deg = std::fmod(std::atan2(cy, cx) * 180 / kPi + 360.0, 360.0);
  // half the median colour's scores (robust to noise on a uniform object), half the pixels' mean
  // scores (a mostly-yellow box with a blue end is yellow, not the grey between them)
  std::vector<NameScore> scores = NameScores(out.lab, out.lit_L);
  std::map<std::string, double> mixed;
  for (const NameScore& n : scores) mixed[n.name] = 0.5 * n.score;
  const size_t step = std::max<size_t>(1, labs.size() / 1000);
  double weight = 0;
  for (size_t i = 0; i < labs.size(); i += step) weight += 1;
  for (size_t i = 0; i < labs.size(); i += step) {
    for (const NameScore& n : NameScores(labs[i], out.lit_L)) mixed[n.name] += 0.5 * n.score / weight;
  }
  for (NameScore& n : scores) n.score = mixed[n.name];
  std::stable_sort(scores.begin(), scores.end(), [](const NameScore& a, const NameScore& b) { return a.score > b.score; });
  out.top.assign(scores.begin(), scores.begin() + std::min<size_t>(3, scores.size()));
  out.name = out.top.front().name;
  out.score = out.top.front().score;
  out.ambiguous = out.top.size() > 1 && out.top[1].score >= kAmbiguousRatio * out.top[0].score;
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
