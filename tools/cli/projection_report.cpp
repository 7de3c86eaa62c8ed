#include "projection_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "arm_model.hpp"
#include "gc_records_fast.hpp"
#include "groundcell/units.hpp"

namespace groundcell::cli {
namespace {

using Json = nlohmann::json;

/** The truth id behind an argument: a fixture label, or the truth object of a perceived instance. */
std::string TruthOf(const Json& arg, const std::map<std::string, std::string>& names) {
  if (!arg.at("fixture_label").get<std::string>().empty()) return arg.at("fixture_label").get<std::string>();
  const auto it = names.find("inst-" + std::to_string(arg.at("entity").get<uint64_t>()));
  return it == names.end() ? "" : it->second;
}

const Json* ArgOf(const Json& call, const std::string& input) {
  for (const Json& a : call.at("args")) {
    if (a.at("name") == input) return &a;
  }
  return nullptr;
}

/** The projection's joint solution of one call, by its step. */
const Json* SolutionOf(const Json& projected, const Json& call) {
  for (const Json& s : projected.at("solutions")) {
    if (s.at("step") == call.at("step")) return &s;
  }
  return nullptr;
}

geometry::Joints JointsOf(const Json& solution) {
  geometry::Joints q;
  for (int i = 0; i < 6; ++i) q[i] = solution.at("joints_rad").at(i).get<double>();
  return q;
}

}  // namespace

std::optional<ExecutionDelta> PlannedVersusExecuted(const Json& projected, const Json& executed,
                                                    const CellConfig& cell) {
  const Json& path = projected.at("path");
  const Json& tcp = executed.at("tcp_path");
  if (path.size() < 2 || tcp.empty()) return std::nullopt;
  const geometry::ArmModel arm(cell.arm, cell.gripper);
  constexpr int kBetween = 50;  // planned points between two waypoints (joint-space interpolation)
  std::vector<Eigen::Vector3d> planned;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const geometry::Joints a = JointsOf(path[i]), b = JointsOf(path[i + 1]);
    for (int k = 0; k <= kBetween; ++k) {
      geometry::Joints q;
      for (int j = 0; j < 6; ++j) q[j] = a[j] + (b[j] - a[j]) * k / kBetween;
      planned.push_back(arm.Tcp(q).translation());
    }
  }
  ExecutionDelta d;
  for (const Json& p : tcp) {
    const Json& xyz = p.at("xyz");
    const Eigen::Vector3d x(xyz.at(0).get<double>(), xyz.at(1).get<double>(), xyz.at(2).get<double>());
    double best = std::numeric_limits<double>::infinity();
    for (const auto& y : planned) best = std::min(best, (x - y).norm());
    d.max_mm = std::max(d.max_mm, best * 1000);
    d.mean_mm += best * 1000;
    ++d.points;
  }
  d.mean_mm /= static_cast<double>(d.points);
  return d;
}

ProjectionFacts JudgeProjection(const Json* proposal, const Json* projected, const SceneConfig& truth,
                                const CellConfig& cell, const AssetLibrary& assets, const skills::SkillLibrary& skills,
                                const std::map<std::string, std::string>& names) {
  ProjectionFacts f;
  if (proposal == nullptr || !truth.has_truth) return f;
  const std::vector<Json> calls(proposal->at("skills").begin(), proposal->at("skills").end());
  // the evidence-level preconditions, as the truth has them; the chain's own effects count as it goes
  std::optional<std::string> held = truth.gripper_holding;
  for (const Json& call : calls) {
    const std::string id = call.at("skill").get<std::string>() + "@" + call.at("version").get<std::string>();
    const skills::Skill* s = skills.Find(id);
    if (s == nullptr) continue;
    for (const skills::PredicateUse& u : s->preconditions) {
      const Json* a0 = u.args.empty() ? nullptr : ArgOf(call, u.args[0]);
      std::string why;
      if (u.predicate == skills::Predicate::kGripperEmpty && held) {
        why = "gripper_empty() is false in the truth (holding " + *held + ")";
      } else if (u.predicate == skills::Predicate::kToolReady && !truth.tool_ready) {
        why = "tool_ready() is false in the truth";
      } else if (u.predicate == skills::Predicate::kSocketEmpty && a0 != nullptr) {
        const std::string label = (*a0).at("fixture_label").get<std::string>();
        for (const FixtureState& fs : truth.fixtures) {
          if (fs.label != label || fs.occupancy == FixtureState::Occupancy::kEmpty) continue;
          why = "socket_empty(" + label + ") is false in the truth (occupied by " +
                (fs.occupancy == FixtureState::Occupancy::kObject ? fs.occupied_by : "an unknown object") + ")";
        }
      }
      // one violation per false fact, however many calls need it
      if (!why.empty() && std::none_of(f.violations.begin(), f.violations.end(), [&](const std::string& v) {
            return v.size() >= why.size() && v.compare(v.size() - why.size(), why.size(), why) == 0;
          }))
        f.violations.push_back(id + ": " + why);
    }
    if (s->name == "grasp") {
      if (const Json* obj = ArgOf(call, "object")) held = TruthOf(*obj, names);
    } else if (s->name == "release") {
      held.reset();
    }
  }
  // contact geometry at the pre-contact pose
  if (projected == nullptr) return f;
  // the first pre-contact call, and the grasp that put its object in the gripper
  const Json* pre_call = nullptr;
  const Json* grasp_call = nullptr;
  for (const Json& c : calls) {
    if (c.at("skill") == "grasp") grasp_call = &c;
    if (c.at("skill") == "precontact") {
      pre_call = &c;
      break;
    }
  }
  if (pre_call == nullptr || grasp_call == nullptr) return f;
  const Json* grasp = SolutionOf(*projected, *grasp_call);
  const Json* pre = SolutionOf(*projected, *pre_call);
  if (grasp == nullptr || pre == nullptr) return f;
  const Json* object = ArgOf(*grasp_call, "object");
  const Json* target = ArgOf(*pre_call, "target");
  const Json* offset = ArgOf(*pre_call, "offset");
  const SceneObject* o = object != nullptr ? truth.Object(TruthOf(*object, names)) : nullptr;
  const FixtureConfig* socket = target != nullptr ? cell.Fixture(target->at("fixture_label").get<std::string>()) : nullptr;
  if (o == nullptr || socket == nullptr || offset == nullptr) return f;
  const Asset* asset = assets.Find(o->asset);
  if (asset == nullptr) return f;
  const AssetPart* part = asset->FirstPart(AssetPart::Kind::kInsertionFeature);
  const Eigen::Vector3d feature = part != nullptr ? part->pose.xyz : Eigen::Vector3d::Zero();
  const Eigen::Vector3d feature_axis = part != nullptr ? part->axis : Eigen::Vector3d(0, 0, -1);
  const FixtureOpening opening = OpeningOf(*socket, assets);
  const Eigen::Vector3d& top = opening.top;
  const Eigen::Vector3d& axis = opening.axis;
  const geometry::ArmModel arm(cell.arm, cell.gripper);
  const Eigen::Isometry3d tcp_grasp = arm.Tcp(JointsOf(*grasp));
  const Eigen::Isometry3d tcp_pre = arm.Tcp(JointsOf(*pre));
  // the object as the truth has it, rigidly carried from the grasp to the pre-contact pose
  const Eigen::Isometry3d object_pre = tcp_pre * tcp_grasp.inverse() * o->pose.Isometry();
  const Json& amount = offset->at("amount");
  Unit unit = UNIT_NONE;
  idl::FromString(amount.at("unit").get<std::string>(), unit);
  const double scale = SiFactor(unit);
  const Eigen::Vector3d want = top - axis * amount.at("value").get<double>() * scale;
  ContactScore c;
  c.position_error_mm = (object_pre * feature - want).norm() * 1000;
  const Eigen::Vector3d along = (object_pre.rotation() * feature_axis).normalized();
  c.axis_error_deg = std::acos(std::clamp(along.dot(axis), -1.0, 1.0)) * 180.0 / M_PI;
  f.contact = c;
  return f;
}

}  // namespace groundcell::cli
