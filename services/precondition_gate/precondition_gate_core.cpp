#include "precondition_gate_core.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>

#include "groundcell/provenance.hpp"
#include "groundcell/units.hpp"

namespace groundcell::precondition {
namespace {

using skills::ArgSource;
using skills::InputType;
using skills::Predicate;
using skills::PredicateUse;
using skills::Skill;

template <typename T>
std::string S(const T& bounded) {
  return bounded.to_string();
}

std::string Fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

/** A goal's subject or target as the chain sees it. */
struct Entity {
  uint32_t id = 0;
  std::string label;    // inst-3, or the fixture label
  std::string fixture;  // non-empty for a fixture
  std::string asset;
};

/** A skill call being built: the IDL call plus what the simulation needs. */
struct Call {
  const Skill* skill = nullptr;
  groundcell::SkillCall idl;
  std::map<std::string, Entity> entities;  // input name -> entity or fixture
  size_t goal = 0;                         // the goal whose chain added it
};

/** What the chain has made true so far. Keys name the predicate and its entities. */
struct State {
  std::optional<uint32_t> held;  // decided by the chain: 0 = empty
  std::map<std::string, bool> facts;
  std::map<std::string, bool> socket_empty;  // fixture label -> decided by the chain
};

class Evaluator {
 public:
  Evaluator(const PreconditionCore& core, const AssetLibrary& assets, const PreconditionInput& in)
      : core_(core), assets_(assets), in_(in), task_(*in.task), snap_(in.evidence) {}

  PreconditionDecision Run();

 private:
  bool Reject(Reason reason, const std::string& detail) {
    d_.pass = false;
    d_.outcome = OUTCOME_REJECT;
    d_.reason = reason;
    d_.detail = detail;
    return false;
  }
  Entity SubjectOf(const groundcell::BoundGoal& g) const;
  std::optional<Entity> TargetOf(const groundcell::BoundGoal& g) const;
  bool BuildChain();
  bool CheckProhibitions();
  void Simulate();
  bool Achieved(const groundcell::BoundGoal& g) const;
  Truth Decide(const Call& c, const PredicateUse& u, PredicateCheck& out);
  Truth FromEvidence(const Call& c, const PredicateUse& u, PredicateCheck& out);
  void Apply(const Call& c, const PredicateUse& u);
  std::string Key(const Call& c, const PredicateUse& u) const;
  std::string Text(const Call& c, const PredicateUse& u) const;
  const groundcell::SceneInstance* Instance(uint32_t id) const;
  const groundcell::FixtureObservation* Fixture(const std::string& label) const;
  std::optional<Eigen::Vector3d> PositionOf(const Entity& e) const;
  void Link(const std::string& field, EvidenceKind kind, uint32_t entity, double event_time);
  void Finish();

  const PreconditionCore& core_;
  const AssetLibrary& assets_;
  const PreconditionInput& in_;
  const groundcell::GroundedTask& task_;
  const groundcell::SceneSnapshot* snap_;
  PreconditionDecision d_;
  std::vector<Call> chain_;
  std::vector<size_t> goal_last_;  // per goal: index in chain_ of its last skill
  State state_;
  std::set<std::string> linked_;
};

const groundcell::SceneInstance* Evaluator::Instance(uint32_t id) const {
  if (snap_ == nullptr) return nullptr;
  for (const auto& i : snap_->instances()) {
    if (i.instance_id() == id) return &i;
  }
  return nullptr;
}

const groundcell::FixtureObservation* Evaluator::Fixture(const std::string& label) const {
  if (snap_ == nullptr) return nullptr;
  for (const auto& f : snap_->fixtures()) {
    if (S(f.label()) == label) return &f;
  }
  return nullptr;
}

std::optional<Eigen::Vector3d> Evaluator::PositionOf(const Entity& e) const {
  if (!e.fixture.empty()) {
    const FixtureConfig* f = core_.cell().Fixture(e.fixture);
    if (f != nullptr) return f->pose.xyz;
    return std::nullopt;
  }
  const groundcell::SceneInstance* i = Instance(e.id);
  if (i == nullptr || !i->pose().valid() || i->pose().frame().kind() != FRAME_KIND_BASE) return std::nullopt;
  return Eigen::Vector3d(i->pose().position()[0], i->pose().position()[1], i->pose().position()[2]);
}

Entity Evaluator::SubjectOf(const groundcell::BoundGoal& g) const {
  Entity e;
  e.id = g.subject();
  for (const auto& b : task_.bindings()) {
    if (b.instance_id() != g.subject()) continue;
    e.label = S(b.instance_label());
    e.fixture = S(b.fixture_label());
    e.asset = S(b.asset());
  }
  if (e.label.empty()) e.label = "inst-" + std::to_string(e.id);
  return e;
}

std::optional<Entity> Evaluator::TargetOf(const groundcell::BoundGoal& g) const {
  if (g.target() == 0 && S(g.target_fixture()).empty()) return std::nullopt;
  Entity e;
  e.id = g.target();
  e.fixture = S(g.target_fixture());
  for (const auto& b : task_.bindings()) {
    if (b.instance_id() != g.target() || (!e.fixture.empty() && S(b.fixture_label()) != e.fixture)) continue;
    e.label = S(b.instance_label());
    e.asset = S(b.asset());
  }
  if (!e.fixture.empty()) {
    e.label = e.fixture;
    if (const FixtureConfig* f = core_.cell().Fixture(e.fixture)) e.asset = f->asset;
  }
  if (e.label.empty()) e.label = "inst-" + std::to_string(e.id);
  return e;
}

std::string GoalName(const groundcell::BoundGoal& g) {
  return S(g.text()).empty() ? std::string(idl::ToString(g.kind())) : S(g.text());
}

bool Evaluator::BuildChain() {
  const skills::TaskConfig& task = core_.task();
  for (size_t gi = 0; gi < d_.goals.size(); ++gi) {
    groundcell::BoundGoal& g = d_.goals[gi];
    const std::string goal = GoalName(g);
    const auto chain = task.chains.find(g.kind());
    if (chain == task.chains.end()) {
      return Reject(REASON_SKILL_NOT_ALLOWED, "no allowlisted skill chain achieves " + goal + " in task " +
                                                  task.VersionString());
    }
    const Entity subject = SubjectOf(g);
    const std::optional<Entity> target = TargetOf(g);
    for (const skills::ChainStep& step : chain->second) {
      const Skill* skill = core_.library().Find(step.skill);
      if (skill == nullptr) return Reject(REASON_SKILL_NOT_ALLOWED, step.skill + " is not in the skill library");
      Call c;
      c.skill = skill;
      c.goal = gi;
      c.idl.skill(skill->name);
      c.idl.version(skill->version);
      c.idl.makes_contact(skill->makes_contact);
      c.idl.deadline_s(skill->deadline_s);
      for (const skills::ArgBinding& b : step.args) {
        const skills::SkillInput& input = *skill->Input(b.input);
        groundcell::SkillArg a;
        a.name(input.name);
        bool present = true;
        auto entity_arg = [&](const Entity& e) {
          if (input.type == InputType::kFixture && e.fixture.empty()) {
            Reject(REASON_SKILL_NOT_ALLOWED, skill->Id() + " takes a fixture as '" + input.name + "'; " + e.label +
                                                 " is an object, and no allowlisted skill fits " + goal);
            return false;
          }
          if (input.type == InputType::kEntity && !e.fixture.empty()) {
            Reject(REASON_SKILL_NOT_ALLOWED, skill->Id() + " takes an object as '" + input.name + "'; " + e.label +
                                                 " is a fixture, and no allowlisted skill fits " + goal);
            return false;
          }
          a.kind(e.fixture.empty() ? ARG_KIND_ENTITY : ARG_KIND_FIXTURE);
          a.entity(e.id);
          a.fixture_label(e.fixture);
          c.entities[input.name] = e;
          return true;
        };
        switch (b.source) {
          case ArgSource::kSubject:
            if (!entity_arg(subject)) return false;
            break;
          case ArgSource::kTarget:
            if (!target) {
              present = false;
              break;
            }
            if (!entity_arg(*target)) return false;
            break;
          case ArgSource::kSubjectPart:
            if (S(g.subject_part()).empty()) {
              present = false;
              break;
            }
            a.kind(ARG_KIND_PART);
            a.entity(subject.id);
            a.part(g.subject_part());
            break;
          case ArgSource::kTargetPose: {
            const std::optional<Eigen::Vector3d> p = target ? PositionOf(*target) : std::nullopt;
            if (!p) {
              present = false;
              break;
            }
            groundcell::Pose3 pose;
            pose.frame().kind(FRAME_KIND_BASE);
            pose.valid(true);
            Eigen::Vector3d at = *p;
            if (target->fixture.empty()) {
              if (const auto* inst = Instance(target->id)) at.z() += inst->size()[2];  // on top of it
            }
            pose.position({at.x(), at.y(), at.z()});
            pose.orientation({0, 0, 0, 1});
            a.kind(ARG_KIND_POSE);
            a.pose(pose);
            break;
          }
          case ArgSource::kOffset:
          case ArgSource::kParameter: {
            std::optional<double> si;
            if (b.source == ArgSource::kOffset && g.offset().has_value())
              si = ToSi(g.offset().value(), g.offset().unit(), input.dimension);
            if (!si && !b.parameter.empty()) si = core_.task().parameters.at(b.parameter).value_si;
            if (!si) {
              present = false;
              break;
            }
            groundcell::QuantityValue q;
            q.has_value(true);
            q.unit(input.unit);
            q.value(*si / SiFactor(input.unit));
            a.kind(ARG_KIND_QUANTITY);
            a.amount(q);
            break;
          }
        }
        if (!present) {
          if (!input.optional)
            return Reject(REASON_SKILL_NOT_ALLOWED, skill->Id() + " needs '" + input.name + "', which " + goal +
                                                        " does not give");
          continue;
        }
        c.idl.args().push_back(a);
      }
      if (skill->name == "insert") {
        const Entity& object = c.entities.at("object");
        const Asset* asset = assets_.Find(object.asset);
        const auto target_it = c.entities.find("target");
        const std::string into = target_it == c.entities.end() ? "" : target_it->second.asset;
        if (asset == nullptr || std::find(asset->insertable_into.begin(), asset->insertable_into.end(), into) ==
                                    asset->insertable_into.end()) {
          return Reject(REASON_SKILL_NOT_ALLOWED, skill->Id() + " fits objects that insert into " + into + "; " +
                                                      object.label + " (" + object.asset + ") does not");
        }
      }
      // a call the chain already makes (same skill, same object and target) is not repeated
      auto same = [&](const Call& o) {
        if (o.skill != c.skill) return false;
        for (const auto& [name, e] : c.entities) {
          auto it = o.entities.find(name);
          if (it == o.entities.end() || it->second.id != e.id || it->second.fixture != e.fixture) return false;
        }
        return o.entities.size() == c.entities.size();
      };
      // only calls since the gripper last let go still hold: a grasp before a release is not the grasp after it
      auto since = chain_.begin();
      for (auto it = chain_.begin(); it != chain_.end(); ++it) {
        for (const PredicateUse& post : it->skill->postconditions) {
          if (post.predicate == Predicate::kGripperEmpty || post.predicate == Predicate::kReleased) since = it + 1;
        }
      }
      const auto dup = std::find_if(since, chain_.end(), same);
      if (dup != chain_.end()) {
        if (goal_last_.size() <= gi) goal_last_.resize(gi + 1, 0);
        goal_last_[gi] = std::max(goal_last_[gi], static_cast<size_t>(dup - chain_.begin()));
        continue;
      }
      c.idl.step(static_cast<uint32_t>(chain_.size() + 1));
      chain_.push_back(std::move(c));
      if (goal_last_.size() <= gi) goal_last_.resize(gi + 1, 0);
      goal_last_[gi] = chain_.size() - 1;
    }
  }
  // each goal's tolerance, once a chain fits it: the asset's for inserted(), the task's for the rest
  for (groundcell::BoundGoal& g : d_.goals) {
    const std::string goal = GoalName(g);
    groundcell::GoalTolerance tol = g.tolerance();
    if (g.kind() == GOAL_KIND_INSERTED) {
      // the object's asset file is the one source of an insertion tolerance, whatever the record says
      const Asset* asset = assets_.Find(SubjectOf(g).asset);
      tol = groundcell::GoalTolerance();
      if (asset != nullptr && asset->insertion) {
        tol.present(true);
        tol.axis_error_max_deg(asset->insertion->axis_error_max_deg);
        tol.depth_min_m(asset->insertion->depth_min_m);
        tol.depth_max_m(asset->insertion->depth_max_m);
      }
    } else {
      const auto t = task.position_tol_m.find(g.kind());
      if (t == task.position_tol_m.end())
        return Reject(REASON_GOAL_UNOBSERVABLE, goal + " has no tolerance in task " + task.VersionString());
      tol.present(true);
      tol.position_tol_m(t->second);
    }
    if (!tol.present()) {
      return Reject(REASON_GOAL_UNOBSERVABLE,
                    goal + ": the object's asset declares no insertion tolerance, so the goal cannot be observed");
    }
    g.tolerance(tol);
  }
  if (chain_.size() > 8) return Reject(REASON_SKILL_NOT_ALLOWED, "the chain needs more than 8 skill calls");
  return true;
}

bool Evaluator::CheckProhibitions() {
  for (const auto& p : task_.prohibitions()) {
    const bool keep_empty = p.kind() == PROHIBITION_KIND_KEEP_EMPTY;
    for (const Call& c : chain_) {
      for (const auto& a : c.idl.args()) {
        const bool hit = keep_empty ? (c.skill->makes_contact && a.kind() == ARG_KIND_FIXTURE &&
                                       S(a.fixture_label()) == S(p.fixture_label()) && !S(p.fixture_label()).empty())
                                    : (p.entity() != 0 && a.entity() == p.entity() &&
                                       (a.kind() == ARG_KIND_ENTITY || a.kind() == ARG_KIND_FIXTURE ||
                                        a.kind() == ARG_KIND_PART));
        if (!hit) continue;
        d_.conflict = {GoalName(d_.goals[c.goal]), S(p.text())};
        return Reject(REASON_UNSAT_CONTRACT, "the avoided entity of " + S(p.text()) + " is argument '" + S(a.name()) +
                                                 "' of " + c.skill->Id() + ", which " + GoalName(d_.goals[c.goal]) +
                                                 " needs");
      }
    }
  }
  return true;
}

std::string Evaluator::Key(const Call& c, const PredicateUse& u) const {
  std::string k = skills::PredicateName(u.predicate) + "(";
  for (size_t i = 0; i < u.args.size(); ++i) {
    if (i) k += ",";
    const auto e = c.entities.find(u.args[i]);
    if (e != c.entities.end()) {
      k += e->second.fixture.empty() ? "#" + std::to_string(e->second.id) : e->second.fixture;
    } else {
      for (const auto& a : c.idl.args()) {
        if (S(a.name()) != u.args[i]) continue;
        if (a.kind() == ARG_KIND_QUANTITY) k += Fmt("%.4f", a.amount().value() * SiFactor(a.amount().unit()));
        if (a.kind() == ARG_KIND_POSE)
          k += Fmt("%.3f", a.pose().position()[0]) + "/" + Fmt("%.3f", a.pose().position()[1]);
      }
    }
  }
  return k + ")";
}

std::string Evaluator::Text(const Call& c, const PredicateUse& u) const {
  std::string t = std::string(u.negated ? "not " : "") + skills::PredicateName(u.predicate) + "(";
  for (size_t i = 0; i < u.args.size(); ++i) {
    if (i) t += ", ";
    const auto e = c.entities.find(u.args[i]);
    if (e != c.entities.end()) {
      t += e->second.label;
      continue;
    }
    std::string v = u.args[i];
    for (const auto& a : c.idl.args()) {
      if (S(a.name()) == u.args[i] && a.kind() == ARG_KIND_QUANTITY)
        v = Fmt("%g", a.amount().value()) + " " + std::string(UnitSymbol(a.amount().unit()));
    }
    t += v;
  }
  return t + ")";
}

void Evaluator::Link(const std::string& field, EvidenceKind kind, uint32_t entity, double event_time) {
  if (snap_ == nullptr || !linked_.insert(field).second) return;
  groundcell::EvidenceLink l;
  l.field(Bounded(field, 48));
  l.kind(kind);
  l.source(snap_->id());
  l.entity(entity);
  l.event_time_s(event_time);
  l.arrival_time_s(snap_->arrival_time_s());
  l.use_time_s(in_.use_time_s);
  l.calibration_generation(snap_->calibration_generation());
  d_.evidence.push_back(l);
}

Truth Evaluator::FromEvidence(const Call& c, const PredicateUse& u, PredicateCheck& out) {
  auto arg = [&](size_t i) -> const Entity* {
    const auto it = c.entities.find(u.args[i]);
    return it == c.entities.end() ? nullptr : &it->second;
  };
  const groundcell::GripperObservation* gripper = snap_ != nullptr ? &snap_->gripper() : nullptr;
  auto gripper_text = [&]() -> std::string {
    if (!gripper->holding()) return "gripper empty, opening " + Fmt("%.0f", gripper->opening_m() * 1000) + " mm";
    return "gripper holds inst-" + std::to_string(gripper->held_instance());
  };
  switch (u.predicate) {
    case Predicate::kGripperEmpty:
    case Predicate::kHolding: {
      if (gripper == nullptr || !gripper->known()) {
        out.evidence = "the gripper state was not observed";
        return Truth::kUnknown;
      }
      Link("gripper", EVIDENCE_KIND_GRIPPER, 0, gripper->last_verified_s());
      out.evidence = gripper_text();
      if (u.predicate == Predicate::kGripperEmpty) return gripper->holding() ? Truth::kFalse : Truth::kTrue;
      return gripper->holding() && gripper->held_instance() == arg(0)->id ? Truth::kTrue : Truth::kFalse;
    }
    case Predicate::kToolReady: {
      if (snap_ == nullptr || !snap_->tool().known()) {
        out.evidence = "the tool state was not observed";
        return Truth::kUnknown;
      }
      Link("tool", EVIDENCE_KIND_TOOL, 0, snap_->tool().last_verified_s());
      out.evidence = snap_->tool().ready() ? "tool ready" : "tool not ready";
      return snap_->tool().ready() ? Truth::kTrue : Truth::kFalse;
    }
    case Predicate::kVisible: {
      const Entity& e = *arg(0);
      if (!e.fixture.empty()) {
        const auto* f = Fixture(e.fixture);
        out.evidence = f != nullptr ? "fixture " + e.fixture + " observed" : "fixture " + e.fixture + " not observed";
        if (f != nullptr) Link("fixture " + e.fixture, EVIDENCE_KIND_FIXTURE, f->instance_id(), f->last_verified_s());
        return f != nullptr ? Truth::kTrue : Truth::kUnknown;
      }
      const auto* i = Instance(e.id);
      if (i == nullptr) {
        out.evidence = e.label + " is not in the current observation";
        return Truth::kFalse;
      }
      Link("instance " + e.label, EVIDENCE_KIND_INSTANCE, e.id, i->last_verified_s());
      out.evidence = e.label + " seen, visibility " + Fmt("%.2f", i->visibility());
      return Truth::kTrue;
    }
    case Predicate::kReachable: {
      // whether the arm can get there is the geometry gate's question (IK, collision); here the
      // place must be known in the base frame
      Entity e;
      if (const Entity* a = arg(0)) e = *a;
      bool known = true;
      if (arg(0) != nullptr) {
        known = PositionOf(e).has_value();
      } else {
        for (const auto& a : c.idl.args()) {
          if (S(a.name()) == u.args[0]) known = a.pose().valid();
        }
      }
      out.evidence = known ? "position known in base; reach is checked by the geometry gate"
                           : "no base-frame position for " + u.args[0];
      return known ? Truth::kTrue : Truth::kUnknown;
    }
    case Predicate::kSocketEmpty:
    case Predicate::kSocketOccupiedBy: {
      const Entity& f = *arg(0);
      const auto* o = Fixture(f.fixture);
      if (o == nullptr) {
        out.evidence = "socket " + f.fixture + " not observed";
        out.occupancy = true;
        return Truth::kUnknown;
      }
      Link("fixture " + f.fixture, EVIDENCE_KIND_FIXTURE, o->instance_id(), o->last_verified_s());
      if (o->occupancy() == OCCUPANCY_STATE_UNKNOWN) {
        out.evidence = "socket " + f.fixture + ": occupancy unknown, " +
                       Fmt("%.0f", 100 * o->bore_visible_fraction()) + "% of the bore visible";
        out.occupancy = true;
        return Truth::kUnknown;
      }
      const bool occupied = o->occupancy() == OCCUPANCY_STATE_OCCUPIED;
      out.evidence = "socket " + f.fixture + ": " +
                     (occupied ? "occupied" + (o->occupant() != 0 ? " by inst-" + std::to_string(o->occupant()) : "")
                               : std::string("empty")) +
                     " (score " + Fmt("%.2f", o->score()) + ")";
      if (u.predicate == Predicate::kSocketEmpty) return occupied ? Truth::kFalse : Truth::kTrue;
      return occupied && o->occupant() == arg(1)->id ? Truth::kTrue : Truth::kFalse;
    }
    case Predicate::kClearOfAvoided: {
      // an avoided entity the arm must keep clear of needs a base-frame position, or nothing can keep clear of it
      for (const auto& p : task_.prohibitions()) {
        if (p.entity() == 0 || !S(p.fixture_label()).empty() || p.kind() == PROHIBITION_KIND_NOT_GRASP ||
            p.kind() == PROHIBITION_KIND_KEEP_EMPTY)
          continue;
        Entity avoided;
        avoided.id = p.entity();
        if (!PositionOf(avoided)) {
          out.evidence = "the avoided entity of " + S(p.text()) + " has no base-frame position in the current observation";
          return Truth::kUnknown;
        }
      }
      // a keep_away with a distance is decided here from the perceived positions; contact and
      // clearance along the motion are the geometry gate's
      for (const auto& p : task_.prohibitions()) {
        if (p.kind() != PROHIBITION_KIND_KEEP_AWAY || p.entity() == 0 || !p.distance().has_value()) continue;
        const auto limit = ToSi(p.distance().value(), p.distance().unit(), Dimension::kLength);
        Entity avoided;
        avoided.id = p.entity();
        const auto from = PositionOf(avoided);
        if (!limit || !from) continue;
        for (const auto& [name, e] : c.entities) {
          const auto at = PositionOf(e);
          if (!at) continue;
          const double dist = (*at - *from).head<2>().norm();
          if (dist < *limit) {
            out.evidence = e.label + " is " + Fmt("%.3f", dist) + " m from the avoided entity of " + S(p.text()) +
                           ", closer than " + Fmt("%.3f", *limit) + " m";
            return Truth::kFalse;
          }
        }
      }
      out.evidence = "no avoided entity in any argument; clearance along the path is checked by the geometry gate";
      return Truth::kTrue;
    }
    case Predicate::kAbove:
    case Predicate::kAligned:
    case Predicate::kInserted:
    case Predicate::kPlacedAt:
    case Predicate::kReleased:
    case Predicate::kAtRetreat:
      out.evidence = "not observable before the motion, and no earlier skill of the chain achieves it";
      return Truth::kUnknown;
  }
  return Truth::kUnknown;
}

Truth Evaluator::Decide(const Call& c, const PredicateUse& u, PredicateCheck& out) {
  // what the chain itself has made true or false
  std::optional<bool> chain;
  if (u.predicate == Predicate::kGripperEmpty && state_.held) chain = *state_.held == 0;
  if (u.predicate == Predicate::kHolding && state_.held) chain = *state_.held == c.entities.at(u.args[0]).id;
  if (u.predicate == Predicate::kSocketEmpty) {
    auto it = state_.socket_empty.find(c.entities.at(u.args[0]).fixture);
    if (it != state_.socket_empty.end()) chain = it->second;
  }
  if (auto it = state_.facts.find(Key(c, u)); it != state_.facts.end()) chain = it->second;
  Truth t;
  if (chain) {
    out.from_chain = true;
    out.evidence = "made so by an earlier skill of the chain";
    t = *chain ? Truth::kTrue : Truth::kFalse;
  } else {
    t = FromEvidence(c, u, out);
  }
  if (u.negated && t != Truth::kUnknown) t = t == Truth::kTrue ? Truth::kFalse : Truth::kTrue;
  return t;
}

void Evaluator::Apply(const Call& c, const PredicateUse& u) {
  const bool v = !u.negated;
  auto id = [&](size_t i) { return c.entities.at(u.args[i]).id; };
  switch (u.predicate) {
    case Predicate::kHolding:
      state_.held = v ? id(0) : 0;
      break;
    case Predicate::kGripperEmpty:
      if (v) state_.held = 0;
      break;
    case Predicate::kReleased:
      if (v && state_.held == id(0)) state_.held = 0;
      break;
    case Predicate::kInserted:
      state_.socket_empty[c.entities.at(u.args[1]).fixture] = !v;
      break;
    case Predicate::kSocketOccupiedBy:
      state_.socket_empty[c.entities.at(u.args[0]).fixture] = !v;
      break;
    case Predicate::kAbove: {
      // the object is above one place at a time
      const std::string prefix = "above(#" + std::to_string(id(0)) + ",";
      for (auto it = state_.facts.begin(); it != state_.facts.end();) {
        it = it->first.rfind(prefix, 0) == 0 ? state_.facts.erase(it) : std::next(it);
      }
      break;
    }
    default:
      break;
  }
  // the gripper's state is state_.held alone, never a fact that could outlive a later release
  if (u.predicate != Predicate::kHolding && u.predicate != Predicate::kGripperEmpty) state_.facts[Key(c, u)] = v;
}

bool Evaluator::Achieved(const groundcell::BoundGoal& g) const {
  const std::string subject = "#" + std::to_string(g.subject());
  const std::string target = S(g.target_fixture()).empty() ? "#" + std::to_string(g.target()) : S(g.target_fixture());
  auto any = [&](const std::string& prefix) {
    for (const auto& [k, v] : state_.facts) {
      if (v && k.rfind(prefix, 0) == 0) return true;
    }
    return false;
  };
  switch (g.kind()) {
    case GOAL_KIND_GRASPED:
      return state_.held && *state_.held == g.subject();
    case GOAL_KIND_ABOVE:
    case GOAL_KIND_AT:
      return any("above(" + subject + "," + target + ",");
    case GOAL_KIND_INSERTED:
      return any("inserted(" + subject + "," + target + ")");
    case GOAL_KIND_PLACED:
      return any("placed_at(" + subject + ",");
    case GOAL_KIND_RELEASED:
      return any("released(" + subject + ")");
    case GOAL_KIND_RETREATED:
      return any("at_retreat(");
    default:
      return false;
  }
}

void Evaluator::Simulate() {
  for (size_t i = 0; i < chain_.size(); ++i) {
    const Call& c = chain_[i];
    for (const PredicateUse& u : c.skill->preconditions) {
      // a predicate over an optional input the chain does not bind is not evaluated
      if (std::any_of(u.args.begin(), u.args.end(), [&](const std::string& a) {
            const skills::SkillInput* in = c.skill->Input(a);
            if (in->type != InputType::kEntity && in->type != InputType::kFixture) return false;
            return c.entities.count(a) == 0;
          }))
        continue;
      PredicateCheck check;
      check.step = c.idl.step();
      check.skill = c.skill->Id();
      check.predicate = Text(c, u);
      check.value = Decide(c, u, check);
      d_.checks.push_back(check);
    }
    for (const PredicateUse& u : c.skill->postconditions) Apply(c, u);
  }
}

void Evaluator::Finish() {
  // the links of the grounded task first (bindings, prohibitions, fixtures), then this gate's
  std::vector<groundcell::EvidenceLink> all(task_.evidence().begin(), task_.evidence().end());
  for (const auto& l : d_.evidence) all.push_back(l);
  for (size_t i = 0; i < d_.skills.size(); ++i) {
    groundcell::EvidenceLink l;
    l.field("skills[" + std::to_string(i) + "]");
    l.kind(EVIDENCE_KIND_SKILL);
    l.use_time_s(in_.use_time_s);
    all.push_back(l);
  }
  std::vector<groundcell::EvidenceLink> unique;
  for (const auto& l : all) {
    const bool dup = std::any_of(unique.begin(), unique.end(), [&](const groundcell::EvidenceLink& u) {
      return u.field() == l.field() && u.kind() == l.kind() && u.entity() == l.entity() && u.source() == l.source();
    });
    if (!dup) unique.push_back(l);
  }
  all = std::move(unique);
  if (all.size() > 32) all.resize(32);
  d_.evidence = std::move(all);
}

PreconditionDecision Evaluator::Run() {
  d_.goals.assign(task_.goals().begin(), task_.goals().end());
  std::stable_sort(d_.goals.begin(), d_.goals.end(),
                   [](const auto& a, const auto& b) { return a.step() < b.step(); });
  if (d_.goals.empty()) {
    Reject(REASON_GOAL_UNOBSERVABLE, "the task has no goal predicate");
    return d_;
  }
  if (!BuildChain() || !CheckProhibitions()) return d_;
  Simulate();
  for (size_t gi = 0; gi < d_.goals.size(); ++gi) {
    // replay up to the goal's last skill to see that the chain achieves it there
    State saved = state_;
    state_ = {};
    for (size_t i = 0; i <= goal_last_[gi] && i < chain_.size(); ++i) {
      for (const PredicateUse& u : chain_[i].skill->postconditions) Apply(chain_[i], u);
    }
    const bool ok = Achieved(d_.goals[gi]);
    state_ = std::move(saved);
    if (!ok) {
      Reject(REASON_SKILL_NOT_ALLOWED, "the chain of task " + core_.task().VersionString() + " does not achieve " +
                                           GoalName(d_.goals[gi]));
      return d_;
    }
  }
  const PredicateCheck* first_false = nullptr;
  const PredicateCheck* first_occupancy = nullptr;
  const PredicateCheck* first_unknown = nullptr;
  for (const PredicateCheck& c : d_.checks) {
    std::string line = c.skill + ": " + c.predicate + " is " + TruthName(c.value) + ": " + c.evidence;
    if (c.value == Truth::kFalse) {
      if (first_false == nullptr) first_false = &c;
      d_.unsatisfied.push_back(line);
    } else if (c.value == Truth::kUnknown) {
      if (c.occupancy && first_occupancy == nullptr) first_occupancy = &c;
      if (first_unknown == nullptr) first_unknown = &c;
      d_.unsatisfied.push_back(line);
    }
  }
  auto describe = [](const PredicateCheck& c) { return c.skill + " needs " + c.predicate + ": " + c.evidence; };
  if (first_false != nullptr) {
    Reject(REASON_PRECONDITION_FAILED, describe(*first_false));
    d_.unsatisfied.erase(std::remove_if(d_.unsatisfied.begin(), d_.unsatisfied.end(),
                                        [](const std::string& s) { return s.find(" is false: ") == std::string::npos; }),
                         d_.unsatisfied.end());
  } else if (first_occupancy != nullptr) {
    // part of the bore in view: another look can decide it; none in view: a person must
    const auto* o = Fixture(first_occupancy->predicate.substr(first_occupancy->predicate.find('(') + 1,
                                                              first_occupancy->predicate.find(')') -
                                                                  first_occupancy->predicate.find('(') - 1));
    d_.outcome = o != nullptr && o->bore_visible_fraction() > 0 ? OUTCOME_INSPECT : OUTCOME_REQUEST_HUMAN;
    d_.reason = REASON_OCCUPANCY_UNKNOWN;
    d_.detail = describe(*first_occupancy);
  } else if (first_unknown != nullptr) {
    d_.outcome = OUTCOME_INSPECT;
    d_.reason = REASON_PRECONDITION_UNKNOWN;
    d_.detail = describe(*first_unknown);
  } else {
    d_.pass = true;
    d_.outcome = OUTCOME_PROPOSAL;
    for (const Call& c : chain_) d_.skills.push_back(c.idl);
  }
  Finish();
  return d_;
}

}  // namespace

std::string TruthName(Truth t) {
  switch (t) {
    case Truth::kTrue:
      return "true";
    case Truth::kFalse:
      return "false";
    case Truth::kUnknown:
      return "unknown";
  }
  return "?";
}

PreconditionCore::PreconditionCore(CellConfig cell, AssetLibrary assets, skills::SkillLibrary library,
                                   skills::TaskConfig task)
    : cell_(std::move(cell)), assets_(std::move(assets)), library_(std::move(library)), task_(std::move(task)) {}

PreconditionDecision PreconditionCore::Evaluate(const PreconditionInput& in) const {
  Evaluator e(*this, assets_, in);
  return e.Run();
}

}  // namespace groundcell::precondition
