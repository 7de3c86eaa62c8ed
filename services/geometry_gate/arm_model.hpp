// Collision geometry of a UR-class arm and its parallel gripper, placed from the cell's DH table and
// gripper dimensions. Radii are UR5 public dimensions, rounded up:
//   base       r 0.075  column on the base axis from the table top to the shoulder (d1)
//   shoulder   r 0.075  joint 2 housing: 0.15 long on joint 2's axis, centred on frame 1
//   upper_arm  r 0.060  frame 1 -> frame 2 origin (along a2)
//   forearm    r 0.045  frame 2 -> frame 3 origin (along a3)
//   wrist_1    r 0.045  frame 3 -> frame 4 origin (along d4)
//   wrist_2    r 0.045  frame 4 -> frame 5 origin (along d5)
//   wrist_3    r 0.045  frame 5 -> flange (along d6)
// Each link cylinder is its segment lengthened by its radius at the far end, which covers the next joint; its
// near end is inside the previous link's (the shoulder housing for the upper arm), so the chain contains the
// capsules around the segments. wrist_3 ends flat at the flange. The DH line is an approximation: a real UR5's
// upper arm runs 0.136 m off it along joint 2's axis.
// Base and shoulder are mounted: they stand on the table and only turn about the base axis, so they are checked
// against the arm, never against obstacles (their clearance to the table would be a constant 1.4 cm).
// Gripper, on the flange z axis: palm box (max_opening + 2 finger_thickness) along y, 0.05 along x,
// palm_depth along z; two fingers finger_width (x) by finger_thickness (y) by finger_length (z) below it,
// their inner faces opening_m apart along the flange y axis.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "groundcell/cell_config.hpp"
#include "kinematics.hpp"

namespace groundcell::geometry {

/** The fingers close on a point (the TCP) this far above their tips. */
inline constexpr double kTcpAboveTips_m = 0.01;
/** Link index of the bodies that ride on the TCP. */
inline constexpr int kToolLink = 7;
/** bodies() starts with this many link bodies (base .. wrist_3); the gripper's follow. */
inline constexpr int kLinkBodies = 7;

/** Collision bodies of the arm and the gripper, in the frame of the link they ride on. */
struct Body {
  std::string name;
  int link = 0;  // 0..6: frame index of Frames(); kToolLink = tool (TCP)
  enum class Shape { kBox, kCylinder, kSphere } shape = Shape::kBox;
  Eigen::Vector3d size =
      Eigen::Vector3d::Zero();  // box: full extents; cylinder (along z): radius, length, 0; sphere: radius, 0, 0
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
  int finger = 0;        // +1 left (+y), -1 right finger: moved by finger * opening / 2 along y of its frame
  bool mounted = false;  // base, shoulder: checked against the arm only
};

class ArmModel {
 public:
  ArmModel(const ArmConfig& arm, const GripperConfig& gripper);
  const ArmKinematics& kinematics() const { return kinematics_; }
  /** TCP in the flange frame: along flange z by palm_depth + finger_length - kTcpAboveTips_m (the point the fingers close on). */
  const Eigen::Isometry3d& tcp() const { return tcp_; }
  /** TCP in base. */
  Eigen::Isometry3d Tcp(const Joints& q) const { return kinematics_.Forward(q) * tcp_; }
  Eigen::Isometry3d FlangeForTcp(const Eigen::Isometry3d& tcp_in_base) const { return tcp_in_base * tcp_.inverse(); }
  /** Links + palm + two fingers, in this order. */
  const std::vector<Body>& bodies() const { return bodies_; }
  /** World poses of every body at q; fingers at `opening_m` apart. */
  std::vector<Eigen::Isometry3d> BodyPoses(const Joints& q, double opening_m) const;
  /** Pairs (i, j), i > j, of body indices that touch by construction and are skipped in self-collision: bodies on
      the same or adjacent links, and base / upper arm (the upper arm starts on the shoulder axis, above the base). */
  const std::vector<std::pair<int, int>>& allowed_pairs() const { return allowed_pairs_; }

 private:
  ArmKinematics kinematics_;
  Eigen::Isometry3d tcp_;
  std::vector<Body> bodies_;
  std::vector<std::pair<int, int>> allowed_pairs_;
};

}  // namespace groundcell::geometry
