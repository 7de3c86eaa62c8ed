#include "precondition_gate_node.hpp"

#include "gc_records_fast.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/deadlines.hpp"
#include "groundcell/gate_inbox.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/signed_lineage.hpp"
#include "groundcell/service_cell.hpp"
#include "groundcell/spans.hpp"

namespace groundcell::precondition {

namespace {


PreconditionCore MakeCore(ServiceContext& ctx) {
  skills::SkillLibrary library = skills::LoadSkillLibrary(ctx.Param("skills", skills::DefaultSkillDir()));
  skills::TaskConfig task = skills::LoadTask(ctx.Param("task", skills::DefaultTaskFile()), library);
  return PreconditionCore(ServiceCell(ctx), LoadAssetLibrary(ctx.Param("assets", DefaultAssetDir())),
                          std::move(library), std::move(task));
}

}  // namespace

PreconditionGate::PreconditionGate(ServiceContext& ctx)
    : ctx_(ctx),
      core_(MakeCore(ctx)),
      proposals_(ctx.AdvertiseAnswers(topics::kProposal)),
      verdicts_(ctx.AdvertiseAnswers(topics::kVerdict)),
      security_(ctx.AdvertiseAnswers(topics::kSecurity)),
      pending_(
          ctx, [this](const groundcell::GroundedTask& t) { return TryJudge(t); },
          [this](const groundcell::GroundedTask& t) { RefuseExpired(ctx_, verdicts_, STAGE_PRECONDITION, t, "waited for the scene snapshots up to its use time"); }, core_.cell().budgets.Of(STAGE_PRECONDITION)) {
  subs_.push_back(ctx.Subscribe(topics::kScene, [this](const groundcell::SceneSnapshot& s, const SampleInfo&) {
    if (scenes_.Add(s)) pending_.Retry();
  }));
  subs_.push_back(ctx.Subscribe(topics::kFresh, [this](const groundcell::GroundedTask& t, const SampleInfo&) {
    if (!ctx_.FirstSight(t.id(), t.prov().published_wall_ns())) return;
    pending_.Offer(t);
  }));
  ctx.log().info("skill library {} ({} skills), task {}", core_.library().sha256, core_.library().skills.size(),
                 core_.task().VersionString());
}

void PreconditionGate::Tick() { pending_.Retry(); }

bool PreconditionGate::TryJudge(const groundcell::GroundedTask& t) {
  const std::string gap = ctx_.lineage().CheckRecord(t, STAGE_PRECONDITION, t.parent_id());
  if (!gap.empty()) {
    security_.Write(MakeLineageViolation(ctx_.name(), STAGE_PRECONDITION, t.id(), t.prov(), gap));
    ctx_.log().warn("security event lineage_violation: task {} ({})", HexU64(t.id()), gap);
    PublishVerdict(t, OUTCOME_REJECT, REASON_NOT_AUTHORIZED, "input refused: " + gap, {}, {});
    return true;
  }
  const double use_time = t.prov().use_time_s();
  const groundcell::SceneSnapshot* bound = scenes_.ById(t.snapshot_id());
  if (bound == nullptr) return false;  // the snapshot may still be on the way
  const groundcell::SceneSnapshot* evidence = bound;
  if (bound != nullptr) {
    const SceneStore::Lookup latest = scenes_.LatestArrived(bound->scene().to_string(), use_time);
    if (!latest.settled) return false;
    if (latest.snapshot != nullptr) evidence = latest.snapshot;
  }
  if (evidence == nullptr) {
    PublishVerdict(t, OUTCOME_REJECT, REASON_STALE_OBSERVATION,
                   "the scene snapshot the task was grounded on never reached the precondition gate", {}, {});
    return true;
  }
  const PreconditionDecision d = spans::Timed("core", [&] { return core_.Evaluate({&t, evidence, use_time}); });
  ctx_.progress().Processed();
  if (Expired(t.prov(), WallNowNs())) {
    RefuseExpired(ctx_, verdicts_, STAGE_PRECONDITION, t, "the preconditions were judged after it");
    return true;
  }
  if (!d.pass) {
    PublishVerdict(t, d.outcome, d.reason, d.detail, d.unsatisfied, d.conflict);
    return true;
  }
  groundcell::Proposal p;
  p.parent_id(t.id());
  for (const auto& s : d.skills) p.skills().push_back(s);
  for (const auto& g : d.goals) p.goals().push_back(g);
  p.prohibitions(t.prohibitions());
  p.content_sha256(ProposalContentHash(p));
  groundcell::VersionTuple v = t.prov().versions();
  v.skill_library(Bounded(core_.library().sha256, 40));
  v.task(Bounded(core_.task().VersionString() + "/" + core_.task().sha256.substr(0, 16), 40));
  p.prov(ChildProvenance(ctx_.name(), t.prov(), v, use_time, core_.cell().budgets.Of(STAGE_GEOMETRY), WallNowNs()));
  for (const auto& e : d.evidence) p.evidence().push_back(e);
  p.lineage(t.lineage());
  ctx_.lineage().Seal(p, STAGE_PRECONDITION, t.id(), ctx_.name());
  proposals_.Write(p);
  return true;
}

void PreconditionGate::PublishVerdict(const groundcell::GroundedTask& t, Outcome outcome, Reason reason,
                                      const std::string& detail, const std::vector<std::string>& unsatisfied,
                                      const std::vector<std::string>& conflict) {
  const std::string dialogue = t.prov().dialogue().to_string();
  groundcell::VersionTuple versions = t.prov().versions();
  versions.skill_library(Bounded(core_.library().sha256, 40));
  versions.task(Bounded(core_.task().VersionString() + "/" + core_.task().sha256.substr(0, 16), 40));
  groundcell::GateVerdict v;
  v.parent_id(t.id());
  v.prov(ChildProvenance(ctx_.name(), t.prov(), versions, t.prov().use_time_s(), 0, WallNowNs()));
  v.lineage(t.lineage());
  v.stage(STAGE_PRECONDITION);
  v.outcome(outcome);
  v.reason(reason);
  for (size_t i = 0; i < unsatisfied.size() && i < 8; ++i) v.unsatisfied().push_back(Bounded(unsatisfied[i], 128));
  for (size_t i = 0; i < conflict.size() && i < 8; ++i) v.conflict_set().push_back(Bounded(conflict[i], 128));
  v.detail(Bounded(detail, 512));
  v.id(DeriveRecordId("verdict", t.id(),
                      std::string(idl::ToString(outcome)) + "/" + std::string(idl::ToString(reason)) + "/" + detail));
  v.dialogue_state(MakeDialogueState(dialogue, outcome, QUESTION_KIND_NONE, "", 0, 0));
  verdicts_.Write(v);
}

}  // namespace groundcell::precondition
