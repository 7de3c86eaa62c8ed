#include "freshness_gate_node.hpp"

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

namespace groundcell::freshness {

namespace {


}  // namespace

FreshnessGate::FreshnessGate(ServiceContext& ctx)
    : ctx_(ctx),
      core_(ServiceCell(ctx)),
      fresh_(ctx.AdvertiseAnswers(topics::kFresh)),
      verdicts_(ctx.AdvertiseAnswers(topics::kVerdict)),
      security_(ctx.AdvertiseAnswers(topics::kSecurity)),
      pending_(
          ctx, [this](const groundcell::GroundedTask& t) { return TryJudge(t); },
          [this](const groundcell::GroundedTask& t) { RefuseExpired(ctx_, verdicts_, STAGE_FRESHNESS, t, "waited for the observations up to its use time"); }, core_.cell().budgets.Of(STAGE_FRESHNESS)) {
  subs_.push_back(ctx.Subscribe(topics::kScene, [this](const groundcell::SceneSnapshot& s, const SampleInfo&) {
    if (scenes_.Add(s)) pending_.Retry();
  }));
  subs_.push_back(ctx.Subscribe(topics::kGrounded, [this](const groundcell::GroundedTask& t, const SampleInfo&) {
    if (!ctx_.FirstSight(t.id(), t.prov().published_wall_ns())) return;
    pending_.Offer(t);
  }));
  ctx.log().info("cell {}: {} freshness limits", core_.cell().VersionString(), core_.cell().freshness_s.size());
}

void FreshnessGate::Tick() { pending_.Retry(); }

bool FreshnessGate::TryJudge(const groundcell::GroundedTask& t) {
  const double use_time = t.prov().use_time_s();
  if (const std::string gap = ctx_.lineage().CheckRecord(t, STAGE_FRESHNESS, t.parent_id()); !gap.empty()) {
    security_.Write(MakeLineageViolation(ctx_.name(), STAGE_FRESHNESS, t.id(), t.prov(), gap));
    ctx_.log().warn("security event lineage_violation: task {} ({})", HexU64(t.id()), gap);
    FreshnessDecision refused;
    refused.reason = REASON_NOT_AUTHORIZED;
    refused.detail = "input refused: " + gap;
    PublishReject(t, refused);
    return true;
  }
  const groundcell::SceneSnapshot* bound = scenes_.ById(t.snapshot_id());
  if (bound == nullptr) return false;  // the snapshot it was grounded in may still be on the way
  FreshnessInput in;
  in.task = &t;
  in.bound = bound;
  in.use_time_s = use_time;
  in.use_wall_ns = WallNowNs();
  // the turn's deadline is when it was said plus the end-to-end budget
  if (t.prov().deadline_wall_ns() > 0) {
    in.said_wall_ns = t.prov().deadline_wall_ns() - static_cast<int64_t>(core_.cell().budgets.end_to_end_s * 1e9);
  }
  bool settled = false;
  in.observed = scenes_.ObservedBy(bound->scene().to_string(), use_time, &settled);
  if (!settled) return false;
  FreshnessDecision d = spans::Timed("core", [&] { return core_.Evaluate(in); });
  ctx_.progress().Processed();
  if (Expired(t.prov(), WallNowNs())) {
    RefuseExpired(ctx_, verdicts_, STAGE_FRESHNESS, t, "freshness finished after it");
    return true;
  }
  const std::string dialogue = t.prov().dialogue().to_string();
  if (d.pass) {
    groundcell::GroundedTask f = t;
    f.parent_id(t.id());
    f.prov(ChildProvenance(ctx_.name(), t.prov(), t.prov().versions(), use_time,
                           core_.cell().budgets.Of(STAGE_PRECONDITION), WallNowNs()));
    f.evidence().clear();
    for (const auto& e : d.evidence) f.evidence().push_back(e);
    ctx_.lineage().Seal(f, STAGE_FRESHNESS, t.id(), ctx_.name());
    fresh_.Write(f);
    return true;
  }
  PublishReject(t, d);
  return true;
}

void FreshnessGate::PublishReject(const groundcell::GroundedTask& t, const FreshnessDecision& d) {
  const std::string dialogue = t.prov().dialogue().to_string();
  groundcell::GateVerdict v;
  v.parent_id(t.id());
  v.prov(ChildProvenance(ctx_.name(), t.prov(), t.prov().versions(), t.prov().use_time_s(), 0, WallNowNs()));
  v.lineage(t.lineage());
  v.stage(STAGE_FRESHNESS);
  v.outcome(OUTCOME_REJECT);
  v.reason(d.reason);
  for (size_t i = 0; i < d.stale.size() && i < 8; ++i) v.unsatisfied().push_back(Bounded(d.stale[i], 128));
  v.detail(Bounded(d.detail, 512));
  v.id(DeriveRecordId("verdict", t.id(), "reject/" + std::string(idl::ToString(d.reason)) + "/" + d.detail));
  v.dialogue_state(MakeDialogueState(dialogue, OUTCOME_REJECT, QUESTION_KIND_NONE, "", 0, 0));
  verdicts_.Write(v);
}

}  // namespace groundcell::freshness
