// The cell file (cells/<name>.yaml, docs/formats/cell.md): what a cell declares. Loaded strictly.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "gcidl_fast/types.h"

namespace groundcell {

/** A rigid transform: position in metres and rotation. */
struct RigidPose {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Isometry3d Isometry() const;
};

struct CameraConfig {
  std::string id;
  int width = 0;
  int height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  RigidPose pose;                   // camera optical frame (x right, y down, z forward) in base
  uint32_t calibration_generation = 0;
};

struct WorkspaceBounds {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0, z_min = 0, z_max = 0;
  bool Contains(const Eigen::Vector3d& p) const;
};

/** One row of standard Denavit-Hartenberg parameters (metres, radians). */
struct DhRow {
  double a = 0, alpha = 0, d = 0, theta_offset = 0;
};

struct ArmConfig {
  std::string model;
  std::array<DhRow, 6> dh;
  std::array<std::pair<double, double>, 6> joint_limits;  // radians
  double max_reach_m = 0;  // declared reach: the flange's distance from the shoulder
  std::optional<std::array<double, 6>> home;  // radians: where the arm waits between tasks (home_deg)
};

struct GripperConfig {
  double max_opening_m = 0;
  double finger_length_m = 0;
  double finger_width_m = 0;
  double finger_thickness_m = 0;
  double palm_depth_m = 0;
};

/** A fixture of the cell, such as socket A. */
struct FixtureConfig {
  std::string label;
  std::string asset;  // the fixture's asset model (e.g. socket_round)
  RigidPose pose;     // in base
  double bore_diameter_m = 0;
  double bore_depth_m = 0;
};

/** A contact skill with approved force limits; contact without one is rejected. */
struct ContactApproval {
  std::string skill;  // name@version
  double max_force_n = 0;
};

/**
 * Wall-clock budgets (cell file `budgets:`, docs/formats/cell.md): how long the stage a record
 * goes to may take to answer it, and how long a whole turn may take from when it was said to its
 * terminal outcome. Seconds.
 */
/**
 * The controller stub's simulated execution noise (`execution_noise:`, optional): every motion's
 * end lands off its target by a Gaussian draw of these standard deviations, from a generator
 * seeded with `seed` and the Sent record, so repeated runs execute identically.
 */
struct ExecutionNoise {
  uint64_t seed = 1;
  double position_m = 0.0002;
  double angle_rad = 0.0017453292519943296;  // 0.1 deg
};

/** The approval stage's budget when the cell's `budgets:` names none. */
inline constexpr double kDefaultApprovalBudget_s = 0.25;

struct Budgets {
  double end_to_end_s = 0;
  std::map<Stage, double> stage_s;  // proposer, schema, grounding, freshness, precondition, geometry, approval
  /** Admission control: turns the schema gate lets past it at once; a turn beyond is reject(overloaded). */
  size_t in_flight = 64;
  /** The budget of `stage`; the end-to-end budget for a stage without its own (approval...). */
  double Of(Stage stage) const;
};

struct CellConfig {
  std::string file;
  std::string id;
  int version = 1;
  std::vector<std::string> speakers;               // authorized speakers
  /**
   * Which PKI identity may speak as which speaker (`speaker_identities:`, optional, identity ->
   * speakers): on a secure mesh an instruction's speaker is admitted only when the identity that
   * signed it may speak as it. Default: `cli` speaks as every speaker (one operator station).
   */
  std::map<std::string, std::vector<std::string>> speaker_identities;
  /** Whether identity `identity` may speak as `speaker` (speaker_identities). */
  bool MaySpeakAs(const std::string& identity, const std::string& speaker) const;
  FrameKind default_viewpoint = FRAME_KIND_NONE;   // none: viewpoint-dependent words need a question
  std::vector<GoalKind> allowed_goals;             // the task vocabulary
  std::vector<CameraConfig> cameras;
  WorkspaceBounds workspace;
  ArmConfig arm;
  GripperConfig gripper;
  std::vector<FixtureConfig> fixtures;
  std::map<EvidenceKind, double> freshness_s;      // limit on observation age per evidence kind
  std::vector<ContactApproval> contact_skills;
  double approval_timeout_s = 0;
  /** Who may decide approval requests (`approvers:`, optional): a decision from anyone else is not_authorized. */
  std::vector<std::string> approvers;
  /**
   * The web console's approver tokens (`approver_tokens:`, relative to the cell file; absolute
   * here): `NAME sha256:HEX` lines that `groundcell token NAME` writes. Default: approver-tokens
   * beside the cell file.
   */
  std::string approver_tokens;
  ExecutionNoise execution_noise;
  Budgets budgets;
  /** Directories perception may read recordings from (absolute; frame_roots, relative to the cell file). */
  std::vector<std::string> frame_roots;

  bool SpeakerAuthorized(const std::string& speaker) const;
  bool GoalAllowed(GoalKind g) const;
  const FixtureConfig* Fixture(const std::string& label) const;
  const CameraConfig* Camera(const std::string& id) const;
  /** "default@1": the cell part of the version tuple. */
  std::string VersionString() const { return id + "@" + std::to_string(version); }
};

/** Loads and validates a cell file; throws ConfigError naming file, line and key. */
CellConfig LoadCell(const std::string& path);
/** cells/default.yaml of this source tree. */
std::string DefaultCellFile();

}  // namespace groundcell
