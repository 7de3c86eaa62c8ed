#include "arm_model.hpp"

#include <cmath>
#include <cstdlib>

namespace groundcell::geometry {
namespace {

constexpr double kBaseRadius_m = 0.075;
constexpr double kShoulderLength_m = 0.15;
constexpr double kPalmWidth_m = 0.05;
// the DH segments of frames 2..6 (rows 1..5): name and radius
constexpr struct {
  const char* name;
  double radius_m;
} kSegments[] = {{"upper_arm", 0.06}, {"forearm", 0.045}, {"wrist_1", 0.045}, {"wrist_2", 0.045}, {"wrist_3", 0.045}};

/** A cylinder body on `link` around the segment from -> to, lengthened by `extend` beyond `to`. */
Body Cylinder(std::string name, int link, double radius, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
              double extend) {
  const Eigen::Vector3d u = (to - from).normalized();
  const double length = (to - from).norm() + extend;
  Body b{std::move(name), link, Body::Shape::kCylinder, {radius, length, 0}, Eigen::Isometry3d::Identity(), 0, false};
  b.offset.translate(from + length / 2 * u);
  b.offset.rotate(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), u));
  return b;
}

Body Box(std::string name, int link, const Eigen::Vector3d& size, const Eigen::Vector3d& at, int finger = 0) {
  Body b{std::move(name), link, Body::Shape::kBox, size, Eigen::Isometry3d::Identity(), finger, false};
  b.offset.translate(at);
  return b;
}

}  // namespace

ArmModel::ArmModel(const ArmConfig& arm, const GripperConfig& gripper)
    : kinematics_(arm), tcp_(Eigen::Isometry3d::Identity()) {
  const GripperConfig& g = gripper;
  const double tcp_z = g.palm_depth_m + g.finger_length_m - kTcpAboveTips_m;
  tcp_.translate(Eigen::Vector3d(0, 0, tcp_z));

  bodies_.push_back(Cylinder("base", 0, kBaseRadius_m, {0, 0, 0}, {0, 0, arm.dh[0].d}, 0));
  bodies_.push_back(
      Cylinder("shoulder", 1, kBaseRadius_m, {0, 0, -kShoulderLength_m / 2}, {0, 0, kShoulderLength_m / 2}, 0));
  bodies_[0].mounted = bodies_[1].mounted = true;
  for (int i = 1; i < 6; ++i) {
    // frame i's origin in frame i + 1: A^-1 * 0 = Rx(-alpha) (-a, 0, -d)
    const DhRow& r = arm.dh[i];
    const Eigen::Vector3d from(-r.a, -r.d * std::sin(r.alpha), -r.d * std::cos(r.alpha));
    const double radius = kSegments[i - 1].radius_m;
    bodies_.push_back(
        Cylinder(kSegments[i - 1].name, i + 1, radius, from, Eigen::Vector3d::Zero(), i == 5 ? 0 : radius));
  }
  bodies_.push_back(Box("palm", 6, {kPalmWidth_m, g.max_opening_m + 2 * g.finger_thickness_m, g.palm_depth_m},
                        {0, 0, g.palm_depth_m / 2}));
  const Eigen::Vector3d finger(g.finger_width_m, g.finger_thickness_m, g.finger_length_m);
  const double finger_z = g.palm_depth_m + g.finger_length_m / 2 - tcp_z;
  bodies_.push_back(Box("finger_left", kToolLink, finger, {0, g.finger_thickness_m / 2, finger_z}, +1));
  bodies_.push_back(Box("finger_right", kToolLink, finger, {0, -g.finger_thickness_m / 2, finger_z}, -1));

  for (int i = 0; i < static_cast<int>(bodies_.size()); ++i) {
    for (int j = 0; j < i; ++j) {
      if (std::abs(bodies_[i].link - bodies_[j].link) <= 1 ||
          (bodies_[i].name == "upper_arm" && bodies_[j].name == "base")) {
        allowed_pairs_.emplace_back(i, j);
      }
    }
  }
}

std::vector<Eigen::Isometry3d> ArmModel::BodyPoses(const Joints& q, double opening_m) const {
  const std::array<Eigen::Isometry3d, 7> frames = kinematics_.Frames(q);
  const Eigen::Isometry3d tool = frames[6] * tcp_;
  std::vector<Eigen::Isometry3d> poses;
  poses.reserve(bodies_.size());
  for (const Body& b : bodies_) {
    const Eigen::Isometry3d& on = b.link == kToolLink ? tool : frames[b.link];
    poses.push_back(on * Eigen::Translation3d(0, b.finger * opening_m / 2, 0) * b.offset);
  }
  return poses;
}

}  // namespace groundcell::geometry
