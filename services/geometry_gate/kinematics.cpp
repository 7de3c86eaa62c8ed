#include "kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace groundcell::geometry {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2 * std::numbers::pi;
// acos arguments beyond ±1 by less than this are rounding (a stretched elbow, a wrist point on the
// shoulder cylinder), not an unreachable pose
constexpr double kRounding = 1e-9;
// |sin q5| below this is a wrist singularity: acos near ±1 turns rounding into ~1e-8 rad, and treating up to 1e-7
// as singular moves the flange by far less than the IK tolerance
constexpr double kWristSingular = 1e-7;

bool Zero(double v) {
  return std::abs(v) < 1e-9;
}

/** acos of x clamped to [-1, 1]; nullopt when x is beyond ±1 by more than rounding. */
std::optional<double> Acos(double x) {
  if (!(std::abs(x) <= 1 + kRounding)) return std::nullopt;  // also NaN, inf
  return std::acos(std::clamp(x, -1.0, 1.0));
}

/** a in [-pi, pi). */
double Wrap(double a) {
  return a - kTwoPi * std::floor((a + kPi) / kTwoPi);
}

bool SameModulo2Pi(const Joints& a, const Joints& b) {
  for (int i = 0; i < 6; ++i) {
    if (std::abs(Wrap(a[i] - b[i])) > kRounding) return false;
  }
  return true;
}

bool Reproduces(const Eigen::Isometry3d& got, const Eigen::Isometry3d& want) {
  return (got.translation() - want.translation()).norm() < kIkTolerance_m &&
         Eigen::AngleAxisd(got.linear().transpose() * want.linear()).angle() < kIkTolerance_rad;
}

}  // namespace

ArmKinematics::ArmKinematics(const ArmConfig& arm) : arm_(arm) {
  const auto& dh = arm.dh;
  const std::array<double, 6> alpha = {kPi / 2, 0, 0, kPi / 2, -kPi / 2, 0};
  bool ur = Zero(dh[0].a) && Zero(dh[3].a) && Zero(dh[4].a) && Zero(dh[5].a) && Zero(dh[1].d) && Zero(dh[2].d);
  for (int i = 0; i < 6; ++i) ur = ur && Zero(dh[i].alpha - alpha[i]);
  for (double v : {dh[1].a, dh[2].a, dh[0].d, dh[3].d, dh[4].d, dh[5].d}) ur = ur && !Zero(v);
  if (!ur) {
    throw std::invalid_argument("arm '" + arm.model +
                                "': the closed-form IK needs a UR-class DH table (alpha = [90, 0, 0, 90, -90, 0] deg, "
                                "a1 = a4 = a5 = a6 = 0, d2 = d3 = 0, a2, a3, d1, d4, d5, d6 nonzero)");
  }
}

Eigen::Isometry3d ArmKinematics::Link(int i, double theta) const {
  const DhRow& r = arm_.dh[i];
  const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(r.alpha), sa = std::sin(r.alpha);
  Eigen::Isometry3d t;
  t.matrix() << ct, -st * ca, st * sa, r.a * ct,  //
      st, ct * ca, -ct * sa, r.a * st,            //
      0, sa, ca, r.d,                             //
      0, 0, 0, 1;
  return t;
}

Eigen::Isometry3d ArmKinematics::Forward(const Joints& q) const {
  return Frames(q)[6];
}

std::array<Eigen::Isometry3d, 7> ArmKinematics::Frames(const Joints& q) const {
  std::array<Eigen::Isometry3d, 7> f;
  f[0] = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) f[i + 1] = f[i] * Link(i, q[i] + arm_.dh[i].theta_offset);
  return f;
}

bool ArmKinematics::WithinLimits(const Joints& q) const {
  for (int i = 0; i < 6; ++i) {
    if (q[i] < arm_.joint_limits[i].first || q[i] > arm_.joint_limits[i].second) return false;
  }
  return true;
}

// Derivation (DH angles t_i = q_i + theta_offset_i; z1 = (sin t1, -cos t1, 0) is the axis of joints 2-4):
//   wrist point p5 = p6 - d6 z6 lies at d4 along z1:     p5 . z1 = d4            -> t1 (2 branches)
//   the flange lies at d4 + d6 cos t5 along z1:          p6 . z1 = d4 + d6 c5    -> t5 (2 branches)
//   z1 in the flange frame is (s5 c6, -s5 s6, c5):       x6 . z1, y6 . z1        -> t6
//   A1^-1 T (A5 A6)^-1 = A2 A3 A4 is planar in frame 1:  2-link law of cosines   -> t3 (2 branches), t2
//   its rotation is Rz(t2 + t3 + t4) Rx(pi/2)                                    -> t4
std::vector<Joints> ArmKinematics::Inverse(const Eigen::Isometry3d& flange, const std::optional<Joints>& seed) const {
  const auto& dh = arm_.dh;
  const double a2 = dh[1].a, a3 = dh[2].a, d4 = dh[3].d, d6 = dh[5].d;
  const Eigen::Vector3d p6 = flange.translation();
  const Eigen::Matrix3d& r = flange.linear();
  const Eigen::Vector3d p5 = p6 - d6 * r.col(2);
  const std::optional<double> shoulder = Acos(d4 / std::hypot(p5.x(), p5.y()));
  if (!shoulder) return {};

  std::vector<Joints> branches;
  for (double shoulder_sign : {1.0, -1.0}) {
    const double t1 = std::atan2(p5.y(), p5.x()) + kPi / 2 + shoulder_sign * *shoulder;
    const double s1 = std::sin(t1), c1 = std::cos(t1);
    const std::optional<double> wrist = Acos((p6.x() * s1 - p6.y() * c1 - d4) / d6);
    if (!wrist) continue;
    for (double wrist_sign : {1.0, -1.0}) {
      const double t5 = wrist_sign * *wrist, s5 = std::sin(t5);
      const double t6 = std::abs(s5) < kWristSingular
                            ? (seed ? (*seed)[5] : 0.0) + dh[5].theta_offset
                            : std::atan2(-(r(0, 1) * s1 - r(1, 1) * c1) / s5, (r(0, 0) * s1 - r(1, 0) * c1) / s5);
      const Eigen::Isometry3d t14 = Link(0, t1).inverse() * flange * (Link(4, t5) * Link(5, t6)).inverse();
      const double px = t14.translation().x(), py = t14.translation().y();
      const std::optional<double> elbow = Acos((px * px + py * py - a2 * a2 - a3 * a3) / (2 * a2 * a3));
      if (!elbow) continue;
      for (double elbow_sign : {1.0, -1.0}) {
        const double t3 = elbow_sign * *elbow;
        const double t2 = std::atan2(py, px) - std::atan2(a3 * std::sin(t3), a2 + a3 * std::cos(t3));
        const double t4 = std::atan2(t14(1, 0), t14(0, 0)) - t2 - t3;
        Joints q;
        q << t1, t2, t3, t4, t5, t6;
        for (int i = 0; i < 6; ++i) q[i] = Wrap(q[i] - dh[i].theta_offset);
        const bool seen =
            std::any_of(branches.begin(), branches.end(), [&](const Joints& b) { return SameModulo2Pi(b, q); });
        if (!seen && Reproduces(Forward(q), flange)) branches.push_back(q);
      }
    }
  }

  // every ±2π equivalent within the limits, joint by joint
  std::vector<Joints> out;
  for (const Joints& q : branches) {
    std::vector<Joints> partial{q};
    for (int i = 0; i < 6; ++i) {
      const auto [lo, hi] = arm_.joint_limits[i];
      std::vector<Joints> next;
      for (const Joints& p : partial) {
        for (double v = q[i] - kTwoPi * std::floor((q[i] - lo) / kTwoPi); v <= hi; v += kTwoPi) {
          next.push_back(p);
          next.back()[i] = v;
        }
      }
      partial.swap(next);
    }
    out.insert(out.end(), partial.begin(), partial.end());
  }
  if (seed) {
    std::stable_sort(out.begin(), out.end(),
                     [&](const Joints& a, const Joints& b) { return (a - *seed).norm() < (b - *seed).norm(); });
  }
  return out;
}

}  // namespace groundcell::geometry
