// The renderer's own noise: the splitmix64 reference sequence, Box-Muller statistics, and the
// Kinect-like depth sigma.
#include "noise.hpp"

#include <gtest/gtest.h>

namespace groundcell::render {
namespace {

TEST(NoiseTest, SplitMix64ReferenceSequence) {
  SplitMix64 r(0);
  EXPECT_EQ(r.Next(), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(r.Next(), 0x6E789E6AA1B965F4ull);
  EXPECT_EQ(r.Next(), 0x06C45D188009454Full);
}

TEST(NoiseTest, UniformAndNormalStatistics) {
  SplitMix64 r(42);
  double sum = 0, sum2 = 0, usum = 0;
  constexpr int kN = 200000;
  for (int i = 0; i < kN; ++i) {
    const double u = r.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    usum += u;
    const auto [a, b] = r.NormalPair();
    sum += a + b;
    sum2 += a * a + b * b;
  }
  EXPECT_NEAR(usum / kN, 0.5, 0.005);
  EXPECT_NEAR(sum / (2 * kN), 0.0, 0.01);
  EXPECT_NEAR(sum2 / (2 * kN), 1.0, 0.01);
}

TEST(NoiseTest, KinectSigma) {
  EXPECT_DOUBLE_EQ(KinectSigma(0.4), 0.0012);
  EXPECT_NEAR(KinectSigma(1.4), 0.0031, 1e-12);
  EXPECT_NEAR(KinectSigma(2.4), 0.0012 + 0.0019 * 4, 1e-12);
}

}  // namespace
}  // namespace groundcell::render
