// Collision and clearance of the arm, gripper and held object against named obstacles (FCL), and the
// inflation of an obstacle by its pose uncertainty.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "arm_model.hpp"

namespace groundcell::geometry {

/** A named obstacle in base. */
struct Obstacle {
  std::string name;
  enum class Shape { kBox, kCylinder } shape = Shape::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();          // box: full extents; cylinder (along z): radius, length, 0
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // of the centre
};

/** Box extents grown by k standard deviations of a 6x6 (x y z roll pitch yaw, row-major) pose covariance in base,
    for a box whose orientation in base is `box_rotation`: box axis i grows by 2 k sum_j |R_ji| sigma_pos_j (the
    position sigmas rotated into the box frame conservatively), plus, for every angle about box axis j != i (sigmas
    rotated the same way), what the box face perpendicular to j adds along i when turned by up to k sigma (at most
    pi/2): a cos(phi) + b sin(phi) - a, which never exceeds the face's diagonal, so an object whose yaw is barely
    observable (a round cap) grows to its circumscribed square, not without bound. */
Eigen::Vector3d InflatedSize(const Eigen::Vector3d& size, const std::array<double, 36>& covariance, double k = 3.0,
                             const Eigen::Matrix3d& box_rotation = Eigen::Matrix3d::Identity());

struct CollisionReport {
  bool collides = false;
  std::string pair;           // "forearm|cap-1", "finger_left|table", "wrist_3|upper_arm" (self): the first in body
                              // order (arm, gripper, held), then obstacle order; obstacles before self-collision
  double min_distance_m = 0;  // want_distance: smallest distance from the arm (but its mounted base and shoulder),
                              // gripper and held object to any obstacle not ignored; 0 when colliding, infinity
                              // without obstacles
  std::string nearest;        // the obstacle at min_distance_m (when colliding: the other side of `pair`)
};

/** A set of obstacles for one ArmModel, which must outlive the scene. Not for concurrent use while modified. */
class CollisionScene {
 public:
  explicit CollisionScene(const ArmModel& arm);
  ~CollisionScene();
  CollisionScene(CollisionScene&&) noexcept;
  CollisionScene& operator=(CollisionScene&&) noexcept;

  void Add(const Obstacle& o);
  void Clear();
  /** An object held by the gripper: geometry in the TCP frame; checked with the arm against the obstacles and
      against the arm's links, never against the gripper (palm, fingers) holding it. */
  void SetHeld(std::optional<Obstacle> held_in_tcp);
  /** Obstacles that may be touched at this moment (the grasped object at grasp time, the target socket during
      insertion). */
  void SetIgnored(std::vector<std::string> names);
  CollisionReport Check(const Joints& q, double opening_m, bool want_distance) const;
  /** Minimum distance (0 when touching) from arm (but base and shoulder), gripper and held object to one named
      obstacle, ignored or not (clearance from an avoided entity). Throws std::invalid_argument for an unknown name. */
  double DistanceTo(const Joints& q, double opening_m, const std::string& obstacle) const;
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  const ArmModel& arm() const { return *arm_; }

 private:
  struct Fcl;  // FCL geometry and broad phase, kept out of this header

  const ArmModel* arm_;
  std::vector<Obstacle> obstacles_;
  std::optional<Obstacle> held_;
  std::vector<std::string> ignored_;
  std::unique_ptr<Fcl> fcl_;
};

}  // namespace groundcell::geometry
