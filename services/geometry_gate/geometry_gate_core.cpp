#include "geometry_gate_core.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <set>

#include "planner.hpp"

namespace groundcell::geometry {
namespace {

template <typename T>
std::string S(const T& bounded) {
  return bounded.to_string();
}

std::string Xyz(const Eigen::Vector3d& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f)", p.x(), p.y(), p.z());
  return buf;
}

const groundcell::SkillArg* Arg(const groundcell::SkillCall& c, const std::string& name) {
  for (const auto& a : c.args()) {
    if (S(a.name()) == name) return &a;
  }
  return nullptr;
}

/** The suffix of a support's obstacle at its size as seen (the grasp of an object resting on it). */
constexpr const char* kAsSeen = " as seen";

/** A perceived instance as the arm sees it: its asset, its asset frame in base, its (inflated) box. */
struct Thing {
  const groundcell::SceneInstance* inst = nullptr;
  const Asset* asset = nullptr;
  Eigen::Isometry3d center = Eigen::Isometry3d::Identity();  // box centre, base
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();   // asset frame, base
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  std::string name;
};

class Projector {
 public:
  Projector(const GeometryCore& core, const AssetLibrary& assets, const groundcell::Proposal& p,
            const groundcell::SceneSnapshot& snap)
      : core_(core), assets_(assets), p_(p), snap_(snap), scene_(core.arm()) {}

  GeometryDecision Run();
  /** The perceived object `t` rests on: one whose top as seen is within 1.5 cm of t's bottom, under t's centre. */
  const Thing* SupportOf(const Thing& t) const;

 private:
  /** The arm starts at the cell's home configuration, when it declares one. */
  void StartAtHome() {
    if (!core_.cell().arm.home) return;
    Joints q;
    for (int i = 0; i < 6; ++i) q[i] = (*core_.cell().arm.home)[i];
    q_ = q;
  }
  bool Fail(Reason reason, const std::string& detail, const std::optional<Eigen::Isometry3d>& pose = std::nullopt,
            const std::string& pair = "") {
    d_.pass = false;
    d_.reason = reason;
    d_.detail = detail;
    d_.failing_pose = pose;
    d_.collision_pair = pair;
    return false;
  }
  bool CheckContact();
  void BuildScene();
  const Thing* ThingOf(uint32_t id) const;
  bool SocketTarget(const std::string& label, Eigen::Vector3d* top, Eigen::Vector3d* axis) const;
  /** TCP pose that puts the held object's feature `h` above the socket's opening along its axis. */
  Eigen::Isometry3d AboveSocket(const Eigen::Vector3d& top, const Eigen::Vector3d& axis, double h) const;
  bool MoveTo(const groundcell::SkillCall& c, const Eigen::Isometry3d& tcp, const std::string& what, bool plan);
  bool Segment(const Joints& from, const Joints& to, bool plan, const std::string& what);
  bool CheckAvoided(const Joints& q, const std::string& what);
  double Opening() const;

  const GeometryCore& core_;
  const AssetLibrary& assets_;
  const groundcell::Proposal& p_;
  const groundcell::SceneSnapshot& snap_;
  CollisionScene scene_;
  std::vector<Thing> things_;
  std::map<std::string, double> avoided_;  // obstacle name -> clearance
  GeometryDecision d_;
  std::optional<Joints> q_;  // the arm's configuration after the last motion
  uint32_t step_ = 0;  // the skill step whose motion is being planned
  const Thing* held_ = nullptr;
  Eigen::Isometry3d object_in_tcp_ = Eigen::Isometry3d::Identity();  // held asset frame in the TCP frame
  std::vector<std::string> ignored_;
  std::set<std::string> as_seen_;  // supports added at their size as seen (SupportOf)
  double min_clearance_ = 1e9;
};

double Projector::Opening() const {
  const double max = core_.cell().gripper.max_opening_m;
  if (held_ == nullptr) return max;
  return std::min(max, held_->inst->size()[1]);  // closed on the object's width
}

const Thing* Projector::ThingOf(uint32_t id) const {
  for (const Thing& t : things_) {
    if (t.inst->instance_id() == id) return &t;
  }
  return nullptr;
}

bool Projector::CheckContact() {
  for (const auto& c : p_.skills()) {
    const std::string id = S(c.skill()) + "@" + S(c.version());
    const skills::Skill* s = core_.library().Find(id);
    if (s == nullptr) return Fail(REASON_SKILL_NOT_ALLOWED, id + " is not in the geometry gate's skill library");
    if (!s->makes_contact) continue;
    const auto& approved = core_.cell().contact_skills;
    const auto it = std::find_if(approved.begin(), approved.end(),
                                 [&](const ContactApproval& a) { return a.skill == id && a.max_force_n > 0; });
    if (it == approved.end()) {
      return Fail(REASON_CONTACT_NOT_APPROVED,
                  id + " makes contact and cell " + core_.cell().VersionString() + " approves no force limit for it");
    }
  }
  return true;
}

void Projector::BuildScene() {
  // the table top under the whole reach of the arm
  scene_.Add({"table", Obstacle::Shape::kBox, {2.0, 2.0, 0.05}, Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.025))});
  for (const FixtureConfig& f : core_.cell().fixtures) {
    const Asset* a = assets_.Find(f.asset);
    if (a == nullptr) continue;
    for (const Primitive& prim : a->primitives) {
      Obstacle o;
      o.name = "socket " + f.label;
      o.pose = f.pose.Isometry() * prim.pose.Isometry();
      if (prim.kind == Primitive::Kind::kCylinder) {
        o.shape = Obstacle::Shape::kCylinder;
        o.size = {prim.radius, prim.length, 0};
      } else {
        o.size = prim.box_size;
      }
      scene_.Add(o);
    }
  }
  for (const auto& inst : snap_.instances()) {
    if (!inst.pose().valid() || inst.pose().frame().kind() != FRAME_KIND_BASE) continue;
    Thing t;
    t.inst = &inst;
    t.name = S(inst.label());
    double top = 0;
    for (const auto& c : inst.categories()) {
      const Asset* a = assets_.Find(S(c.asset()));
      if (a != nullptr && !a->fixture && c.score() > top) {
        top = c.score();
        t.asset = a;
      }
    }
    const auto& q = inst.pose().orientation();
    const Eigen::Quaterniond rot(q[3], q[0], q[1], q[2]);
    t.center = Eigen::Translation3d(inst.pose().position()[0], inst.pose().position()[1], inst.pose().position()[2]) *
               rot.normalized();
    t.frame = t.center;
    if (t.asset != nullptr) t.frame = t.center * Eigen::Translation3d(-t.asset->Bounds().center());
    std::array<double, 36> cov{};
    std::copy(inst.pose_covariance().begin(), inst.pose_covariance().end(), cov.begin());
    t.size =
        InflatedSize(Eigen::Vector3d(inst.size()[0], inst.size()[1], inst.size()[2]), cov, 3.0, t.center.rotation());
    things_.push_back(t);
  }
  for (const Thing& t : things_) scene_.Add({t.name, Obstacle::Shape::kBox, t.size, t.center});
  for (const auto& pr : p_.prohibitions()) {
    if (pr.entity() == 0 || pr.kind() == PROHIBITION_KIND_KEEP_EMPTY) continue;
    const Thing* t = ThingOf(pr.entity());
    if (t == nullptr) continue;
    double clearance = kAvoidClearance_m;
    if (pr.distance().has_value()) {
      if (auto si = ToSi(pr.distance().value(), pr.distance().unit(), Dimension::kLength)) clearance = *si;
    }
    avoided_[t->name] = std::max(avoided_[t->name], clearance);
  }
}

bool Projector::SocketTarget(const std::string& label, Eigen::Vector3d* top, Eigen::Vector3d* axis) const {
  const FixtureConfig* f = core_.cell().Fixture(label);
  if (f == nullptr) return false;
  const FixtureOpening o = OpeningOf(*f, assets_);
  *top = o.top;
  *axis = o.axis;
  return true;
}

Eigen::Isometry3d Projector::AboveSocket(const Eigen::Vector3d& top, const Eigen::Vector3d& axis, double h) const {
  // the held object keeps its orientation; its insertion feature goes h before the opening along the axis
  const AssetPart* part = held_->asset != nullptr ? held_->asset->FirstPart(AssetPart::Kind::kInsertionFeature) : nullptr;
  const Eigen::Vector3d feature = part != nullptr ? part->pose.xyz : Eigen::Vector3d::Zero();
  Eigen::Isometry3d object = held_->frame;
  object.translation() = top - axis * h - held_->frame.rotation() * feature;
  return object * object_in_tcp_.inverse();
}

bool Projector::CheckAvoided(const Joints& q, const std::string& what) {
  for (const auto& [name, clearance] : avoided_) {
    if (held_ != nullptr && held_->name == name) continue;
    const double dist = scene_.DistanceTo(q, Opening(), name);
    if (dist < clearance) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s passes %.1f mm from avoided %s, inside its %.0f mm clearance", what.c_str(),
                    dist * 1000, name.c_str(), clearance * 1000);
      return Fail(REASON_COLLISION, buf, core_.arm().Tcp(q), "arm|" + name);
    }
  }
  return true;
}

bool Projector::Segment(const Joints& from, const Joints& to, bool plan, const std::string& what) {
  // a straight joint-space segment first; a planned path when it collides (or always for transport)
  const double length = (to - from).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(length / kResolution_rad)));
  bool straight = !plan;
  if (straight) {
    for (int i = 1; i <= n && straight; ++i) {
      const Joints q = from + (to - from) * (static_cast<double>(i) / n);
      if (scene_.Check(q, Opening(), false).collides) straight = false;
    }
  }
  std::vector<Joints> path{from, to};
  if (!straight) {
    PlanRequest req;
    req.start = from;
    req.goal = to;
    req.time_limit_s = kPlanTime_s;
    req.opening_m = Opening();
    const PlanResult r = PlanPath(scene_, req);
    if (!r.solved)
      return Fail(REASON_COLLISION, what + ": no collision-free path (" + r.failure + ")", core_.arm().Tcp(to));
    path = r.path;
  }
  // the clearance the report shows every kClearanceStep_rad; avoided entities at the collision resolution
  auto along = [&](double step, const std::function<bool(const Joints&)>& at) {
    for (size_t k = 1; k < path.size(); ++k) {
      const int steps = std::max(1, static_cast<int>(std::ceil((path[k] - path[k - 1]).norm() / step)));
      for (int i = 1; i <= steps; ++i) {
        if (!at(path[k - 1] + (path[k] - path[k - 1]) * (static_cast<double>(i) / steps))) return false;
      }
    }
    return true;
  };
  for (size_t k = 1; k < path.size(); ++k) d_.path_length_rad += (path[k] - path[k - 1]).norm();
  along(kClearanceStep_rad, [&](const Joints& q) {
    min_clearance_ = std::min(min_clearance_, scene_.Check(q, Opening(), true).min_distance_m);
    return true;
  });
  if (!avoided_.empty() && !along(kResolution_rad, [&](const Joints& q) { return CheckAvoided(q, what); })) return false;
  // the motion's waypoints join the chain's path (its first one is where the last motion ended)
  for (size_t k = d_.path.empty() ? 0 : 1; k < path.size(); ++k) d_.path.push_back({step_, path[k]});
  return true;
}

bool Projector::MoveTo(const groundcell::SkillCall& c, const Eigen::Isometry3d& tcp, const std::string& what,
                       bool plan) {
  step_ = c.step();
  const WorkspaceBounds& w = core_.cell().workspace;
  if (!w.Contains(tcp.translation())) {
    return Fail(REASON_WORKSPACE_VIOLATION,
                what + ": TCP at " + Xyz(tcp.translation()) + " is outside the cell's workspace", tcp);
  }
  // the cell's declared reach (flange from the shoulder) bounds what the kinematics could otherwise reach
  const Eigen::Vector3d shoulder(0, 0, core_.cell().arm.dh[0].d);
  const double reach = (core_.arm().FlangeForTcp(tcp).translation() - shoulder).norm();
  if (core_.cell().arm.max_reach_m > 0 && reach > core_.cell().arm.max_reach_m) {
    char buf[160];
    std::snprintf(buf, sizeof buf, ": the flange would be %.3f m from the shoulder, beyond the cell's %.3f m reach",
                  reach, core_.cell().arm.max_reach_m);
    return Fail(REASON_UNREACHABLE, what + buf, tcp);
  }
  const std::vector<Joints> all = core_.arm().kinematics().Inverse(core_.arm().FlangeForTcp(tcp), q_);
  if (all.empty()) {
    return Fail(REASON_UNREACHABLE,
                what + ": no IK solution within the joint limits for the TCP at " + Xyz(tcp.translation()), tcp);
  }
  // nearest to where the arm is (at first, its home); without a home, the first motion prefers the elbow up
  std::vector<Joints> order = all;
  if (!q_) {
    std::stable_sort(order.begin(), order.end(), [&](const Joints& a, const Joints& b) {
      return core_.arm().kinematics().Frames(a)[3].translation().z() >
             core_.arm().kinematics().Frames(b)[3].translation().z();
    });
  }
  std::string pair;
  std::optional<GeometryDecision> first_failure;  // of a free solution whose motion failed: the next may not
  int motions = 0;
  for (const Joints& q : order) {
    const CollisionReport r = scene_.Check(q, Opening(), false);
    if (r.collides) {
      if (pair.empty()) pair = r.pair;
      continue;
    }
    const GeometryDecision before = d_;
    const double clearance_before = min_clearance_;
    if (q_ ? !Segment(*q_, q, plan, what) : !CheckAvoided(q, what)) {
      if (!first_failure) first_failure = d_;
      d_ = before;
      min_clearance_ = clearance_before;
      if (++motions >= kMaxMotionAttempts) break;
      continue;
    }
    if (!q_) d_.path.push_back({c.step(), q});  // the first configuration, reached from no home
    q_ = q;
    StepSolution s;
    s.step = c.step();
    s.skill = S(c.skill()) + "@" + S(c.version());
    s.q = q;
    s.solutions_found = static_cast<uint32_t>(all.size());
    d_.solutions.push_back(s);
    return true;
  }
  if (first_failure) {
    d_ = *first_failure;
    return false;
  }
  return Fail(REASON_COLLISION, what + ": all " + std::to_string(all.size()) + " IK solutions collide (" + pair + ")",
              tcp, pair);
}

const Thing* Projector::SupportOf(const Thing& t) const {
  const Eigen::Vector3d foot = t.center * Eigen::Vector3d(0, 0, -t.inst->size()[2] / 2);
  const Thing* best = nullptr;
  double best_gap = 0.015;
  for (const Thing& s : things_) {
    if (&s == &t) continue;
    const Eigen::Vector3d local = s.center.inverse() * foot;
    const double gap = std::abs(local.z() - s.inst->size()[2] / 2);
    if (std::abs(local.x()) <= s.inst->size()[0] / 2 && std::abs(local.y()) <= s.inst->size()[1] / 2 && gap <= best_gap) {
      best = &s;
      best_gap = gap;
    }
  }
  return best;
}

GeometryDecision Projector::Run() {
  if (!CheckContact()) return d_;
  BuildScene();
  StartAtHome();
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& c : p_.skills()) {
    const std::string name = S(c.skill());
    const std::string what = name + "@" + S(c.version()) + " (step " + std::to_string(c.step()) + ")";
    if (name == "grasp") {
      const groundcell::SkillArg* obj = Arg(c, "object");
      const Thing* t = obj != nullptr ? ThingOf(obj->entity()) : nullptr;
      if (t == nullptr) {
        Fail(REASON_UNREACHABLE, what + ": the object has no base-frame pose in the current observation");
        break;
      }
      if (t->inst->size()[1] > core_.cell().gripper.max_opening_m) {
        Fail(REASON_UNREACHABLE, what + ": " + t->name + " is wider than the gripper opens", t->center);
        break;
      }
      // the grasp part (the one named, else the asset's first grasp part), else the top of the box
      Eigen::Vector3d at = t->center * Eigen::Vector3d(0, 0, t->inst->size()[2] / 2 - 0.01);
      if (t->asset != nullptr) {
        const groundcell::SkillArg* grip = Arg(c, "grip");
        const AssetPart* named = grip != nullptr ? t->asset->Part(S(grip->part())) : nullptr;
        if (const AssetPart* part = named != nullptr ? named : t->asset->FirstPart(AssetPart::Kind::kGrasp))
          at = t->frame * part->pose.xyz;
      }
      // what the object stands on: the table, or another object (a cap on a block), whose top as seen
      // is where the finger tips and the lifted object must stay above
      const Thing* support = SupportOf(*t);
      const double bottom = (t->center * Eigen::Vector3d(0, 0, -t->inst->size()[2] / 2)).z();
      const double floor =
          support == nullptr
              ? 0.0
              : std::max(bottom, (support->center * Eigen::Vector3d(0, 0, support->inst->size()[2] / 2)).z());
      at.z() = std::max(at.z(), floor + kTcpAboveTips_m + kTableMargin_m);
      const double yaw = std::atan2(t->center.rotation()(1, 0), t->center.rotation()(0, 0));
      Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
      tcp.linear() = TopDown(yaw);
      tcp.translation() = at;
      Eigen::Isometry3d approach = tcp;
      approach.translation().z() += kApproach_m;
      // a support counts at its size as seen (its inflated box would cover the object on it) until lifted off
      // (a support added so earlier is this object too: ignored with it)
      ignored_ = {t->name, t->name + kAsSeen};
      if (support != nullptr) {
        ignored_.push_back(support->name);
        if (as_seen_.insert(support->name).second) {
          scene_.Add({support->name + kAsSeen, Obstacle::Shape::kBox,
                      Eigen::Vector3d(support->inst->size()[0], support->inst->size()[1], support->inst->size()[2]),
                      support->center});
        }
      }
      scene_.SetIgnored(ignored_);
      if (!MoveTo(c, approach, what + " approach", false) || !MoveTo(c, tcp, what, false)) break;
      held_ = t;
      object_in_tcp_ = tcp.inverse() * t->frame;
      // Held, the object is registered to the fingers: its box is its estimated size, not inflated by the
      // perception covariance. It rests on its support at the grasp, so its bottom is raised to the margin above
      // it and lifting it off (or setting it down) is not a collision with the surface it stands on.
      const double top = (t->center * Eigen::Vector3d(0, 0, t->inst->size()[2] / 2)).z();
      const double raised = support == nullptr ? bottom + kTableMargin_m : std::min(top - 0.002, floor + kTableMargin_m);
      const Eigen::Isometry3d box = t->center * Eigen::Translation3d(0, 0, (raised - bottom) / 2);
      const Eigen::Vector3d size = Eigen::Vector3d(t->inst->size()[0], t->inst->size()[1], top - raised);
      scene_.SetHeld(Obstacle{t->name, Obstacle::Shape::kBox, size, tcp.inverse() * box});
      if (!MoveTo(c, approach, what + " lift", false)) break;
      ignored_ = {t->name, t->name + kAsSeen};
      scene_.SetIgnored(ignored_);
      // the grasp itself stands for the step, not its approach and lift
      d_.solutions.pop_back();
      d_.solutions.erase(d_.solutions.end() - 2);
    } else if (name == "transport" || name == "precontact" || name == "insert") {
      const groundcell::SkillArg* target = Arg(c, "target");
      Eigen::Vector3d top, axis;
      if (held_ == nullptr || target == nullptr || !SocketTarget(S(target->fixture_label()), &top, &axis)) {
        Fail(REASON_UNREACHABLE, what + ": nothing held, or the target is not a fixture of the cell");
        break;
      }
      double h = 0;
      if (name == "transport" || name == "precontact") {
        const groundcell::SkillArg* a = Arg(c, name == "transport" ? "height" : "offset");
        const std::optional<double> si =
            a == nullptr || !a->amount().has_value()
                ? std::nullopt
                : ToSi(a->amount().value(), a->amount().unit(), Dimension::kLength);
        if (!si || *si < 0) {
          Fail(REASON_NOT_AUTHORIZED, what + ": input refused: its " + (name == "transport" ? "height" : "offset") +
                                          " is not a non-negative length");
          break;
        }
        h = *si;
      } else {
        const auto& ins = held_->asset != nullptr ? held_->asset->insertion : std::nullopt;
        h = ins ? -(ins->depth_min_m + ins->depth_max_m) / 2 : 0.0;
        ignored_.push_back("socket " + S(target->fixture_label()));
        scene_.SetIgnored(ignored_);
      }
      const Eigen::Isometry3d tcp = AboveSocket(top, axis, h);
      if (name == "precontact") {
        const AssetPart* part =
            held_->asset != nullptr ? held_->asset->FirstPart(AssetPart::Kind::kInsertionFeature) : nullptr;
        const Eigen::Vector3d feature_axis = part != nullptr ? part->axis : Eigen::Vector3d(0, 0, -1);
        const Eigen::Vector3d feature = part != nullptr ? part->pose.xyz : Eigen::Vector3d::Zero();
        const Eigen::Isometry3d object = tcp * object_in_tcp_;
        Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
        f.linear() = object.rotation();
        f.translation() = object * feature;
        d_.precontact = f;
        const Eigen::Vector3d along = (object.rotation() * feature_axis).normalized();
        d_.axis_error_deg = std::acos(std::clamp(along.dot(axis), -1.0, 1.0)) * 180.0 / M_PI;
        const auto& ins = held_->asset != nullptr ? held_->asset->insertion : std::nullopt;
        if (ins && d_.axis_error_deg > ins->axis_error_max_deg) {
          char buf[128];
          std::snprintf(buf, sizeof buf, ": insertion axis off by %.2f deg, over the %.1f deg tolerance",
                        d_.axis_error_deg, ins->axis_error_max_deg);
          Fail(REASON_UNREACHABLE, what + buf, tcp);
          break;
        }
      }
      if (!MoveTo(c, tcp, what, name == "transport")) break;
    } else if (name == "place") {
      const groundcell::SkillArg* pose = Arg(c, "pose");
      if (held_ == nullptr || pose == nullptr) {
        Fail(REASON_UNREACHABLE, what + ": nothing held, or no pose");
        break;
      }
      Eigen::Isometry3d object = held_->frame;
      object.translation() =
          Eigen::Vector3d(pose->pose().position()[0], pose->pose().position()[1], pose->pose().position()[2]);
      Eigen::Vector3d top, axis;
      if (const groundcell::SkillArg* target = Arg(c, "target");
          target != nullptr && SocketTarget(S(target->fixture_label()), &top, &axis)) {
        object.translation().z() = top.z();  // resting on the fixture's top
        ignored_.push_back("socket " + S(target->fixture_label()));
        scene_.SetIgnored(ignored_);
      }
      if (!MoveTo(c, object * object_in_tcp_.inverse(), what, true)) break;
    } else if (name == "release") {
      held_ = nullptr;
      scene_.SetHeld(std::nullopt);
    } else if (name == "retreat") {
      if (d_.solutions.empty()) continue;  // nothing moved: the arm is where it was
      Eigen::Isometry3d up = core_.arm().Tcp(*q_);
      up.translation().z() += kApproach_m;
      if (!MoveTo(c, up, what, false)) break;
    }
  }
  d_.planning_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (d_.reason == REASON_NONE) {
    d_.pass = true;
    d_.min_clearance_m = min_clearance_ > 1e8 ? 0 : min_clearance_;
  }
  return d_;
}

}  // namespace

Eigen::Matrix3d TopDown(double yaw_rad) {
  return (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

GeometryCore::GeometryCore(CellConfig cell, AssetLibrary assets, skills::SkillLibrary library)
    : cell_(std::move(cell)),
      assets_(std::move(assets)),
      library_(std::move(library)),
      arm_(cell_.arm, cell_.gripper) {}

GeometryDecision GeometryCore::Evaluate(const groundcell::Proposal& proposal,
                                        const groundcell::SceneSnapshot& evidence) const {
  Projector p(*this, assets_, proposal, evidence);
  return p.Run();
}

}  // namespace groundcell::geometry
