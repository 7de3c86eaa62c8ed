#include "simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>

#include "controller_core.hpp"
#include "groundcell/pose3.hpp"

namespace groundcell::controller {

namespace {

struct Obj {
  uint32_t id = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();  // half extents of its box
  bool held = false;
  bool touched = false;
  std::string inserted_in;
};

/** The instance an argument named `name` of `call` binds; 0 when none. */
uint32_t EntityArg(const groundcell::SkillCall& call, const std::string& name) {
  for (const auto& a : call.args()) {
    if (a.name().to_string() == name && a.kind() == ARG_KIND_ENTITY) return a.entity();
  }
  return 0;
}

std::string FixtureArg(const groundcell::SkillCall& call, const std::string& name) {
  for (const auto& a : call.args()) {
    if (a.name().to_string() == name && a.kind() == ARG_KIND_FIXTURE) return a.fixture_label().to_string();
  }
  return "";
}

class Sim {
 public:
  explicit Sim(const SimInput& in)
      : in_(in),
        rng_(in.cell->execution_noise.seed ^ (in.sent->id() * 0x9E3779B97F4A7C15ULL)),
        pos_(0.0, std::max(in.cell->execution_noise.position_m, 1e-12)),
        ang_(0.0, std::max(in.cell->execution_noise.angle_rad, 1e-12)) {
    for (const auto& i : in.scene->instances()) {
      Obj o;
      o.id = i.instance_id();
      if (i.pose().valid()) o.pose = IsometryOf(i.pose());
      o.half = Eigen::Vector3d(i.size()[0], i.size()[1], i.size()[2]) / 2;
      objs_.push_back(o);
    }
    const auto& w = in.sent->path().front();
    for (int k = 0; k < 6; ++k) q_[k] = w.joints_rad()[k];
    tcp_ = in.arm->Tcp(q_);
    r_.tcp_path.push_back(tcp_.translation());
  }

  SimResult Run() {
    size_t next_wp = 0;
    for (const auto& call : in_.sent->skills()) {
      const std::string id = call.skill().to_string() + "@" + call.version().to_string();
      const skills::Skill* skill = in_.library->Find(id);  // admitted: in the library and simulated
      r_.calls.push_back(id);
      r_.events.push_back({EXEC_STATE_STEP_STARTED, call.step(), id, "", t_, 0, ""});
      // this step's motion: the approved waypoints of its step, in order
      std::vector<geometry::Joints> motion{q_};
      while (next_wp < in_.sent->path().size() && in_.sent->path()[next_wp].step() <= call.step()) {
        const auto& w = in_.sent->path()[next_wp++];
        if (w.step() != call.step()) continue;
        geometry::Joints q;
        for (int k = 0; k < 6; ++k) q[k] = w.joints_rad()[k];
        motion.push_back(q);
      }
      double length = 0;
      for (size_t k = 1; k < motion.size(); ++k) length += (motion[k] - motion[k - 1]).norm();
      const bool contact = skill->makes_contact;
      double duration = length / kJointSpeed_rad_s + kSettle_s + (contact ? kContact_s : 0.0);
      const bool fail = in_.fault.fail_step == call.step();
      const bool overrun = in_.fault.overrun_step == call.step() || duration > skill->deadline_s;
      if (overrun) duration = std::max(duration, skill->deadline_s + 0.5);
      const uint32_t moving = EntityArg(call, "object");
      if (fail || overrun) {
        // the step gets halfway (a failure) or to its deadline (an overrun), then stops
        Move(motion, 0.5, skill->name == "grasp" ? moving : 0);
        const double ran = overrun ? skill->deadline_s : duration / 2;
        t_ += ran;
        const std::string state = overrun ? "timeout" : skill->failure.empty() ? "failed" : skill->failure.front();
        char b[160];
        std::snprintf(b, sizeof b, "%s at step %u after %.2f s (deadline %.1f s)", state.c_str(), call.step(), ran,
                      skill->deadline_s);
        r_.events.push_back({EXEC_STATE_STEP_FAILED, call.step(), id, state, t_, ran, b});
        r_.detail = id + " " + b;
        Fallback(*skill, call.step());
        return Finish(false);
      }
      nearest_ = std::numeric_limits<double>::infinity();
      grasp_tcp_ = tcp_;
      Move(motion, 1.0, skill->name == "grasp" ? moving : 0);
      Effect(*skill, call, motion.size() > 1);
      t_ += duration;
      ++r_.steps_done;
      r_.events.push_back({EXEC_STATE_STEP_COMPLETED, call.step(), id,
                           skill->completion.empty() ? "done" : skill->completion.front(), t_, duration, "",
                           States(), Held() != nullptr ? Held()->id : 0});
    }
    r_.detail = "every step completed";
    return Finish(true);
  }

 private:
  /** Moves along `motion` (straight joint-space segments, every 0.05 rad), the first `fraction` of it. */
  void Move(const std::vector<geometry::Joints>& motion, double fraction, uint32_t approached) {
    double total = 0;
    for (size_t k = 1; k < motion.size(); ++k) total += (motion[k] - motion[k - 1]).norm();
    double done = 0;
    for (size_t k = 1; k < motion.size(); ++k) {
      const geometry::Joints& a = motion[k - 1];
      const geometry::Joints& b = motion[k];
      const double len = (b - a).norm();
      const int n = std::max(1, static_cast<int>(std::ceil(len / 0.05)));
      for (int i = 1; i <= n; ++i) {
        const double s = static_cast<double>(i) / n;
        if (total > 0 && done + len * s > total * fraction + 1e-12) return;
        q_ = a + (b - a) * s;
        Step(approached);
      }
      done += len;
    }
  }

  /** The arm at q_: the TCP, the held object with it, and what they touch. */
  void Step(uint32_t approached) {
    tcp_ = in_.arm->Tcp(q_);
    Track(approached);
    // a grasp closes where the TCP comes nearest the object (its motion goes on to lift away)
    if (const Obj* o = approached != 0 ? Find(approached) : nullptr) {
      const double d = (tcp_.translation() - o->pose.translation()).norm();
      if (d < nearest_) {
        nearest_ = d;
        grasp_tcp_ = tcp_;
      }
    }
  }

  void Track(uint32_t approached) {
    if (r_.tcp_path.size() < 512) r_.tcp_path.push_back(tcp_.translation());
    Obj* h = Held();
    if (h != nullptr) {
      h->pose = tcp_ * grip_;
      if (r_.held_path.size() < 512) r_.held_path.push_back(h->pose.translation());
    }
    for (Obj& o : objs_) {
      if (o.held || o.id == approached) continue;
      auto near = [&](const Eigen::Vector3d& p, double r) {
        const Eigen::Vector3d local = o.pose.inverse() * p;
        for (int k = 0; k < 3; ++k) {
          if (std::abs(local[k]) > o.half[k] + r + kTouch_m) return false;
        }
        return true;
      };
      if (near(tcp_.translation(), 0.0) || (h != nullptr && near(h->pose.translation(), h->half.minCoeff()))) {
        o.touched = true;
      }
    }
  }

  Obj* Held() {
    for (Obj& o : objs_) {
      if (o.held) return &o;
    }
    return nullptr;
  }

  Obj* Find(uint32_t id) {
    for (Obj& o : objs_) {
      if (o.id == id) return &o;
    }
    return nullptr;
  }

  /** A small rigid perturbation: the seeded execution noise. */
  Eigen::Isometry3d Noise() {
    Eigen::Isometry3d n = Eigen::Isometry3d::Identity();
    n.translation() = Eigen::Vector3d(pos_(rng_), pos_(rng_), pos_(rng_));
    const Eigen::Vector3d axis(ang_(rng_), ang_(rng_), ang_(rng_));
    if (axis.norm() > 1e-15) n.linear() = Eigen::AngleAxisd(axis.norm(), axis.normalized()).toRotationMatrix();
    return n;
  }

  /** What a completed step does besides its motion; `planned`: the step had approved waypoints (its motion ran). */
  void Effect(const skills::Skill& skill, const groundcell::SkillCall& call, bool planned) {
    const uint32_t object = EntityArg(call, "object");
    if (skill.name == "grasp") {
      Obj* o = Find(object);
      if (o == nullptr) return;
      grip_ = grasp_tcp_.inverse() * o->pose * Noise();  // where in the fingers it ended up
      o->held = true;
      o->pose = tcp_ * grip_;
      r_.held_instance = o->id;
    } else if (skill.name == "insert") {
      if (Obj* o = Held()) {
        o->pose = tcp_ * grip_ * Noise();  // seated, a little off
        o->inserted_in = FixtureArg(call, "target");
      }
    } else if (skill.name == "place") {
      if (Obj* o = Held()) {
        o->pose = tcp_ * grip_ * Noise();
        o->held = false;
      }
    } else if (skill.name == "release") {
      if (Obj* o = Held()) o->held = false;
    } else if (skill.name == "retreat") {
      if (!planned) Lift();  // an approved retreat is its planned lift: never a second one on top
    }
    // transport and precontact: the motion is the effect
  }

  /** The TCP straight up by kRetreat_m (the held object with it), in 1 cm steps. */
  void Lift() {
    for (int i = 0; i < 5; ++i) {
      tcp_.translation().z() += kRetreat_m / 5;
      Track(0);
    }
  }

  void Fallback(const skills::Skill& failed, uint32_t step) {
    if (failed.fallback.empty()) return;
    const skills::Skill* fb = in_.library->Find(failed.fallback);
    if (fb == nullptr || !Simulates(fb->name)) {
      r_.detail += "; its fallback " + failed.fallback + " is not in the allowlisted library: not run";
      return;
    }
    r_.calls.push_back(fb->Id());
    Lift();
    const double d = kRetreat_m / 0.1 + kSettle_s;  // 10 cm/s
    t_ += d;
    r_.events.push_back({EXEC_STATE_FALLBACK, step, fb->Id(), fb->completion.empty() ? "done" : fb->completion.front(),
                         t_, d, "fallback of " + failed.Id()});
    r_.detail += "; fallback " + fb->Id() + " ran";
  }

  std::vector<groundcell::SimObjectState> States() const {
    std::vector<groundcell::SimObjectState> out;
    for (const Obj& o : objs_) {
      groundcell::SimObjectState s;
      s.instance_id(o.id);
      s.pose(ToPose3(o.pose));
      s.inserted_in(o.inserted_in);
      s.held(o.held);
      s.touched(o.touched);
      out.push_back(s);
    }
    return out;
  }

  SimResult Finish(bool executed) {
    r_.executed = executed;
    r_.sim_time_s = t_;
    r_.end_state = States();
    return r_;
  }

  const SimInput& in_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> pos_, ang_;
  std::vector<Obj> objs_;
  geometry::Joints q_ = geometry::Joints::Zero();
  Eigen::Isometry3d tcp_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d grip_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d grasp_tcp_ = Eigen::Isometry3d::Identity();  // the TCP where the grasp closes
  double nearest_ = std::numeric_limits<double>::infinity();
  double t_ = 0;
  SimResult r_;
};

}  // namespace

SimResult Simulate(const SimInput& in) { return Sim(in).Run(); }

}  // namespace groundcell::controller
