// Colour naming: every palette colour names itself, real camera colours (measured on Kinect
// clouds) get the names people give them, lightness is relative to the frame, and a colour between
// two names is ambiguous between them.
#include "color_naming.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "groundcell/scene_config.hpp"

namespace groundcell::perception {
namespace {

cv::Vec3b Bgr(int r, int g, int b) {
  return cv::Vec3b(static_cast<uint8_t>(b), static_cast<uint8_t>(g), static_cast<uint8_t>(r));
}

/** The 8-bit colour of a CIELAB colour. */
cv::Vec3b FromLab(double L, double a, double b) {
  cv::Mat px(1, 1, CV_32FC3, cv::Scalar(L, a, b));
  cv::cvtColor(px, px, cv::COLOR_Lab2BGR);
  const auto& p = px.at<cv::Vec3f>(0, 0);
  return cv::Vec3b(cv::saturate_cast<uint8_t>(p[0] * 255), cv::saturate_cast<uint8_t>(p[1] * 255),
                   cv::saturate_cast<uint8_t>(p[2] * 255));
}

ColorName Name(const cv::Vec3b& bgr, double bright = 1.0) {
  return NameColor(std::vector<cv::Vec3b>(50, bgr), bright);
}

TEST(ColorNamingTest, EveryPaletteColourNamesItself) {
  ASSERT_EQ(PaletteNames().size(), 11U);
  for (const std::string& name : PaletteNames()) {
    const auto rgb = PaletteColor(name);
    ASSERT_TRUE(rgb.has_value()) << name;
    const ColorName c = Name(Bgr((*rgb)[0], (*rgb)[1], (*rgb)[2]));
    EXPECT_EQ(c.name, name);
    EXPECT_FALSE(c.ambiguous) << name << ": " << c.top[1].name << " " << c.top[1].score << " vs " << c.score;
    EXPECT_GT(c.score, 0.4) << name;
  }
}

TEST(ColorNamingTest, ScoresAreNormalisedAndSorted) {
  for (const cv::Vec3b& px : {Bgr(200, 30, 30), Bgr(120, 120, 120), Bgr(160, 173, 200), FromLab(60, 10, 30)}) {
    const ColorName c = Name(px);
    const std::vector<NameScore> all = NameScores(c.lab);
    ASSERT_EQ(all.size(), PaletteNames().size());
    const double sum = std::accumulate(all.begin(), all.end(), 0.0,
                                       [](double s, const NameScore& n) { return s + n.score; });
    EXPECT_NEAR(sum, 1.0, 1e-9);
    ASSERT_EQ(c.top.size(), 3U);
    EXPECT_GE(c.top[0].score, c.top[1].score);
    EXPECT_GE(c.top[1].score, c.top[2].score);
    EXPECT_EQ(c.top[0].name, c.name);
  }
}

// Lab medians of labelled objects in the mOSD Kinect clouds (docs/perception-eval.md), lightness
// relative to the frame.
TEST(ColorNamingTest, RealCameraColoursGetTheNamesPeopleGive) {
  struct Case {
    double L, a, b;
    const char* name;
    const char* what;
  };
  for (const Case& k : std::vector<Case>{{92, 2.4, -21.4, "white", "white bowl, bluish"},
                                         {75, 6.0, -14.9, "white", "white mug"},
                                         {95, -4.3, 9.9, "yellow", "pale yellow container"},
                                         {79, -5.2, 14.1, "yellow", "pale yellow container, shaded"},
                                         {70, 0.3, 34.4, "yellow", "yellow box"},
                                         {34, 7.9, 6.9, "brown", "biscuit tin"},
                                         {45, 11.1, 6.5, "brown", "dark jar"},
                                         {52, 21.5, -2.5, "red", "red box, magenta-tinted"},
                                         {87, 4.3, 4.5, "white", "light wood"}}) {
    // as a surface is seen: most of it at the median, its lit part brighter
    std::vector<cv::Vec3b> px(70, FromLab(k.L, k.a, k.b));
    px.insert(px.end(), 30, FromLab(std::min(100.0, k.L + 12), k.a, k.b));
    const ColorName c = NameColor(px);
    EXPECT_EQ(c.name, k.name) << k.what << " (" << k.L << ", " << k.a << ", " << k.b << ") second " << c.top[1].name;
  }
}

TEST(ColorNamingTest, BluishKinectWhiteIsWhite) {
  // hue ~220 deg, saturation ~0.2, the brightest of a Kinect frame whose bright level is 0.85:
  // a hue test alone would say blue
  const ColorName c = Name(Bgr(160, 173, 200), 0.85);
  EXPECT_NEAR(c.hue_deg, 220.5, 1.0);
  EXPECT_NEAR(c.saturation, 0.2, 0.01);
  EXPECT_EQ(c.name, "white");
  // a saturated blue of the same hue is blue
  EXPECT_EQ(Name(Bgr(60, 100, 200)).name, "blue");
}

TEST(ColorNamingTest, LightnessIsRelativeToTheFrame) {
  const cv::Vec3b dim_white = Bgr(130, 130, 130);
  EXPECT_EQ(Name(dim_white, 1.0).name, "gray");
  EXPECT_EQ(Name(dim_white, 0.55).name, "white") << "the brightest things of a dim frame are at 0.55";
  EXPECT_EQ(Name(Bgr(20, 20, 20), 0.55).name, "black");
  // dark orange is brown, light red is pink
  EXPECT_EQ(Name(Bgr(120, 70, 40)).name, "brown");
  EXPECT_EQ(Name(Bgr(240, 150, 180)).name, "pink");
}

TEST(ColorNamingTest, BetweenTwoNamesIsAmbiguousBetweenThem) {
  // a hue halfway between the orange and yellow centres
  const ColorName c = Name(FromLab(70, 15, 50));
  EXPECT_TRUE(c.ambiguous) << c.name << " " << c.score << " " << c.top[1].name << " " << c.top[1].score;
  std::vector<std::string> two{c.top[0].name, c.top[1].name};
  std::sort(two.begin(), two.end());
  EXPECT_EQ(two, (std::vector<std::string>{"orange", "yellow"}));
  // a clear colour is not
  EXPECT_FALSE(Name(Bgr(30, 70, 200)).ambiguous);
}

TEST(ColorNamingTest, RedHueWrapsAroundZero) {
  std::vector<cv::Vec3b> px(40, Bgr(200, 20, 35));
  px.insert(px.end(), 40, Bgr(200, 35, 20));
  const ColorName c = NameColor(px);
  EXPECT_TRUE(c.hue_deg < 10 || c.hue_deg > 350) << c.hue_deg;
  EXPECT_EQ(c.name, "red");
}

TEST(ColorNamingTest, TheMedianResistsAMinorityOfOtherPixels) {
  std::vector<cv::Vec3b> px(75, Bgr(30, 70, 200));
  px.insert(px.end(), 25, Bgr(235, 235, 235));
  EXPECT_EQ(NameColor(px).name, "blue");
  EXPECT_TRUE(NameColor({}).name.empty());
}

}  // namespace
}  // namespace groundcell::perception
