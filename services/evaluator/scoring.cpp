#include "scoring.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "gc_records_fast.hpp"
#include "groundcell/units.hpp"

namespace groundcell::evaluator {

namespace {

constexpr double kPi = 3.14159265358979323846;
/** Without a position tolerance of its own, a predicate allows this much (about the bore's play). */
constexpr double kDefaultPositionTol_m = 0.002;
// retreat@1.0 lifts the TCP 5 cm straight up; with execution noise, 3 cm of rise at the end is a retreat
constexpr double kRetreatRise_m = 0.03;

const nlohmann::json* StateOf(const nlohmann::json& executed, uint32_t instance) {
  for (const auto& s : executed.at("end_state")) {
    if (s.at("instance_id").get<uint32_t>() == instance) return &s;
  }
  return nullptr;
}

std::string F(const char* fmt, double a, double b = 0, double c = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

/** The insertion feature of instance `instance` at its end pose: where it is and which way it points. */
struct Feature {
  Eigen::Vector3d at = Eigen::Vector3d::Zero();
  Eigen::Vector3d along = -Eigen::Vector3d::UnitZ();
  double diameter_m = 0;
};

std::optional<Feature> FeatureOf(const nlohmann::json& state, const std::string& asset, const AssetLibrary& assets) {
  // an instance's pose is the centre of its box (scene.idl); the asset frame is offset from it by
  // the centre of the asset's bounds
  Eigen::Isometry3d pose = PoseOf(state.at("pose"));
  Feature f;
  f.at = pose.translation();
  f.along = pose.rotation() * -Eigen::Vector3d::UnitZ();
  if (const Asset* a = assets.Find(asset)) {
    pose = pose * Eigen::Translation3d(-a->Bounds().center());
    if (const AssetPart* part = a->FirstPart(AssetPart::Kind::kInsertionFeature)) {
      f.at = pose * part->pose.xyz;
      f.along = (pose.rotation() * part->axis).normalized();
      f.diameter_m = part->diameter_m;
    }
  }
  return f;
}

}  // namespace

double LengthOf(const nlohmann::json& q) {
  if (!q.value("has_value", false)) return 0;
  Unit u{};
  if (!idl::FromString(q.at("unit").get<std::string>(), u)) return 0;
  return ToSi(q.at("value").get<double>(), u, Dimension::kLength).value_or(0.0);
}

Eigen::Isometry3d PoseOf(const nlohmann::json& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const auto& p = pose.at("position");
  const auto& o = pose.at("orientation");
  t.translation() = Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
  const Eigen::Quaterniond q(o[3].get<double>(), o[0].get<double>(), o[1].get<double>(), o[2].get<double>());
  if (q.norm() > 1e-9) t.linear() = q.normalized().toRotationMatrix();
  return t;
}

Score ScoreGoal(const nlohmann::json& goal, const nlohmann::json& executed,
                const std::map<uint32_t, std::string>& assets_of, const CellConfig& cell, const AssetLibrary& assets) {
  Score s;
  s.predicate = goal.at("text").get<std::string>();
  const std::string kind = goal.at("kind");
  if (kind == "retreated") {  // no subject: the TCP itself, which must end lifted clear of its last low point
    const auto& path = executed.at("tcp_path");
    if (path.empty()) {
      s.measured = "no executed path";
      return s;
    }
    size_t i = path.size() - 1;
    while (i > 0 && path[i - 1].at("xyz")[2].get<double>() <= path[i].at("xyz")[2].get<double>() + 1e-4) --i;
    const double end_z = path.back().at("xyz")[2].get<double>();
    const double rise = end_z - path[i].at("xyz")[2].get<double>();
    s.pass = rise >= kRetreatRise_m;
    s.measured = F("the TCP rose %.1f mm at the end", rise * 1000) + F(" (min %.0f mm)", kRetreatRise_m * 1000) +
                 F(", to z %.3f m", end_z);
    return s;
  }
  const uint32_t subject = goal.at("subject").get<uint32_t>();
  const nlohmann::json* state = StateOf(executed, subject);
  if (state == nullptr) {
    s.measured = "instance " + std::to_string(subject) + " is not in the simulated end state";
    return s;
  }
  const auto asset = assets_of.find(subject);
  const std::string asset_name = asset == assets_of.end() ? "" : asset->second;
  const nlohmann::json& tol = goal.at("tolerance");
  const bool held = state->at("held").get<bool>();
  if (kind == "grasped") {
    s.pass = held && executed.at("held_instance").get<uint32_t>() == subject;
    s.measured = held ? "held in the gripper" : "not held";
    return s;
  }
  if (kind == "released") {
    s.pass = !held;
    s.measured = held ? "still held" : "released";
    return s;
  }
  const std::string fixture = goal.at("target_fixture");
  const FixtureConfig* socket = fixture.empty() ? nullptr : cell.Fixture(fixture);
  if (socket == nullptr) {
    s.measured = "'" + kind + "' needs a fixture target; " + (fixture.empty() ? "none named" : "no fixture " + fixture);
    return s;
  }
  const FixtureOpening open = OpeningOf(*socket, assets);
  const std::optional<Feature> f = FeatureOf(*state, asset_name, assets);
  const Eigen::Vector3d rel = f->at - open.top;
  const double depth = rel.dot(open.axis);  // > 0: below the opening, into the socket
  const double radial = (rel - open.axis * depth).norm();
  const double axis_err = std::acos(std::clamp(f->along.dot(open.axis), -1.0, 1.0)) * 180.0 / kPi;
  s.depth_m = depth;
  s.position_error_m = radial;
  s.axis_error_deg = axis_err;
  double pos_tol = tol.value("position_tol_m", 0.0);
  if (pos_tol <= 0) pos_tol = kDefaultPositionTol_m;
  if (kind == "inserted") {
    double axis_max = tol.value("axis_error_max_deg", 0.0), dmin = tol.value("depth_min_m", 0.0),
           dmax = tol.value("depth_max_m", 0.0);
    if (!tol.value("present", false) || dmax <= 0) {
      const Asset* a = assets.Find(asset_name);
      if (a == nullptr || !a->insertion) {
        s.measured = "no insertion tolerance for " + (asset_name.empty() ? "the object" : asset_name);
        return s;
      }
      axis_max = a->insertion->axis_error_max_deg;
      dmin = a->insertion->depth_min_m;
      dmax = a->insertion->depth_max_m;
    }
    s.pass = axis_err <= axis_max && depth >= dmin && depth <= dmax && radial <= pos_tol;
    s.measured = F("axis error %.2f deg (max %.1f), ", axis_err, axis_max) +
                 F("depth %.1f mm (%.1f", depth * 1000, dmin * 1000) + F(" to %.1f mm), ", dmax * 1000) +
                 F("off the axis %.2f mm (max %.1f)", radial * 1000, pos_tol * 1000);
    return s;
  }
  if (kind == "at") {  // the task's at(): carried to the target, over its axis at any height above its opening
    const double height = -depth;
    const double tol = std::max(pos_tol, 0.003);
    s.pass = height >= -tol && radial <= tol;
    s.measured = F("%.1f mm above the opening, ", height * 1000) +
                 F("off the axis %.2f mm", radial * 1000) + F(" (max %.1f)", tol * 1000);
    return s;
  }
  if (kind == "above") {
    const double want = LengthOf(goal.at("offset"));
    const double height = -depth;
    const double tol_h = std::max(pos_tol, 0.003);
    s.pass = std::abs(height - want) <= tol_h && radial <= std::max(pos_tol, 0.003);
    s.measured = F("%.1f mm above the opening (wanted %.1f mm), ", height * 1000, want * 1000) +
                 F("off the axis %.2f mm", radial * 1000);
    return s;
  }
  if (kind == "placed") {
    s.pass = !held && radial <= std::max(pos_tol, 0.01) && std::abs(depth) <= 0.01;
    s.measured = std::string(held ? "still held, " : "") + F("%.1f mm from the fixture's axis, ", radial * 1000) +
                 F("%.1f mm from its top", depth * 1000);
    return s;
  }
  s.measured = "no observable predicate '" + kind + "' in this evaluator";
  return s;
}

double ClosestApproach(const std::vector<Eigen::Vector3d>& points, double radius, const nlohmann::json& box) {
  const Eigen::Isometry3d pose = PoseOf(box.at("pose"));
  const auto& size = box.at("size");
  const Eigen::Vector3d half(size[0].get<double>() / 2, size[1].get<double>() / 2, size[2].get<double>() / 2);
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d local = pose.inverse() * p;
    const Eigen::Vector3d outside = (local.cwiseAbs() - half).cwiseMax(0.0);
    double d = outside.norm();
    if (d == 0) d = -(half - local.cwiseAbs()).minCoeff();  // inside: how deep
    best = std::min(best, d - radius);
  }
  return best;
}

}  // namespace groundcell::evaluator
