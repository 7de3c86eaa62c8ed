// Collision and clearance of the default cell's arm against obstacles placed by hand around known
// configurations, and the inflation of an obstacle by its pose covariance.
#include "collision.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "geometry_test_support.hpp"

namespace groundcell::geometry {
namespace {

using namespace geotest;

constexpr double kOpen = 0.085;

constexpr double kElbowZ = 0.514159;  // d1 - a2
constexpr double kForearmRadius = 0.045;

TEST(ArmModel, TcpAndFingersFollowTheGripperDimensions) {
  // TCP 0.06 (palm) + 0.045 (fingers) - 0.01 along the flange z axis
  EXPECT_TRUE(Model().tcp().isApprox(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.095)), 1e-12));
  const Eigen::Isometry3d flange = Model().kinematics().Forward(kHome);
  EXPECT_TRUE(Model().Tcp(kHome).isApprox(flange * Eigen::Translation3d(0, 0, 0.095), 1e-12));
  EXPECT_TRUE(Model().FlangeForTcp(Model().Tcp(kHome)).isApprox(flange, 1e-12));
  ASSERT_EQ(Model().bodies().size(), 10u);
  EXPECT_EQ(Model().bodies()[8].name, "finger_left");
  // finger centres at +-(opening / 2 + thickness / 2) along the TCP y axis, 1 cm - length / 2 along its z axis
  const std::vector<Eigen::Isometry3d> poses = Model().BodyPoses(kHome, 0.06);
  const Eigen::Isometry3d tcp = Model().Tcp(kHome);
  EXPECT_TRUE((tcp.inverse() * poses[8]).translation().isApprox(Eigen::Vector3d(0, 0.034, -0.0125), 1e-12));
  EXPECT_TRUE((tcp.inverse() * poses[9]).translation().isApprox(Eigen::Vector3d(0, -0.034, -0.0125), 1e-12));

  // an 8 cm wide part held between the fingers touches them only when they close below 8 cm
  CollisionScene scene(Model());
  Obstacle part = Box("part", {0.01, 0.08, 0.02}, {0, 0, 0});
  part.pose = tcp;
  scene.Add(part);
  EXPECT_FALSE(scene.Check(kHome, 0.085, false).collides);
  EXPECT_EQ(scene.Check(kHome, 0.075, false).pair, "finger_left|part");
}

TEST(CollisionScene, BoxOnTheForearmCollidesAndFiveCentimetresUpClearsIt) {
  // a 10 cm box whose bottom is 1 cm into the top of the forearm (z = 0.514159 + 0.045), over its middle
  CollisionScene scene(Model());
  const double bottom = kElbowZ + kForearmRadius - 0.01;
  scene.Add(Box("box", {0.1, 0.1, 0.1}, {0.2, 0, bottom + 0.05}));
  CollisionReport r = scene.Check(kHome, kOpen, true);
  EXPECT_TRUE(r.collides);
  EXPECT_EQ(r.pair, "forearm|box");
  EXPECT_EQ(r.nearest, "box");
  EXPECT_EQ(r.min_distance_m, 0);
  EXPECT_EQ(scene.DistanceTo(kHome, kOpen, "box"), 0);

  // 5 cm higher: a 4 cm gap above the forearm; every other body is farther (upper arm 9 cm aside, wrist_1 behind)
  scene.Clear();
  scene.Add(Box("box", {0.1, 0.1, 0.1}, {0.2, 0, bottom + 0.05 + 0.05}));
  r = scene.Check(kHome, kOpen, true);
  EXPECT_FALSE(r.collides);
  EXPECT_EQ(r.pair, "");
  EXPECT_NEAR(r.min_distance_m, 0.04, 0.002);
  EXPECT_EQ(r.nearest, "box");
  EXPECT_NEAR(scene.DistanceTo(kHome, kOpen, "box"), 0.04, 0.002);
  EXPECT_FALSE(scene.Check(kHome, kOpen, false).collides);
  EXPECT_THROW(scene.DistanceTo(kHome, kOpen, "cap-9"), std::invalid_argument);
}

TEST(CollisionScene, TableTouchesTheFingersAtTcpHeightZero) {
  // table top at z = 0; the finger tips are 1 cm below the TCP
  CollisionScene scene(Model());
  scene.Add(Box("table", {1.5, 1.5, 0.1}, {0.3, 0, -0.05}));
  const CollisionReport low = scene.Check(TopDown({0.5, 0, 0.0}), kOpen, true);
  EXPECT_TRUE(low.collides);
  EXPECT_EQ(low.pair, "finger_left|table");
  const CollisionReport high = scene.Check(TopDown({0.5, 0, 0.10}), kOpen, true);
  EXPECT_FALSE(high.collides);
  EXPECT_EQ(high.nearest, "table");
  EXPECT_GT(high.min_distance_m, 0.05);
  // at home nothing is near the table: the mounted base and shoulder stand on it and are not checked
  EXPECT_FALSE(scene.Check(kHome, kOpen, false).collides);
}

TEST(CollisionScene, HeldObjectCollidesWhereTheGripperDoesNot) {
  // TCP 0.20 m above the table pointing down: finger tips at z = 0.19. A cap whose top is at z = 0.12.
  CollisionScene scene(Model());
  scene.Add(Box("cap-1", {0.06, 0.06, 0.06}, {0.5, 0, 0.09}));
  const Joints q = TopDown({0.5, 0, 0.20});
  EXPECT_FALSE(scene.Check(q, kOpen, false).collides);
  // a 10 cm peg held 4 cm below the TCP reaches down to z = 0.20 - 0.04 - 0.05 = 0.11, into the cap
  scene.SetHeld(Box("peg-1", {0.03, 0.03, 0.10}, {0, 0, 0.04}));
  const CollisionReport r = scene.Check(q, kOpen, true);
  EXPECT_TRUE(r.collides);
  EXPECT_EQ(r.pair, "peg-1|cap-1");
  EXPECT_EQ(scene.DistanceTo(q, kOpen, "cap-1"), 0);
  scene.SetHeld(std::nullopt);
  EXPECT_FALSE(scene.Check(q, kOpen, false).collides);
}

TEST(CollisionScene, HeldObjectIsNotCheckedAgainstTheGripperButIsAgainstTheArm) {
  CollisionScene scene(Model());
  const Joints q = TopDown({0.5, 0, 0.20});
  // 12 cm wide across 8.5 cm open fingers: touches both fingers, which hold it
  scene.SetHeld(Box("bar", {0.03, 0.12, 0.05}, {0, 0, 0}));
  EXPECT_FALSE(scene.Check(q, kOpen, false).collides);
  // 25 cm long along the tool axis: reaches 12.5 cm back from the TCP, past the flange (9.5 cm) into wrist_3
  scene.SetHeld(Box("bar", {0.03, 0.03, 0.25}, {0, 0, 0}));
  EXPECT_EQ(scene.Check(q, kOpen, false).pair, "bar|wrist_3");
}

TEST(CollisionScene, IgnoredObstaclesAreNeitherHitNorNearest) {
  CollisionScene scene(Model());
  scene.Add(Box("box", {0.1, 0.1, 0.1}, {0.2, 0, kElbowZ + kForearmRadius - 0.01 + 0.05}));  // into the forearm
  // beside the forearm: its near face 3 cm from the forearm's side (y = 0.045)
  scene.Add(Box("cap-1", {0.1, 0.1, 0.1}, {0.2, kForearmRadius + 0.03 + 0.05, kElbowZ}));
  EXPECT_EQ(scene.Check(kHome, kOpen, false).pair, "forearm|box");
  scene.SetIgnored({"box"});
  const CollisionReport r = scene.Check(kHome, kOpen, true);
  EXPECT_FALSE(r.collides);
  EXPECT_EQ(r.nearest, "cap-1");
  EXPECT_NEAR(r.min_distance_m, 0.03, 0.002);
  EXPECT_EQ(scene.DistanceTo(kHome, kOpen, "box"), 0);  // asked by name, ignored or not
  scene.SetIgnored({"box", "cap-1"});
  EXPECT_EQ(scene.Check(kHome, kOpen, true).min_distance_m, std::numeric_limits<double>::infinity());
  scene.SetIgnored({});
  EXPECT_TRUE(scene.Check(kHome, kOpen, false).collides);
}

TEST(CollisionScene, FoldedElbowCollidesWithTheBase) {
  CollisionScene scene(Model());
  // adjacent links overlap at every joint by construction; those pairs are skipped
  EXPECT_FALSE(scene.Check(kHome, kOpen, false).collides);
  const auto& allowed = Model().allowed_pairs();
  EXPECT_NE(std::find(allowed.begin(), allowed.end(), std::pair{2, 0}), allowed.end());  // upper_arm, base
  EXPECT_EQ(std::find(allowed.begin(), allowed.end(), std::pair{3, 0}), allowed.end());  // forearm, base
  // q3 = pi folds the forearm back down the upper arm onto the base axis: it ends (with its 4.5 cm cap) at
  // z = d1 - a2 + a3 - 0.045 = 0.0769, inside the base column (top at d1 = 0.0892)
  const Joints folded = (Joints() << 0, -kPi / 2, kPi, 0, -kPi / 2, 0).finished();
  const CollisionReport r = scene.Check(folded, kOpen, false);
  EXPECT_TRUE(r.collides);
  EXPECT_EQ(r.pair, "forearm|base");
  EXPECT_EQ(r.nearest, "base");
}

TEST(InflatedSize, GrowsBySigmasOfPositionAndAngle) {
  std::array<double, 36> cov{};
  cov[0] = 0.01 * 0.01;  // sigma_x = 1 cm
  const Eigen::Vector3d size(0.1, 0.1, 0.1);
  EXPECT_TRUE(InflatedSize(size, cov).isApprox(Eigen::Vector3d(0.16, 0.1, 0.1), 1e-12));  // 2 * 3 * 0.01
  EXPECT_TRUE(InflatedSize(size, cov, 1.0).isApprox(Eigen::Vector3d(0.12, 0.1, 0.1), 1e-12));
  // the box turned 90 deg about z: base x is its y axis
  const Eigen::Matrix3d yaw90 = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_TRUE(InflatedSize(size, cov, 3.0, yaw90).isApprox(Eigen::Vector3d(0.1, 0.16, 0.1), 1e-12));

  // sigma_yaw = 0.01 rad on a 0.2 x 0.1 x 0.05 box, turned by up to 0.03 rad: along x the top face spans
  // 0.2 cos 0.03 + 0.1 sin 0.03 = 0.202910, along y 0.1 cos 0.03 + 0.2 sin 0.03 = 0.105954
  std::array<double, 36> yaw{};
  yaw[35] = 0.01 * 0.01;
  const Eigen::Vector3d grown = InflatedSize({0.2, 0.1, 0.05}, yaw);
  EXPECT_NEAR(grown.x(), 0.2 * std::cos(0.03) + 0.1 * std::sin(0.03), 1e-12);
  EXPECT_NEAR(grown.x() - 0.2, 0.0029096, 1e-6);
  EXPECT_NEAR(grown.y() - 0.1, 0.0059541, 1e-6);
  EXPECT_DOUBLE_EQ(grown.z(), 0.05);
  // a yaw that is barely observable (sigma 0.8 rad): the face grows to its diagonal, no further
  yaw[35] = 0.8 * 0.8;
  const Eigen::Vector3d round = InflatedSize({0.03, 0.04, 0.012}, yaw);
  EXPECT_NEAR(round.x(), 0.05, 1e-12);
  EXPECT_NEAR(round.y(), 0.05, 1e-12);
}

}  // namespace
}  // namespace groundcell::geometry
