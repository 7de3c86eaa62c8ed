#include "geometry_gate_node.hpp"

#include <charconv>

#include "gc_records_fast.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/deadlines.hpp"
#include "groundcell/gate_inbox.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/pose3.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/signed_lineage.hpp"
#include "groundcell/service_cell.hpp"
#include "groundcell/spans.hpp"

namespace groundcell::geometry {

namespace {

/** Projected.path's bound (idl/pipeline.idl). */
constexpr size_t kMaxPathWaypoints = 128;

/** --param projection_cache=N: how many decisions are kept, 0..100000; anything else is an error naming it. */
size_t CacheCapacity(const std::string& text) {
  size_t n = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (ec != std::errc() || end != text.data() + text.size() || n > 100000) {
    throw Error("--param projection_cache=" + text + ": not a count of decisions to keep (0 to 100000)");
  }
  return n;
}

}  // namespace

GeometryGate::GeometryGate(ServiceContext& ctx)
    : ctx_(ctx),
      core_(ServiceCell(ctx), LoadAssetLibrary(ctx.Param("assets", DefaultAssetDir())),
            skills::LoadSkillLibrary(ctx.Param("skills", skills::DefaultSkillDir()))),
      projected_(ctx.AdvertiseAnswers(topics::kProjected)),
      verdicts_(ctx.AdvertiseAnswers(topics::kVerdict)),
      security_(ctx.AdvertiseAnswers(topics::kSecurity)),
      pending_(
          ctx, [this](const groundcell::Proposal& p) { return TryProject(p); },
          [this](const groundcell::Proposal& p) { RefuseExpired(ctx_, verdicts_, STAGE_GEOMETRY, p, "waited for the scene snapshots up to its use time"); }, core_.cell().budgets.Of(STAGE_GEOMETRY)),
      cache_(CacheCapacity(ctx.Param("projection_cache", "256"))) {
  subs_.push_back(ctx.Subscribe(topics::kScene, [this](const groundcell::SceneSnapshot& s, const SampleInfo&) {
    if (scenes_.Add(s)) pending_.Retry();
  }));
  subs_.push_back(ctx.Subscribe(topics::kProposal, [this](const groundcell::Proposal& p, const SampleInfo&) {
    if (!ctx_.FirstSight(p.id(), p.prov().published_wall_ns())) return;
    pending_.Offer(p);
  }));
  ctx.log().info("cell {}: arm {}, {} contact approvals", core_.cell().VersionString(), core_.cell().arm.model,
                 core_.cell().contact_skills.size());
}

void GeometryGate::Tick() { pending_.Retry(); }

void GeometryGate::Refuse(const groundcell::Proposal& p, const std::string& why) {
  security_.Write(MakeLineageViolation(ctx_.name(), STAGE_GEOMETRY, p.id(), p.prov(), why));
  ctx_.log().warn("security event lineage_violation: proposal {} ({})", HexU64(p.id()), why);
  PublishVerdict(p, REASON_NOT_AUTHORIZED, "input refused: " + why, std::nullopt, "");
}

bool GeometryGate::TryProject(const groundcell::Proposal& p) {
  if (const std::string gap = ctx_.lineage().CheckRecord(p, STAGE_GEOMETRY, p.parent_id()); !gap.empty()) {
    Refuse(p, gap);
    return true;
  }
  if (ProposalContentHash(p) != p.content_sha256().to_string()) {
    Refuse(p, "the proposal's content does not match its content hash");
    return true;
  }
  const double use_time = p.prov().use_time_s();
  const groundcell::SceneSnapshot* bound = nullptr;
  for (const auto& e : p.evidence()) {
    if (e.kind() == EVIDENCE_KIND_SCENE_SNAPSHOT && bound == nullptr) bound = scenes_.ById(e.source());
  }
  if (bound == nullptr) return false;  // the snapshot may still be on the way
  const groundcell::SceneSnapshot* scene = bound;
  if (bound != nullptr) {
    const SceneStore::Lookup latest = scenes_.LatestArrived(bound->scene().to_string(), use_time);
    if (!latest.settled) return false;
    if (latest.snapshot != nullptr) scene = latest.snapshot;
  }
  if (scene == nullptr) {
    PublishVerdict(p, REASON_STALE_OBSERVATION, "the scene snapshot of the proposal never reached the geometry gate",
                   std::nullopt, "");
    return true;
  }
  // the same request on the same observation was projected already: that projection, not a new plan
  const int64_t looked_up = MonotonicNowNs();
  const std::string key = cache_.capacity() > 0 ? spans::Timed("projection cache key", [&] {
    return ProjectionCache::Key(p, *scene);
  }) : std::string();
  std::optional<GeometryDecision> kept = key.empty() ? std::nullopt : cache_.Find(key);
  GeometryDecision d;
  if (kept) {
    d = std::move(*kept);
    d.planning_time_s = static_cast<double>(MonotonicNowNs() - looked_up) / 1e9;
  } else {
    d = spans::Timed("core", [&] { return core_.Evaluate(p, *scene); });
    if (!key.empty()) cache_.Keep(key, d);
  }
  ctx_.progress().Processed();
  if (Expired(p.prov(), WallNowNs())) {
    RefuseExpired(ctx_, verdicts_, STAGE_GEOMETRY, p, "the projection finished after it");
    return true;
  }
  if (!d.pass) {
    PublishVerdict(p, d.reason, d.detail, d.failing_pose, d.collision_pair);
    return true;
  }
  // never a projection on evidence past its wall-clock limit: fresh at the freshness gate, it
  // aged while the proposal waited in the mesh
  const std::vector<groundcell::EvidenceLink> evidence(p.evidence().begin(), p.evidence().end());
  if (const std::string aged = EvidencePastWallLimit(evidence, core_.cell(), WallNowNs()); !aged.empty()) {
    ctx_.log().warn("deadline_missed: proposal {}: {}", HexU64(p.id()), aged);
    PublishVerdict(p, REASON_DEADLINE_MISSED, aged + "; it aged while the proposal waited in the mesh, nothing is projected",
                   std::nullopt, "");
    return true;
  }
  groundcell::Projected r;
  r.parent_id(p.id());
  r.skills(p.skills());
  for (const StepSolution& s : d.solutions) {
    groundcell::JointSolution j;
    j.step(s.step);
    j.skill(Bounded(s.skill, 32));
    for (int i = 0; i < 6; ++i) j.joints_rad()[i] = s.q[i];
    j.solutions_found(s.solutions_found);
    if (r.solutions().size() < 8) r.solutions().push_back(j);
  }
  if (d.path.size() > kMaxPathWaypoints) {
    PublishVerdict(p, REASON_UNREACHABLE,
                   "the planned path has " + std::to_string(d.path.size()) + " waypoints, more than the " +
                       std::to_string(kMaxPathWaypoints) + " a projection can carry to the controller",
                   std::nullopt, "");
    return true;
  }
  for (const Waypoint& w : d.path) {
    groundcell::JointWaypoint j;
    j.step(w.step);
    for (int i = 0; i < 6; ++i) j.joints_rad()[i] = w.q[i];
    r.path().push_back(j);
  }
  if (d.precontact) r.precontact_pose(ToPose3(*d.precontact));
  r.axis_alignment_error_deg(d.axis_error_deg);
  r.path_length_rad(d.path_length_rad);
  r.min_clearance_m(d.min_clearance_m);
  r.proposal_sha256(p.content_sha256());
  r.content_sha256(ProjectedContentHash(r));
  r.planning_time_ns(static_cast<int64_t>(d.planning_time_s * 1e9));
  r.prov(ChildProvenance(ctx_.name(), p.prov(), p.prov().versions(), use_time, core_.cell().budgets.Of(STAGE_APPROVAL),
                         WallNowNs()));
  r.lineage(p.lineage());
  ctx_.lineage().Seal(r, STAGE_GEOMETRY, p.id(), ctx_.name());
  projected_.Write(r);
  return true;
}

void GeometryGate::PublishVerdict(const groundcell::Proposal& p, Reason reason, const std::string& detail,
                                  const std::optional<Eigen::Isometry3d>& pose, const std::string& pair) {
  const std::string dialogue = p.prov().dialogue().to_string();
  groundcell::GateVerdict v;
  v.parent_id(p.id());
  v.prov(ChildProvenance(ctx_.name(), p.prov(), p.prov().versions(), p.prov().use_time_s(), 0, WallNowNs()));
  v.lineage(p.lineage());
  v.stage(STAGE_GEOMETRY);
  v.outcome(OUTCOME_REJECT);
  v.reason(reason);
  v.detail(Bounded(detail, 512));
  if (pose) v.failing_pose(ToPose3(*pose));
  v.collision_pair(Bounded(pair, 128));
  v.id(DeriveRecordId("verdict", p.id(), "reject/" + std::string(idl::ToString(reason)) + "/" + detail));
  v.dialogue_state(MakeDialogueState(dialogue, OUTCOME_REJECT, QUESTION_KIND_NONE, "", 0, 0));
  verdicts_.Write(v);
}

}  // namespace groundcell::geometry
