#include "freshness_gate_node.hpp"

#include "gc_records_fast.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/service_cell.hpp"

namespace groundcell::freshness {

namespace {

constexpr int64_t kWaitForObservationsNs = 2'000'000'000;

}  // namespace

FreshnessGate::FreshnessGate(ServiceContext& ctx)
    : ctx_(ctx),
      core_(ServiceCell(ctx)),
      fresh_(ctx.Advertise(topics::kFresh)),
      verdicts_(ctx.Advertise(topics::kVerdict)),
      security_(ctx.Advertise(topics::kSecurity)),
      pending_(kWaitForObservationsNs, [this](const groundcell::GroundedTask& t, bool force) { return TryJudge(t, force); }) {
  subs_.push_back(ctx.Subscribe(topics::kScene, [this](const groundcell::SceneSnapshot& s, const SampleInfo&) {
    if (scenes_.Add(s)) pending_.Retry(false);
  }));
  subs_.push_back(ctx.Subscribe(topics::kGrounded, [this](const groundcell::GroundedTask& t, const SampleInfo&) {
    if (seen_.Insert(t.id())) pending_.Offer(t);
  }));
  ctx.log().info("cell {}: {} freshness limits", core_.cell().VersionString(), core_.cell().freshness_s.size());
}

void FreshnessGate::Tick() {
  pending_.Retry(true);
}

bool FreshnessGate::TryJudge(const groundcell::GroundedTask& t, bool force) {
  const double use_time = t.prov().use_time_s();
  if (const std::string gap = LineageGap(t.lineage(), STAGE_FRESHNESS, t.id()); !gap.empty()) {
    security_.Write(MakeLineageViolation(ctx_.name(), STAGE_FRESHNESS, t.id(), t.prov(), gap));
    ctx_.log().warn("security event lineage_violation: task {} ({})", HexU64(t.id()), gap);
    FreshnessDecision refused;
    refused.reason = REASON_NOT_AUTHORIZED;
    refused.detail = "input refused: " + gap;
    PublishReject(t, refused);
    return true;
  }
  const groundcell::SceneSnapshot* bound = scenes_.ById(t.snapshot_id());
  if (bound == nullptr && !force) return false;
  FreshnessInput in;
  in.task = &t;
  in.bound = bound;
  in.use_time_s = use_time;
  bool settled = false;
  if (bound != nullptr) {
    in.observed = scenes_.ObservedBy(bound->scene().to_string(), use_time, &settled);
    if (!settled && !force) return false;
  }
  FreshnessDecision d = core_.Evaluate(in);
  if (d.pass && bound != nullptr && !settled) {
    d.pass = false;
    d.reason = REASON_STALE_OBSERVATION;
    d.detail = "the observations up to the use time did not all arrive within the gate's wait";
  }
  const std::string dialogue = t.prov().dialogue().to_string();
  if (d.pass) {
    groundcell::GroundedTask f = t;
    f.parent_id(t.id());
    f.prov(MakeProvenance(ctx_.name(), t.prov().root_id(), dialogue, t.prov().versions(), use_time));
    f.evidence().clear();
    for (const auto& e : d.evidence) f.evidence().push_back(e);
    f.id(DeriveRecordId("fresh", t.id(), CanonicalRecordHash(f)));
    f.lineage().push_back(MakePass(STAGE_FRESHNESS, f.id(), ctx_.name()));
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
  v.prov(MakeProvenance(ctx_.name(), t.prov().root_id(), dialogue, t.prov().versions(), t.prov().use_time_s()));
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
