// Forward and closed-form inverse kinematics of a UR-class arm from the cell's standard
// Denavit-Hartenberg table (cells/<name>.yaml, arm.dh): A_i = Rz(q_i + theta_offset_i) Tz(d_i) Tx(a_i) Rx(alpha_i).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "groundcell/cell_config.hpp"

namespace groundcell::geometry {

/** Joint angles, radians. */
using Joints = Eigen::Matrix<double, 6, 1>;

/** An IK solution is kept only if Forward reproduces the pose this closely. */
inline constexpr double kIkTolerance_m = 1e-6;
inline constexpr double kIkTolerance_rad = 1e-6;

class ArmKinematics {
 public:
  /** Throws std::invalid_argument unless the DH table has the UR structure: alpha = [pi/2, 0, 0, pi/2, -pi/2, 0],
      a1 = a4 = a5 = a6 = 0, d2 = d3 = 0, and a2, a3, d1, d4, d5, d6 nonzero. */
  explicit ArmKinematics(const ArmConfig& arm);
  /** Flange (tool0) pose in base for joint angles q. */
  Eigen::Isometry3d Forward(const Joints& q) const;
  /** The 7 frames base, after joint 1..6 (the last one is the flange), for link geometry. */
  std::array<Eigen::Isometry3d, 7> Frames(const Joints& q) const;
  /** Every analytic IK solution (up to 8 branches: shoulder, wrist, elbow) of the flange pose within the joint
      limits, with each ±2π equivalent the limits allow; each verified by Forward to kIkTolerance_m / _rad.
      At a wrist singularity (sin q5 ~ 0) only q4 + q6 is determined: q6 is the seed's (or 0). Sorted by
      joint-space (Euclidean) distance to the seed when given. Empty when unreachable. */
  std::vector<Joints> Inverse(const Eigen::Isometry3d& flange, const std::optional<Joints>& seed = std::nullopt) const;
  bool WithinLimits(const Joints& q) const;
  const ArmConfig& arm() const { return arm_; }

 private:
  /** Link transform A_i (i = 0..5) for DH angle theta (= q_i + theta_offset_i). */
  Eigen::Isometry3d Link(int i, double theta) const;

  ArmConfig arm_;
};

}  // namespace groundcell::geometry
