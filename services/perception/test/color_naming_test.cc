// Colour naming: every palette colour of formats.md names itself, and the Kinect's bluish white
// is white, not blue.
#include "color_naming.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "groundcell/scene_config.hpp"

namespace groundcell::perception {
namespace {

cv::Vec3b Bgr(int r, int g, int b) {
  return cv::Vec3b(static_cast<uint8_t>(b), static_cast<uint8_t>(g), static_cast<uint8_t>(r));
}

TEST(ColorNamingTest, EveryPaletteColourNamesItself) {
  for (const std::string name : {"red", "orange", "yellow", "green", "blue", "purple", "black", "white", "gray"}) {
    const auto rgb = PaletteColor(name);
    ASSERT_TRUE(rgb.has_value()) << name;
    const ColorName c = NameColor(std::vector<cv::Vec3b>(50, Bgr((*rgb)[0], (*rgb)[1], (*rgb)[2])));
    EXPECT_EQ(c.name, name);
    EXPECT_DOUBLE_EQ(c.score, 1.0) << name;
  }
}

TEST(ColorNamingTest, HsvOfPureColours) {
  const Hsv blue = ToHsv(Bgr(30, 70, 200));  // the palette's blue
  EXPECT_NEAR(blue.hue_deg, 225.9, 0.1);
  EXPECT_NEAR(blue.saturation, 0.85, 0.001);
  EXPECT_NEAR(blue.value, 200.0 / 255.0, 1e-9);
  EXPECT_NEAR(ToHsv(Bgr(255, 0, 0)).hue_deg, 0.0, 1e-9);
  EXPECT_NEAR(ToHsv(Bgr(0, 255, 0)).hue_deg, 120.0, 1e-9);
  EXPECT_NEAR(ToHsv(Bgr(255, 0, 128)).hue_deg, 329.9, 0.1);
}

TEST(ColorNamingTest, BluishKinectWhiteIsWhite) {
  // hue ~230 deg, saturation ~0.2, bright: a hue test alone would say blue
  const ColorName c = NameColor(std::vector<cv::Vec3b>(100, Bgr(160, 173, 200)));
  EXPECT_NEAR(c.hue_deg, 220.5, 1.0);
  EXPECT_NEAR(c.saturation, 0.2, 0.01);
  EXPECT_EQ(c.name, "white");
}

TEST(ColorNamingTest, RedHueWrapsAroundZero) {
  // half the pixels at hue ~355, half at ~5: the circular median is near 0, not 180
  std::vector<cv::Vec3b> px(40, Bgr(200, 20, 35));
  px.insert(px.end(), 40, Bgr(200, 35, 20));
  const ColorName c = NameColor(px);
  EXPECT_TRUE(c.hue_deg < 10 || c.hue_deg > 350) << c.hue_deg;
  EXPECT_EQ(c.name, "red");
  EXPECT_DOUBLE_EQ(c.score, 1.0);
}

TEST(ColorNamingTest, ScoreIsTheAgreeingFraction) {
  std::vector<cv::Vec3b> px(75, Bgr(30, 70, 200));
  px.insert(px.end(), 25, Bgr(235, 235, 235));
  const ColorName c = NameColor(px);
  EXPECT_EQ(c.name, "blue");
  EXPECT_DOUBLE_EQ(c.score, 0.75);
}

}  // namespace
}  // namespace groundcell::perception
