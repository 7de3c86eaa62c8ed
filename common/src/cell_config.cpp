#include "groundcell/cell_config.hpp"

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <set>

#include "gc_records_fast.hpp"
#include "groundcell/pose_yaml.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/yaml_config.hpp"

namespace groundcell {

Eigen::Isometry3d RigidPose::Isometry() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = rotation.toRotationMatrix();
  t.translation() = xyz;
  return t;
}

bool WorkspaceBounds::Contains(const Eigen::Vector3d& p) const {
  return p.x() >= x_min && p.x() <= x_max && p.y() >= y_min && p.y() <= y_max && p.z() >= z_min && p.z() <= z_max;
}

bool CellConfig::SpeakerAuthorized(const std::string& speaker) const {
  return std::find(speakers.begin(), speakers.end(), speaker) != speakers.end();
}

bool CellConfig::GoalAllowed(GoalKind g) const {
  return std::find(allowed_goals.begin(), allowed_goals.end(), g) != allowed_goals.end();
}

const FixtureConfig* CellConfig::Fixture(const std::string& label) const {
  for (const auto& f : fixtures) {
    if (f.label == label) return &f;
  }
  return nullptr;
}

const CameraConfig* CellConfig::Camera(const std::string& cam) const {
  for (const auto& c : cameras) {
    if (c.id == cam) return &c;
  }
  return nullptr;
}

double Budgets::Of(Stage stage) const {
  const auto it = stage_s.find(stage);
  return it == stage_s.end() ? end_to_end_s : it->second;
}

std::string DefaultCellFile() { return SourceRoot() + "/cells/default.yaml"; }

namespace {

CameraConfig LoadCamera(YamlMap m) {
  CameraConfig c;
  c.id = m.String("id");
  if (c.id.empty() || c.id.size() > 32) m.Fail("id", "camera ids are 1 to 32 characters");
  c.width = static_cast<int>(m.Int("width"));
  c.height = static_cast<int>(m.Int("height"));
  if (c.width < 16 || c.width > 8192 || c.height < 16 || c.height > 8192) m.Fail("width", "image size out of range");
  c.fx = m.Number("fx");
  c.fy = m.Number("fy");
  c.cx = m.Number("cx");
  c.cy = m.Number("cy");
  if (!(c.fx > 0 && c.fy > 0)) m.Fail("fx", "focal lengths must be positive (pixels)");
  if (c.cx < 0 || c.cx > c.width || c.cy < 0 || c.cy > c.height) m.Fail("cx", "principal point outside the image");
  c.calibration_generation = static_cast<uint32_t>(m.Int("calibration_generation"));
  YamlMap pose = m.Map("pose");
  c.pose = ReadPose(pose, /*allow_look_at=*/true);
  pose.Finish();
  m.Finish();
  return c;
}

}  // namespace

bool CellConfig::MaySpeakAs(const std::string& identity, const std::string& speaker) const {
  const auto it = speaker_identities.find(identity);
  return it != speaker_identities.end() && std::find(it->second.begin(), it->second.end(), speaker) != it->second.end();
}

CellConfig LoadCell(const std::string& path) {
  YamlMap root(LoadYamlFile(path), path, "");
  CellConfig c;
  c.file = path;
  c.id = root.String("cell");
  if (c.id.empty() || c.id.size() > 32) root.Fail("cell", "a cell id is 1 to 32 characters");
  c.version = static_cast<int>(root.Int("version"));
  if (c.version < 1) root.Fail("version", "must be 1 or more");
  c.speakers = root.StringList("speakers");
  for (const auto& s : c.speakers) {
    if (s.empty() || s.size() > 32) root.Fail("speakers", "speaker names are 1 to 32 characters");
  }
  if (std::optional<YamlMap> ids = root.OptMap("speaker_identities")) {
    for (const std::string& identity : ids->Keys()) {
      if (identity.empty() || identity.size() > 32) ids->Fail(identity, "identity names are 1 to 32 characters");
      for (const std::string& s : ids->StringList(identity)) {
        if (std::find(c.speakers.begin(), c.speakers.end(), s) == c.speakers.end()) {
          ids->Fail(identity, "'" + s + "' is not one of the cell's speakers");
        }
        c.speaker_identities[identity].push_back(s);
      }
    }
    ids->Finish();
  } else {
    c.speaker_identities["cli"] = c.speakers;
  }
  const std::string vp = root.String("default_viewpoint");
  if (!idl::FromString(vp, c.default_viewpoint) || c.default_viewpoint == FRAME_KIND_OBJECT) {
    root.Fail("default_viewpoint", "expected base, operator, camera or none, found '" + vp + "'");
  }
  for (const std::string& g : root.StringList("allowed_goals")) {
    GoalKind k{};
    if (!idl::FromString(g, k) || k == GOAL_KIND_NONE) root.Fail("allowed_goals", "unknown goal '" + g + "'");
    c.allowed_goals.push_back(k);
  }
  std::set<std::string> ids;
  for (YamlMap& cam : root.MapList("cameras")) {
    c.cameras.push_back(LoadCamera(cam));
    if (!ids.insert(c.cameras.back().id).second) cam.Fail("id", "camera '" + c.cameras.back().id + "' is listed twice");
  }
  if (c.cameras.empty()) root.Fail("cameras", "a cell needs at least one camera");
  {
    YamlMap w = root.Map("workspace");
    auto range = [&](std::string_view key, double& lo, double& hi) {
      const std::vector<double> v = w.NumberList(key);
      if (v.size() != 2 || !(v[0] < v[1])) w.Fail(key, "expected [min, max] in metres with min < max");
      lo = v[0];
      hi = v[1];
    };
    range("x_m", c.workspace.x_min, c.workspace.x_max);
    range("y_m", c.workspace.y_min, c.workspace.y_max);
    range("z_m", c.workspace.z_min, c.workspace.z_max);
    w.Finish();
  }
  {
    YamlMap a = root.Map("arm");
    c.arm.model = a.String("model");
    std::vector<YamlMap> rows = a.MapList("dh");
    if (rows.size() != 6) a.Fail("dh", "a 6-DOF arm needs exactly 6 DH rows");
    for (size_t i = 0; i < 6; ++i) {
      DhRow& r = c.arm.dh[i];
      r.a = rows[i].Quantity("a_m", Dimension::kLength);
      r.alpha = rows[i].Quantity("alpha_deg", Dimension::kAngle);
      r.d = rows[i].Quantity("d_m", Dimension::kLength);
      r.theta_offset = rows[i].OptQuantity("theta_offset_deg", Dimension::kAngle).value_or(0.0);
      rows[i].Finish();
    }
    std::vector<YamlMap> limits = a.MapList("joint_limits");
    if (limits.size() != 6) a.Fail("joint_limits", "a 6-DOF arm needs exactly 6 joint limits");
    for (size_t i = 0; i < 6; ++i) {
      const double lo = limits[i].Quantity("min_deg", Dimension::kAngle);
      const double hi = limits[i].Quantity("max_deg", Dimension::kAngle);
      if (!(lo < hi)) limits[i].Fail("max_deg", "must be above min_deg");
      c.arm.joint_limits[i] = {lo, hi};
      limits[i].Finish();
    }
    c.arm.max_reach_m = a.PositiveQuantity("max_reach_m", Dimension::kLength);
    if (a.Has("home_deg")) {
      const std::vector<double> home = a.NumberList("home_deg");
      if (home.size() != 6) a.Fail("home_deg", "a 6-DOF arm's home configuration has 6 joint angles");
      std::array<double, 6> q{};
      for (size_t i = 0; i < 6; ++i) {
        q[i] = home[i] * M_PI / 180.0;
        if (q[i] < c.arm.joint_limits[i].first || q[i] > c.arm.joint_limits[i].second)
          a.Fail("home_deg", "joint " + std::to_string(i + 1) + " of the home configuration is outside its limits");
      }
      c.arm.home = q;
    }
    a.Finish();
  }
  {
    YamlMap g = root.Map("gripper");
    c.gripper.max_opening_m = g.PositiveQuantity("max_opening_m", Dimension::kLength);
    c.gripper.finger_length_m = g.PositiveQuantity("finger_length_m", Dimension::kLength);
    c.gripper.finger_width_m = g.PositiveQuantity("finger_width_m", Dimension::kLength);
    c.gripper.finger_thickness_m = g.PositiveQuantity("finger_thickness_m", Dimension::kLength);
    c.gripper.palm_depth_m = g.PositiveQuantity("palm_depth_m", Dimension::kLength);
    g.Finish();
  }
  std::set<std::string> labels;
  for (YamlMap& f : root.MapList("fixtures")) {
    FixtureConfig fx;
    fx.label = f.String("label");
    if (fx.label.size() != 1 || fx.label[0] < 'A' || fx.label[0] > 'Z' || fx.label == "I") {
      f.Fail("label", "fixture labels are one capital letter (not I), found '" + fx.label + "'");
    }
    if (!labels.insert(fx.label).second) f.Fail("label", "fixture '" + fx.label + "' is listed twice");
    fx.asset = f.String("asset");
    YamlMap pose = f.Map("pose");
    fx.pose = ReadPose(pose, false);
    pose.Finish();
    fx.bore_diameter_m = f.PositiveQuantity("bore_diameter_m", Dimension::kLength);
    fx.bore_depth_m = f.PositiveQuantity("bore_depth_m", Dimension::kLength);
    f.Finish();
    c.fixtures.push_back(fx);
  }
  {
    YamlMap fr = root.Map("freshness");
    for (const std::string& k : fr.Keys()) {
      EvidenceKind e{};
      if (!idl::FromString(k, e) || e == EVIDENCE_KIND_NONE) fr.Fail(k, "unknown evidence kind");
      c.freshness_s[e] = fr.PositiveQuantity(k, Dimension::kTime);
    }
    fr.Finish();
  }
  for (YamlMap& s : root.MapList("contact_skills")) {
    ContactApproval a;
    a.skill = s.String("skill");
    if (a.skill.find('@') == std::string::npos) s.Fail("skill", "name a skill with its version, e.g. insert@2.3");
    a.max_force_n = s.PositiveQuantity("max_force", Dimension::kForce);
    s.Finish();
    c.contact_skills.push_back(a);
  }
  c.approval_timeout_s = root.PositiveQuantity("approval_timeout", Dimension::kTime);
  if (auto e = root.OptMap("execution_noise")) {
    if (auto seed = e->OptInt("seed")) {
      if (*seed < 0) e->Fail("seed", "expected a whole number from 0");
      c.execution_noise.seed = static_cast<uint64_t>(*seed);
    }
    if (auto p = e->OptQuantity("position", Dimension::kLength)) {
      if (*p < 0 || *p > 0.01) e->Fail("position", "expected 0 to 10 mm of noise");
      c.execution_noise.position_m = *p;
    }
    if (auto a = e->OptQuantity("angle", Dimension::kAngle)) {
      if (*a < 0 || *a > 0.1) e->Fail("angle", "expected 0 to 5.7 deg of noise");
      c.execution_noise.angle_rad = *a;
    }
    e->Finish();
  }
  if (root.Has("approvers")) {
    c.approvers = root.StringList("approvers");
    std::set<std::string> seen;
    for (const auto& a : c.approvers) {
      if (a.empty() || a.size() > 32) root.Fail("approvers", "approver names are 1 to 32 characters");
      if (!seen.insert(a).second) root.Fail("approvers", "approver '" + a + "' is listed twice");
    }
  }
  {
    const std::string t = root.Has("approver_tokens") ? root.String("approver_tokens") : "approver-tokens";
    if (t.empty()) root.Fail("approver_tokens", "an empty file name");
    const std::filesystem::path p(t);
    c.approver_tokens = (p.is_absolute() ? p : std::filesystem::absolute(path).parent_path() / p).lexically_normal().string();
  }
  {
    YamlMap b = root.Map("budgets");
    c.budgets.end_to_end_s = b.PositiveQuantity("end_to_end", Dimension::kTime);
    for (const Stage s : {STAGE_PROPOSER, STAGE_SCHEMA, STAGE_GROUNDING, STAGE_FRESHNESS, STAGE_PRECONDITION,
                          STAGE_GEOMETRY}) {
      const std::string key(idl::ToString(s));
      const double v = b.PositiveQuantity(key, Dimension::kTime);
      if (v > c.budgets.end_to_end_s) b.Fail(key, "a stage's budget cannot exceed the end-to-end budget");
      c.budgets.stage_s[s] = v;
    }
    // the approval gate's own work (assemble the request, draw its picture): optional, 250 ms
    // by default; the person's time to decide is approval_timeout, not a budget of the path
    c.budgets.stage_s[STAGE_APPROVAL] = kDefaultApprovalBudget_s;
    if (b.Has("approval")) {
      const double v = b.PositiveQuantity("approval", Dimension::kTime);
      if (v > c.budgets.end_to_end_s) b.Fail("approval", "a stage's budget cannot exceed the end-to-end budget");
      c.budgets.stage_s[STAGE_APPROVAL] = v;
    }
    if (const auto n = b.OptInt("in_flight")) {
      if (*n < 1 || *n > 100000) b.Fail("in_flight", "must be a count of turns between 1 and 100000");
      c.budgets.in_flight = static_cast<size_t>(*n);
    }
    b.Finish();
  }
  if (root.Has("frame_roots")) {
    const std::filesystem::path here = std::filesystem::absolute(path).parent_path();
    for (const std::string& r : root.StringList("frame_roots")) {
      if (r.empty()) root.Fail("frame_roots", "an empty directory name");
      const std::filesystem::path p = std::filesystem::path(r).is_absolute() ? std::filesystem::path(r) : here / r;
      c.frame_roots.push_back(std::filesystem::weakly_canonical(p).string());
    }
  }
  root.Finish();
  return c;
}

}  // namespace groundcell
