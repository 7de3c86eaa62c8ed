// Shared by the geometry tests: the default cell's arm model, its home configuration, a box
// obstacle and the top-down configuration for a TCP position.
#pragma once

#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "collision.hpp"

namespace groundcell::geometry::geotest {

constexpr double kPi = std::numbers::pi;
// upper arm straight up from (0, 0, d1) to (0, 0, 0.514159), forearm forward along +x to (0.39225, 0, 0.514159),
// tool pointing down
inline const Joints kHome = (Joints() << kPi, -kPi / 2, kPi / 2, -kPi / 2, -kPi / 2, 0).finished();

inline const ArmModel& Model() {
  static const CellConfig cell = LoadCell(DefaultCellFile());
  static const ArmModel model(cell.arm, cell.gripper);
  return model;
}

inline Obstacle Box(const std::string& name, const Eigen::Vector3d& size, const Eigen::Vector3d& at) {
  Obstacle o{name, Obstacle::Shape::kBox, size, Eigen::Isometry3d::Identity()};
  o.pose.translation() = at;
  return o;
}

/** Joints putting the TCP at p, pointing down (TCP z = -z), the solution nearest kHome. */
inline Joints TopDown(const Eigen::Vector3d& p) {
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
  tcp.translate(p);
  tcp.rotate(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()));
  const std::vector<Joints> s = Model().kinematics().Inverse(Model().FlangeForTcp(tcp), kHome);
  EXPECT_FALSE(s.empty());
  if (s.empty()) return kHome;
  EXPECT_TRUE(Model().Tcp(s.front()).isApprox(tcp, 1e-9));
  return s.front();
}

}  // namespace groundcell::geometry::geotest
