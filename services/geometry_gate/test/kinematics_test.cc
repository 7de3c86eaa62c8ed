// Forward kinematics against values worked by hand from the DH table of cells/default.yaml, and closed-form IK
// round trips away from the singular configurations.
#include "kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <stdexcept>

namespace groundcell::geometry {
namespace {

constexpr double kPi = std::numbers::pi;

const ArmConfig& Arm() {
  static const ArmConfig arm = LoadCell(DefaultCellFile()).arm;
  return arm;
}

Joints J(double q1, double q2, double q3, double q4, double q5, double q6) {
  return (Joints() << q1, q2, q3, q4, q5, q6).finished();
}

double Wrap(double a) {
  return std::remainder(a, 2 * kPi);
}

double RotationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

/** Distances (m) from the three singular configurations, from the Jacobian determinant
    s3 s5 a2 a3 (a2 c2 + a3 c23 + d5 s234):
    shoulder  the wrist point's distance from the plane through the base axis and joint 2's axis (a2 c2 + a3 c23 + d5
   s234) elbow     the wrist centre's distance from the boundary of its reachable annulus (stretched or folded arm)
    wrist     the flange's distance from the line through the wrist point along joint 2's axis (d6 sin q5) */
double SingularityMargin(const Joints& q) {
  const auto& dh = Arm().dh;
  const double a2 = dh[1].a, a3 = dh[2].a, d5 = dh[4].d, d6 = dh[5].d;
  const double shoulder = a2 * std::cos(q[1]) + a3 * std::cos(q[1] + q[2]) + d5 * std::sin(q[1] + q[2] + q[3]);
  const double reach = std::sqrt(a2 * a2 + a3 * a3 + 2 * a2 * a3 * std::cos(q[2]));
  const double elbow = std::min(std::abs(a2) + std::abs(a3) - reach, reach - std::abs(std::abs(a2) - std::abs(a3)));
  return std::min({std::abs(shoulder), elbow, std::abs(d6 * std::sin(q[4]))});
}

TEST(ArmKinematics, ForwardAtZeroMatchesTheDhTable) {
  // q = 0: the arm stretched along -x. Frame 1 at (0, 0, d1) with z1 = -y; a2 and a3 run along x; d4 along z3 = -y;
  // frame 4 has z4 = -z, so d5 goes down; frame 5 has z5 = -y again, so d6 goes along -y:
  //   flange = (a2 + a3, -(d4 + d6), d1 - d5) = (-0.425 - 0.39225, -(0.10915 + 0.0823), 0.089159 - 0.09465)
  //   rotation Rx(90 deg): x = (1, 0, 0), y = (0, 0, 1), z = (0, -1, 0)
  const ArmKinematics k(Arm());
  const Eigen::Isometry3d f = k.Forward(Joints::Zero());
  EXPECT_NEAR((f.translation() - Eigen::Vector3d(-0.81725, -0.19145, -0.005491)).norm(), 0, 1e-12);
  EXPECT_NEAR((f.linear().col(0) - Eigen::Vector3d(1, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((f.linear().col(1) - Eigen::Vector3d(0, 0, 1)).norm(), 0, 1e-12);
  EXPECT_NEAR((f.linear().col(2) - Eigen::Vector3d(0, -1, 0)).norm(), 0, 1e-12);
}

TEST(ArmKinematics, ForwardAtHomeMatchesTheDhTable) {
  // q = (pi, -pi/2, pi/2, -pi/2, -pi/2, 0): upper arm straight up to z = d1 - a2, forearm forward to x = -a3,
  // wrist 1 offset d4 to the left (+y), wrist 2 forward by d5, flange down by d6, tool pointing down:
  //   flange = (-a3 + d5, d4, d1 - a2 - d6) = (0.39225 + 0.09465, 0.10915, 0.089159 + 0.425 - 0.0823)
  //   rotation: x = (0, -1, 0), y = (-1, 0, 0), z = (0, 0, -1)
  const ArmKinematics k(Arm());
  const Eigen::Isometry3d f = k.Forward(J(kPi, -kPi / 2, kPi / 2, -kPi / 2, -kPi / 2, 0));
  EXPECT_NEAR((f.translation() - Eigen::Vector3d(0.4869, 0.10915, 0.431859)).norm(), 0, 1e-12);
  EXPECT_NEAR((f.linear().col(0) - Eigen::Vector3d(0, -1, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((f.linear().col(1) - Eigen::Vector3d(-1, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((f.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 0, 1e-12);
  // Frames: base, then after each joint; the last is the flange
  const auto frames = k.Frames(J(kPi, -kPi / 2, kPi / 2, -kPi / 2, -kPi / 2, 0));
  EXPECT_NEAR((frames[1].translation() - Eigen::Vector3d(0, 0, 0.089159)).norm(), 0, 1e-12);
  EXPECT_NEAR((frames[2].translation() - Eigen::Vector3d(0, 0, 0.514159)).norm(), 0, 1e-12);
  EXPECT_NEAR((frames[3].translation() - Eigen::Vector3d(0.39225, 0, 0.514159)).norm(), 0, 1e-12);
  EXPECT_TRUE(frames[6].isApprox(f));
}

TEST(ArmKinematics, InverseRoundTripsAwayFromSingularities) {
  const ArmKinematics k(Arm());
  std::mt19937 rng(20240517);
  int tested = 0, solutions = 0, branches = 0, sampled = 0;
  while (tested < 500) {
    Joints q;
    for (int i = 0; i < 6; ++i) {
      q[i] = std::uniform_real_distribution<double>(Arm().joint_limits[i].first, Arm().joint_limits[i].second)(rng);
    }
    ++sampled;
    if (SingularityMargin(q) < 0.05) continue;
    ++tested;
    const Eigen::Isometry3d pose = k.Forward(q);
    const std::vector<Joints> all = k.Inverse(pose);
    ASSERT_FALSE(all.empty()) << q.transpose();
    bool found = false;
    std::vector<Joints> distinct;
    for (const Joints& s : all) {
      EXPECT_TRUE(k.WithinLimits(s));
      const Eigen::Isometry3d back = k.Forward(s);
      EXPECT_LT((back.translation() - pose.translation()).norm(), 1e-4);
      EXPECT_LT(RotationError(back, pose), 0.01 * kPi / 180);
      bool same = true, seen = false;
      for (int i = 0; i < 6; ++i) same = same && std::abs(Wrap(s[i] - q[i])) < 1e-6;
      found = found || same;
      for (const Joints& d : distinct) {
        bool equal = true;
        for (int i = 0; i < 6; ++i) equal = equal && std::abs(Wrap(s[i] - d[i])) < 1e-9;
        seen = seen || equal;
      }
      if (!seen) distinct.push_back(s);
    }
    EXPECT_TRUE(found) << "q = " << q.transpose();
    EXPECT_LE(distinct.size(), 8u);
    solutions += static_cast<int>(all.size());
    branches += static_cast<int>(distinct.size());
  }
  std::printf(
      "IK round trips: %d poses (%d sampled), %.1f solutions per pose with the 2pi equivalents, %.2f distinct\n",
      tested, sampled, solutions / 500.0, branches / 500.0);
  // 8 branches at most, each with 2^5 equivalents when its angles are not 0 or pi (joint 3 is limited to +-pi)
  EXPECT_GT(branches / 500.0, 4.0);
  EXPECT_LE(branches / 500.0, 8.0);
  EXPECT_NEAR(static_cast<double>(solutions) / branches, 32.0, 1e-9);
}

TEST(ArmKinematics, InverseIsSortedBySeedAndStartsAtIt) {
  const ArmKinematics k(Arm());
  const Joints home = J(kPi, -kPi / 2, kPi / 2, -kPi / 2, -kPi / 2, 0);
  const std::vector<Joints> s = k.Inverse(k.Forward(home), home);
  ASSERT_GT(s.size(), 1u);
  EXPECT_LT((s[0] - home).norm(), 1e-9);
  for (size_t i = 1; i < s.size(); ++i) EXPECT_LE((s[i - 1] - home).norm(), (s[i] - home).norm());
}

TEST(ArmKinematics, BeyondReachHasNoSolution) {
  const ArmKinematics k(Arm());
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translate(Eigen::Vector3d(1.2, 0, 0.1));
  far.rotate(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()));  // tool down
  EXPECT_TRUE(k.Inverse(far).empty());
  // the same orientation within reach has solutions
  far.translation() = Eigen::Vector3d(0.5, 0, 0.1);
  EXPECT_FALSE(k.Inverse(far).empty());
}

TEST(ArmKinematics, NarrowedJointLimitsDropSolutions) {
  const Joints home = J(kPi, -kPi / 2, kPi / 2, -kPi / 2, -kPi / 2, 0);
  const Eigen::Isometry3d pose = ArmKinematics(Arm()).Forward(home);
  const std::vector<Joints> all = ArmKinematics(Arm()).Inverse(pose);
  ASSERT_FALSE(all.empty());
  int elbow_up = 0;
  for (const Joints& s : all) {
    ASSERT_GT(std::abs(Wrap(s[4])), 0.3) << "every solution has the wrist bent: q5 = " << s[4];
    elbow_up += s[2] > 0;
  }
  ArmConfig wrist = Arm();
  wrist.joint_limits[4] = {-0.3, 0.3};
  EXPECT_TRUE(ArmKinematics(wrist).Inverse(pose).empty());

  ArmConfig elbow = Arm();
  elbow.joint_limits[2] = {0, kPi};
  const std::vector<Joints> up = ArmKinematics(elbow).Inverse(pose);
  EXPECT_GT(elbow_up, 0);
  EXPECT_LT(elbow_up, static_cast<int>(all.size()));
  EXPECT_EQ(static_cast<int>(up.size()), elbow_up);
  for (const Joints& s : up) EXPECT_GE(s[2], 0);
}

TEST(ArmKinematics, WristSingularityTakesTheSeedsLastJoint) {
  const ArmKinematics k(Arm());
  const Joints q = J(kPi, -kPi / 2, kPi / 2, -1.0, 0.0, 0.7);  // q5 = 0: joint 6 parallel to joints 2-4
  const Eigen::Isometry3d pose = k.Forward(q);
  for (const std::optional<Joints>& seed : {std::optional<Joints>(J(0, 0, 0, 0, 0, 0.3)), std::optional<Joints>()}) {
    const double q6 = seed ? 0.3 : 0.0;
    int singular = 0;
    for (const Joints& s : k.Inverse(pose, seed)) {
      EXPECT_LT((k.Forward(s).translation() - pose.translation()).norm(), 1e-6);
      EXPECT_LT(RotationError(k.Forward(s), pose), 1e-6);
      if (std::abs(std::sin(s[4])) > 1e-6) continue;
      ++singular;
      EXPECT_NEAR(Wrap(s[5] - q6), 0, 1e-12);
      // frame 1 to flange is Rz(q2 + q3 + q4 + q6): only the sum is determined
      EXPECT_NEAR(Wrap(s[1] + s[2] + s[3] + s[5] - (q[1] + q[2] + q[3] + q[5])), 0, 1e-6);
    }
    EXPECT_GT(singular, 0);
  }
}

TEST(ArmKinematics, RejectsANonUrDhTable) {
  ArmConfig arm = Arm();
  arm.dh[3].alpha = -kPi / 2;
  try {
    ArmKinematics k(arm);
    FAIL() << "accepted a non-UR table";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("UR-class DH table"), std::string::npos) << e.what();
  }
  arm = Arm();
  arm.dh[4].d = 0;
  EXPECT_THROW(ArmKinematics{arm}, std::invalid_argument);
}

}  // namespace
}  // namespace groundcell::geometry
