#include "grounding_gate_node.hpp"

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

namespace groundcell::grounding {

namespace {

constexpr size_t kMaxRemembered = 20000;
/** A dialogue's scene session is remembered as long as the proposer remembers the dialogue. */
constexpr int64_t kRememberedNs = 120'000'000'000;

}  // namespace

GroundingGate::GroundingGate(ServiceContext& ctx)
    : ctx_(ctx),
      core_(ServiceCell(ctx), LoadAssetLibrary(ctx.Param("assets", DefaultAssetDir()))),
      grounded_(ctx.AdvertiseAnswers(topics::kGrounded)),
      verdicts_(ctx.AdvertiseAnswers(topics::kVerdict)),
      security_(ctx.AdvertiseAnswers(topics::kSecurity)),
      pending_(
          ctx, [this](const groundcell::IntentRecord& r) { return TryGround(r); },
          [this](const groundcell::IntentRecord& r) { RefuseExpired(ctx_, verdicts_, STAGE_GROUNDING, r, WaitingFor(r)); }, core_.cell().budgets.Of(STAGE_GROUNDING)) {
  subs_.push_back(ctx.Subscribe(topics::kInstruction, [this](const groundcell::Instruction& in, const SampleInfo&) {
    RememberSession(in.id(), in.scene_ref().to_string());
  }));
  // an answer names its dialogue's scene too: a gate restarted since the instruction grounds it all the same
  subs_.push_back(ctx.Subscribe(topics::kAnswer, [this](const groundcell::ClarificationAnswer& a, const SampleInfo&) {
    if (!a.scene_ref().to_string().empty()) RememberSession(a.prov().root_id(), a.scene_ref().to_string());
  }));
  subs_.push_back(ctx.Subscribe(topics::kScene, [this](const groundcell::SceneSnapshot& s, const SampleInfo&) {
    if (scenes_.Add(s)) pending_.Retry();
  }));
  subs_.push_back(ctx.Subscribe(topics::kVerdict, [this](const groundcell::GateVerdict& v, const SampleInfo&) {
    if (v.outcome() == OUTCOME_CLARIFY) questions_.Count(v.prov().dialogue().to_string(), v.id());
  }));
  subs_.push_back(ctx.Subscribe(topics::kIntent, [this](const groundcell::IntentRecord& r, const SampleInfo&) {
    if (!ctx_.FirstSight(r.id(), r.prov().published_wall_ns())) return;
    pending_.Offer(r);
  }));
  ctx.log().info("cell {}, asset library {} ({} assets)", core_.cell().VersionString(), core_.assets().sha256,
                 core_.assets().assets.size());
}

void GroundingGate::Tick() { pending_.Retry(); }

bool GroundingGate::WaitForNewerObservation(const groundcell::IntentRecord& r, const groundcell::SceneSnapshot& s) {
  // A live camera keeps observing: the latest snapshot older on the wall clock than the cell
  // allows means a newer one is late (this gate was stopped and has not read it yet, or the
  // camera stalled). Wait for it while the intent has time left; then judge with what there is,
  // and the freshness gate refuses it as stale if the camera really is down.
  const auto limit = core_.cell().freshness_s.find(EVIDENCE_KIND_SCENE_SNAPSHOT);
  if (limit == core_.cell().freshness_s.end() || s.observed_wall_ns() <= 0) return false;
  const int64_t now = WallNowNs();
  if (static_cast<double>(now - s.observed_wall_ns()) / 1e9 <= limit->second) return false;
  const int64_t expires = r.prov().expires_wall_ns();
  if (expires <= 0) return false;
  // judge with a quarter of the stage's budget left: enough to publish before the expiry
  const int64_t margin = static_cast<int64_t>(core_.cell().budgets.Of(STAGE_GROUNDING) * 0.25e9);
  return now < expires - margin;
}

std::string GroundingGate::WaitingFor(const groundcell::IntentRecord& r) const {
  const auto sit = session_of_.find(r.prov().root_id());
  if (sit == session_of_.end()) {
    return "waited for its instruction record " + HexU64(r.prov().root_id()) + " (never received: no scene session)";
  }
  const SceneStore::Lookup found = scenes_.LatestArrived(sit->second, r.prov().use_time_s());
  if (!found.settled) return "waited for the snapshots that could matter: " + scenes_.Progress(sit->second);
  if (found.snapshot != nullptr) {
    return "waited for an observation newer than snapshot " + HexU64(found.snapshot->id()) + ", observed " +
           std::to_string((WallNowNs() - found.snapshot->observed_wall_ns()) / 1'000'000) + " ms ago";
  }
  return "its evidence was settled when it expired";
}

void GroundingGate::RememberSession(uint64_t root, const std::string& session) {
  const int64_t now = MonotonicNowNs();
  if (session_of_.emplace(root, session).second) session_order_.emplace_back(root, now);
  while (!session_order_.empty() &&
         (session_order_.size() > kMaxRemembered || now - session_order_.front().second > kRememberedNs)) {
    session_of_.erase(session_order_.front().first);
    session_order_.pop_front();
  }
  pending_.Retry();
}

bool GroundingGate::TryGround(const groundcell::IntentRecord& r) {
  if (const std::string gap = ctx_.lineage().CheckRecord(r, STAGE_GROUNDING, r.parent_id()); !gap.empty()) {
    security_.Write(MakeLineageViolation(ctx_.name(), STAGE_GROUNDING, r.id(), r.prov(), gap));
    ctx_.log().warn("security event lineage_violation: intent {} ({})", HexU64(r.id()), gap);
    GroundingDecision d;
    d.outcome = OUTCOME_REJECT;
    d.reason = REASON_NOT_AUTHORIZED;
    d.detail = "input refused: " + gap;
    PublishVerdict(r, d, 0);
    return true;
  }
  const uint64_t root = r.prov().root_id();
  const auto sit = session_of_.find(root);
  if (sit == session_of_.end()) return false;  // its instruction record may still be on the way
  const std::string session = sit->second;
  const double use_time = r.prov().use_time_s();
  const std::string dialogue = r.prov().dialogue().to_string();
  const uint32_t asked = std::max(questions_.Asked(dialogue), r.questions_asked());
  GroundingDecision d;
  if (session.empty()) {
    d.outcome = OUTCOME_REJECT;
    d.reason = REASON_STALE_OBSERVATION;
    d.detail = "the instruction names no scene: there is no observation to ground it in";
  } else {
    const SceneStore::Lookup found = scenes_.LatestArrived(session, use_time);
    if (!found.settled) return false;
    if (found.snapshot != nullptr && WaitForNewerObservation(r, *found.snapshot)) return false;
    d = spans::Timed("core", [&] { return core_.Ground({&r, found.snapshot, use_time, asked}); });
    ctx_.progress().Processed();
    if (Expired(r.prov(), WallNowNs())) {
      RefuseExpired(ctx_, verdicts_, STAGE_GROUNDING, r, "grounding finished after it");
      return true;
    }
    if (found.snapshot == nullptr && scenes_.Has(session)) {
      d.detail = "no observation of scene session '" + session + "' had arrived by the use time";
    }
    if (d.pass) {
      groundcell::GroundedTask t;
      t.parent_id(r.id());
      groundcell::VersionTuple v = r.prov().versions();
      v.asset_library(Bounded(core_.assets().sha256, 40));
      v.perception(found.snapshot->prov().versions().perception());
      v.scene(found.snapshot->prov().versions().scene());
      v.calibration_generation(found.snapshot->calibration_generation());
      t.prov(ChildProvenance(ctx_.name(), r.prov(), v, use_time, core_.cell().budgets.Of(STAGE_FRESHNESS), WallNowNs()));

      t.lineage(r.lineage());
      t.snapshot_id(found.snapshot->id());
      t.intent(r.intent());
      for (const auto& b : d.bindings) t.bindings().push_back(b);
      for (const auto& g : d.goals) t.goals().push_back(g);
      for (const auto& p : d.prohibitions) {
        if (t.prohibitions().size() < 8) t.prohibitions().push_back(p);
      }
      for (const auto& e : d.evidence) {
        if (t.evidence().size() >= 32) break;
        t.evidence().push_back(e);
        // observed on the wall clock when the snapshot it comes from was (its age is judged live too)
        if (e.source() == found.snapshot->id()) t.evidence().back().observed_wall_ns(found.snapshot->observed_wall_ns());
      }
      t.contract_sha256(r.contract_sha256());
      ctx_.lineage().Seal(t, STAGE_GROUNDING, r.id(), ctx_.name());
      grounded_.Write(t);
      return true;
    }
  }
  PublishVerdict(r, d, asked);
  return true;
}

void GroundingGate::PublishVerdict(const groundcell::IntentRecord& r, const GroundingDecision& d, uint32_t asked) {
  groundcell::GateVerdict v;
  v.parent_id(r.id());
  const std::string dialogue = r.prov().dialogue().to_string();
  groundcell::VersionTuple versions = r.prov().versions();
  versions.asset_library(Bounded(core_.assets().sha256, 40));
  v.prov(ChildProvenance(ctx_.name(), r.prov(), versions, r.prov().use_time_s(), 0, WallNowNs()));
  v.lineage(r.lineage());
  v.stage(STAGE_GROUNDING);
  v.outcome(d.outcome);
  v.reason(d.reason);
  for (size_t i = 0; i < d.candidates.size() && i < 16; ++i) v.candidates().push_back(d.candidates[i]);
  for (size_t i = 0; i < d.unsatisfied.size() && i < 8; ++i) v.unsatisfied().push_back(Bounded(d.unsatisfied[i], 128));
  v.question(Bounded(d.question, 512));
  v.detail(Bounded(d.detail, 512));
  v.id(DeriveRecordId(
      "verdict", r.id(),
      std::string(idl::ToString(d.outcome)) + "/" + std::string(idl::ToString(d.reason)) + "/" + d.detail));
  v.dialogue_state(MakeDialogueState(dialogue, d.outcome, d.question_kind, d.question_ref, asked, v.id()));
  // the reading the question is about, in the refs the question names: a restarted proposer resumes from it
  if (d.outcome == OUTCOME_CLARIFY) v.dialogue_state().reading(r.intent());
  if (d.outcome == OUTCOME_CLARIFY) questions_.Count(dialogue, v.id());
  verdicts_.Write(v);
}

}  // namespace groundcell::grounding
