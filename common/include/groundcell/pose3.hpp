// A record's Pose3 (position, unit quaternion x y z w, frame) to and from an Eigen rigid transform.
#pragma once

#include <Eigen/Geometry>

#include "gc_records_fast.hpp"

namespace groundcell {

/** `t` as a valid Pose3 in the base frame. */
inline groundcell::Pose3 ToPose3(const Eigen::Isometry3d& t) {
  groundcell::Pose3 p;
  p.frame().kind(FRAME_KIND_BASE);
  p.valid(true);
  p.position({t.translation().x(), t.translation().y(), t.translation().z()});
  const Eigen::Quaterniond q(t.rotation());
  p.orientation({q.x(), q.y(), q.z(), q.w()});
  return p;
}

/** `p` as a rigid transform (a zero quaternion reads as no rotation). */
inline Eigen::Isometry3d IsometryOf(const groundcell::Pose3& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position()[0], p.position()[1], p.position()[2]);
  const Eigen::Quaterniond q(p.orientation()[3], p.orientation()[0], p.orientation()[1], p.orientation()[2]);
  if (q.norm() > 1e-9) t.linear() = q.normalized().toRotationMatrix();
  return t;
}

}  // namespace groundcell
