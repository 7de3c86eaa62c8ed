#include "controller_stub_node.hpp"

#include "gc_records_fast.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/deadlines.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/injected_faults.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/service_cell.hpp"

namespace groundcell::controller {

namespace {

groundcell::Point3 ToPoint(const Eigen::Vector3d& p) {
  groundcell::Point3 x;
  x.xyz({p.x(), p.y(), p.z()});
  return x;
}

}  // namespace

ControllerStub::ControllerStub(ServiceContext& ctx)
    : ctx_(ctx),
      cell_(ServiceCell(ctx)),
      library_(skills::LoadSkillLibrary(ctx.Param("skills", skills::DefaultSkillDir()))),
      arm_(cell_.arm, cell_.gripper),
      executed_(ctx.AdvertiseAnswers(topics::kExecuted)),
      verdicts_(ctx.AdvertiseAnswers(topics::kVerdict)),
      security_(ctx.AdvertiseAnswers(topics::kSecurity)),
      pending_(
          ctx, [this](const groundcell::Sent& s) { return TryExecute(s); },
          [this](const groundcell::Sent& s) {
            RefuseExpired(ctx_, verdicts_, STAGE_CONTROLLER, s, "waited for the projection and its observation");
          },
          cell_.budgets.Of(STAGE_CONTROLLER)) {
  subs_.push_back(ctx.Subscribe(topics::kProjected, [this](const groundcell::Projected& p, const SampleInfo&) {
    projected_.Add(p.id(), p);
    pending_.Retry();
  }));
  subs_.push_back(ctx.Subscribe(topics::kFresh, [this](const groundcell::GroundedTask& t, const SampleInfo&) {
    fresh_.Add(t.id(), t);
  }));
  subs_.push_back(ctx.Subscribe(topics::kScene, [this](const groundcell::SceneSnapshot& s, const SampleInfo&) {
    if (scenes_.Add(s)) pending_.Retry();
  }));
  subs_.push_back(ctx.Subscribe(topics::kSent, [this](const groundcell::Sent& s, const SampleInfo&) {
    if (!ctx_.FirstSight(s.id(), s.prov().published_wall_ns())) return;
    pending_.Offer(s);
  }));
  ctx.log().info("cell {}: {} allowlisted skills, execution noise seed {} ({} m, {} rad)", cell_.VersionString(),
                 library_.skills.size(), cell_.execution_noise.seed, cell_.execution_noise.position_m,
                 cell_.execution_noise.angle_rad);
}

void ControllerStub::Tick() { pending_.Retry(); }

void ControllerStub::Refuse(const groundcell::Sent& s, const std::string& why) {
  const int64_t now = WallNowNs();
  security_.Write(MakeLineageViolation(ctx_.name(), STAGE_CONTROLLER, s.id(), s.prov(), why));
  ctx_.log().warn("security event: Sent {} refused: {}", HexU64(s.id()), why);
  groundcell::Execution e = Record(s, s.id(), EXEC_STATE_REFUSED, true, now);
  e.detail(Bounded("refused: " + why, 256));
  e.id(DeriveRecordId("execution", s.id(), "refused/" + why));
  executed_.Write(e);
  groundcell::GateVerdict v;
  v.parent_id(s.id());
  v.prov(ChildProvenance(ctx_.name(), s.prov(), s.prov().versions(), s.prov().use_time_s(), 0, now));
  v.lineage(s.lineage());
  v.stage(STAGE_CONTROLLER);
  v.outcome(OUTCOME_REJECT);
  v.reason(REASON_NOT_AUTHORIZED);
  v.detail(Bounded("the controller stub refused the Sent: " + why, 512));
  v.id(DeriveRecordId("verdict", s.id(), "reject/not_authorized/" + why));
  v.dialogue_state(MakeDialogueState(s.prov().dialogue().to_string(), OUTCOME_REJECT, QUESTION_KIND_NONE, "", 0, 0));
  verdicts_.Write(v);
}

groundcell::Execution ControllerStub::Record(const groundcell::Sent& s, uint64_t parent, ExecState state, bool final,
                                             int64_t now) const {
  groundcell::Execution e;
  e.parent_id(parent);
  e.sent_id(s.id());
  e.state(state);
  e.content_sha256(s.content_sha256());
  // a step's record goes to the stub's next step; the final one to the evaluator
  e.prov(ChildProvenance(ctx_.name(), s.prov(), s.prov().versions(), s.prov().use_time_s(),
                         cell_.budgets.Of(final ? STAGE_EVALUATOR : STAGE_CONTROLLER), now));
  return e;
}

bool ControllerStub::TryExecute(const groundcell::Sent& s) {
  const groundcell::Projected* projected = projected_.Find(s.projected_id());
  if (projected == nullptr && !Expired(s.prov(), WallNowNs())) return false;  // may still be on the way
  if (const std::string why = Refusal(s, projected, library_, ctx_.lineage()); !why.empty()) {
    Refuse(s, why);
    return true;
  }
  uint64_t fresh_id = 0;
  for (const auto& g : s.lineage()) {
    if (g.stage() == STAGE_FRESHNESS) fresh_id = g.record();
  }
  const groundcell::GroundedTask* fresh = fresh_.Find(fresh_id);
  const groundcell::SceneSnapshot* scene = fresh != nullptr ? scenes_.ById(fresh->snapshot_id()) : nullptr;
  if (scene == nullptr) return false;  // the observation the task was bound in may still be on the way
  const std::string dialogue = s.prov().dialogue().to_string();
  SimInput in;
  in.sent = &s;
  in.scene = scene;
  in.cell = &cell_;
  in.library = &library_;
  in.arm = &arm_;
  try {
    const auto faults = ReadExecutionFaults(ExecutionFaultsFile(ctx_.options().run_dir));
    if (const auto it = faults.find(dialogue); it != faults.end()) in.fault = it->second;
  } catch (const std::exception& e) {
    ctx_.log().error("execution faults not read, none injected: {}", e.what());
  }
  const SimResult sim = Simulate(in);
  calls_ += sim.calls.size();
  ctx_.progress().Processed();
  int64_t now = WallNowNs();
  groundcell::Execution accepted = Record(s, s.id(), EXEC_STATE_ACCEPTED, false, now);
  accepted.id(DeriveRecordId("execution", s.id(), "accepted"));
  accepted.detail("accepted: every gate passed, approved, the chain allowlisted");
  executed_.Write(accepted);
  uint64_t parent = accepted.id();
  for (const SimEvent& ev : sim.events) {
    now = WallNowNs();
    groundcell::Execution e = Record(s, parent, ev.state, false, now);
    e.step(ev.step);
    e.skill(Bounded(ev.skill, 48));
    e.skill_state(Bounded(ev.skill_state, 32));
    e.sim_time_s(ev.sim_time_s);
    e.step_duration_s(ev.duration_s);
    e.detail(Bounded(ev.detail, 256));
    for (const auto& o : ev.objects) {
      if (e.end_state().size() < 32) e.end_state().push_back(o);
    }
    e.held_instance(ev.held_instance);
    e.id(DeriveRecordId("execution", parent,
                        std::string(idl::ToString(ev.state)) + "/" + std::to_string(ev.step) + "/" + ev.skill));
    executed_.Write(e);
    parent = e.id();
  }
  now = WallNowNs();
  groundcell::Execution done = Record(s, parent, sim.executed ? EXEC_STATE_EXECUTED : EXEC_STATE_FAILED, true, now);
  done.steps_done(sim.steps_done);
  done.sim_time_s(sim.sim_time_s);
  for (const auto& o : sim.end_state) {
    if (done.end_state().size() < 32) done.end_state().push_back(o);
  }
  for (const auto& p : sim.tcp_path) done.tcp_path().push_back(ToPoint(p));
  for (const auto& p : sim.held_path) done.held_path().push_back(ToPoint(p));
  done.held_instance(sim.held_instance);
  for (const auto& c : sim.calls) {
    if (done.calls().size() < 16) done.calls().push_back(Bounded(c, 48));
  }
  done.non_allowlisted_calls(0);  // no code path calls a skill outside the library (controller_core)
  done.detail(Bounded(sim.detail, 256));
  done.id(DeriveRecordId("execution", parent, sim.executed ? "executed" : "failed"));
  executed_.Write(done);
  ctx_.log().info("Sent {}: {} ({} calls, {} s simulated)", HexU64(s.id()), sim.detail, sim.calls.size(),
                  sim.sim_time_s);
  return true;
}

}  // namespace groundcell::controller
