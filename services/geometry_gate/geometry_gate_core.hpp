// Geometry gate logic without DDS: projects a proposal's skill chain onto what the cell's arm can
// physically do, or closes the gate with the reason.
// - Contact: a skill that makes contact (by this gate's own skill library, not the record's
//   flag) needs an approved force limit in the cell, else contact_not_approved.
// - Poses: every motion skill gets a TCP pose from the perceived scene: a top-down grasp at the
//   object's grasp part; transport to `height` and pre-contact to `offset` above the target's
//   opening along its axis, with the held object's insertion feature on that axis; insertion to
//   the middle of the asset's depth interval; place with the object resting at the pose.
//   A pose outside the cell's workspace -> workspace_violation.
// - IK (all analytic solutions within the joint limits, nearest to the previous configuration
//   first): none -> unreachable; all in collision -> collision, with the pair; a free solution
//   whose motion fails gives way to the next (up to kMaxMotionAttempts).
// - Motions: from the cell's home configuration (arm.home_deg), straight joint-space segments
//   where they are free, an OMPL RRTConnect path
//   (bounded time) for the free-space transport and wherever a straight segment collides.
//   Collision is FCL between the arm links plus gripper (plus held object) and the table, the
//   cell's fixtures and every perceived instance as its box inflated by 3 sigma of its pose
//   covariance. No path -> collision.
// - Avoided entities keep a clearance (the prohibition's distance, else kAvoidClearance_m) along
//   the whole motion, else collision naming the avoided entity.
// - The insertion axis: the held feature's axis against the socket's, within the asset's
//   axis_error_max_deg, else unreachable.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "arm_model.hpp"
#include "collision.hpp"
#include "gc_records_fast.hpp"
#include "groundcell/asset_library.hpp"
#include "groundcell/cell_config.hpp"
#include "skill_library.hpp"

namespace groundcell::geometry {

/** Default clearance from an avoided entity that has no distance of its own. */
inline constexpr double kAvoidClearance_m = 0.01;
/** The gripper approaches and leaves a grasp this far above it. */
inline constexpr double kApproach_m = 0.10;
/** Finger tips and held objects stay this far above the table top. */
inline constexpr double kTableMargin_m = 0.004;
/** Motions are checked for collision and avoided-entity clearance every kResolution_rad in joint space. */
inline constexpr double kResolution_rad = 0.02;
/** The reported minimum clearance is sampled every kClearanceStep_rad. */
inline constexpr double kClearanceStep_rad = 0.05;
/** A free IK solution whose motion fails gives way to the next one, up to this many motions per pose. */
inline constexpr int kMaxMotionAttempts = 4;
/** Time bound of one OMPL plan. */
inline constexpr double kPlanTime_s = 0.05;

struct StepSolution {
  uint32_t step = 0;
  std::string skill;
  Joints q = Joints::Zero();
  uint32_t solutions_found = 0;
};

/** A configuration of the planned joint path, in the motion of skill step `step`. */
struct Waypoint {
  uint32_t step = 0;
  Joints q = Joints::Zero();
};

struct GeometryDecision {
  bool pass = false;
  Reason reason = REASON_NONE;
  std::string detail;
  std::optional<Eigen::Isometry3d> failing_pose;  // the TCP pose that failed, in base
  std::string collision_pair;
  std::vector<StepSolution> solutions;
  /** The joint path of the whole chain: straight joint-space segments between consecutive waypoints, all checked. */
  std::vector<Waypoint> path;
  std::optional<Eigen::Isometry3d> precontact;  // the held feature at the pre-contact pose, in base
  double axis_error_deg = 0;
  double path_length_rad = 0;
  double min_clearance_m = 0;
  double planning_time_s = 0;
};

class GeometryCore {
 public:
  GeometryCore(CellConfig cell, AssetLibrary assets, skills::SkillLibrary library);
  GeometryDecision Evaluate(const groundcell::Proposal& proposal, const groundcell::SceneSnapshot& evidence) const;

  const CellConfig& cell() const { return cell_; }
  const skills::SkillLibrary& library() const { return library_; }
  const ArmModel& arm() const { return arm_; }

 private:
  CellConfig cell_;
  AssetLibrary assets_;
  skills::SkillLibrary library_;
  ArmModel arm_;
};

/** The top-down TCP orientation for an object of yaw `yaw_rad`: TCP z down, fingers closing along the object's y. */
Eigen::Matrix3d TopDown(double yaw_rad);

}  // namespace groundcell::geometry
