#include "approval_gate_node.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

#include "approval_picture.hpp"
#include "approval_request.hpp"
#include "arm_model.hpp"
#include "evidence_recheck.hpp"
#include "gc_records_fast.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/deadlines.hpp"
#include "groundcell/files.hpp"
#include "groundcell/frames_manifest.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/signed_lineage.hpp"
#include "groundcell/service_cell.hpp"

namespace groundcell::approval {

namespace {

int64_t Ns(double s) { return static_cast<int64_t>(s * 1e9); }


/** The record ID that `stage` passed in `lineage`; 0 if none. */
uint64_t PassOf(const std::vector<groundcell::GatePass>& lineage, Stage stage) {
  for (const auto& g : lineage) {
    if (g.stage() == stage) return g.record();
  }
  return 0;
}

ApprovalOutcome OutcomeOf(Decided::Kind k) {
  switch (k) {
    case Decided::Kind::kSend: return APPROVAL_OUTCOME_SENT;
    case Decided::Kind::kDenied: return APPROVAL_OUTCOME_DENIED;
    case Decided::Kind::kNotAuthorized: return APPROVAL_OUTCOME_NOT_AUTHORIZED;
    case Decided::Kind::kStale: return APPROVAL_OUTCOME_STALE;
    case Decided::Kind::kLate: return APPROVAL_OUTCOME_LATE;
    case Decided::Kind::kAlreadyEnded: return APPROVAL_OUTCOME_ALREADY_ENDED;
    case Decided::Kind::kUnknownRequest: return APPROVAL_OUTCOME_UNKNOWN_REQUEST;
  }
  return APPROVAL_OUTCOME_NONE;
}

}  // namespace

ApprovalGate::ApprovalGate(ServiceContext& ctx)
    : ctx_(ctx),
      cell_(ServiceCell(ctx)),
      book_(std::set<std::string>(cell_.approvers.begin(), cell_.approvers.end()), cell_.approval_timeout_s),
      roots_(ServiceFrameRoots(ctx, cell_)),
      run_dir_(ctx.options().run_dir.empty() ? std::filesystem::temp_directory_path().string()
                                             : ctx.options().run_dir),
      requests_(ctx.AdvertiseAnswers(topics::kApprovalRequest)),
      sent_(ctx.AdvertiseAnswers(topics::kSent)),
      verdicts_(ctx.AdvertiseAnswers(topics::kVerdict)),
      security_(ctx.AdvertiseAnswers(topics::kSecurity)),
      audit_(ctx.Advertise(topics::kApprovalAudit)),
      pending_(
          ctx, [this](const groundcell::Projected& p) { return TryOpen(p); },
          [this](const groundcell::Projected& p) {
            RefuseExpired(ctx_, verdicts_, STAGE_APPROVAL, p, "waited for the records the request is composed from");
          },
          cell_.budgets.Of(STAGE_APPROVAL)) {
  subs_.push_back(ctx.Subscribe(topics::kInstruction, [this](const groundcell::Instruction& i, const SampleInfo&) {
    said_.Add(i.id(), i.text().to_string());
    pending_.Retry();
  }));
  subs_.push_back(ctx.Subscribe(topics::kAnswer, [this](const groundcell::ClarificationAnswer& a, const SampleInfo&) {
    said_.Add(a.id(), a.text().to_string());
    pending_.Retry();
  }));
  subs_.push_back(ctx.Subscribe(topics::kIntent, [this](const groundcell::IntentRecord& r, const SampleInfo&) {
    intents_.Add(r.id(), r);
  }));
  subs_.push_back(ctx.Subscribe(topics::kFresh, [this](const groundcell::GroundedTask& t, const SampleInfo&) {
    fresh_.Add(t.id(), t);
  }));
  subs_.push_back(ctx.Subscribe(topics::kPlayback, [this](const groundcell::PlaybackRequest& p, const SampleInfo&) {
    frames_files_.Add(p.id(), p.frames_file().to_string());
  }));
  subs_.push_back(ctx.Subscribe(topics::kScene, [this](const groundcell::SceneSnapshot& s, const SampleInfo&) {
    if (scenes_.Add(s)) pending_.Retry();
  }));
  subs_.push_back(ctx.Subscribe(topics::kProjected, [this](const groundcell::Projected& p, const SampleInfo&) {
    if (!ctx_.FirstSight(p.id(), p.prov().published_wall_ns())) return;
    pending_.Offer(p);
  }));
  subs_.push_back(ctx.Subscribe(topics::kApprovalDecision,
                                [this](const groundcell::ApprovalDecision& d, const SampleInfo&) {
                                  // a decision from before this run was for a request of an earlier run
                                  if (!ctx_.FirstSight(d.id(), d.prov().published_wall_ns())) return;
                                  OnDecision(d);
                                }));
  std::string approvers;
  for (const auto& a : cell_.approvers) approvers += (approvers.empty() ? "" : ", ") + a;
  ctx.log().info("cell {}: approval timeout {} s, approvers: {}", cell_.VersionString(), cell_.approval_timeout_s,
                 approvers.empty() ? "none (every decision is not_authorized)" : approvers);
}

void ApprovalGate::Tick() {
  pending_.Retry();
  const int64_t now = WallNowNs();
  for (const Request& r : book_.TakeExpired(now)) {
    const auto it = open_.find(r.id);
    if (it == open_.end()) continue;
    const std::string detail = "no decision within the approval timeout of " +
                               std::to_string(static_cast<int>(cell_.approval_timeout_s)) + " s: failed closed";
    PublishAudit(&it->second.request, nullptr, APPROVAL_OUTCOME_TIMEOUT, REASON_APPROVAL_TIMEOUT, detail, now);
    if (LeftToWatchdog(it->second.request.prov(), now)) {
      ctx_.log().warn("approval request {} timed out past its grace: left to the watchdog", HexU64(r.id));
    } else {
      PublishReject(it->second, REASON_APPROVAL_TIMEOUT, detail, now);
    }
    ended_.Add(it->first, it->second.request);
    open_.erase(it);
  }
  ctx_.progress().SetPending(open_.size(), 0);
}

void ApprovalGate::Refuse(const groundcell::Projected& p, const std::string& why) {
  security_.Write(MakeLineageViolation(ctx_.name(), STAGE_APPROVAL, p.id(), p.prov(), why));
  ctx_.log().warn("security event lineage_violation: projection {} ({})", HexU64(p.id()), why);
  groundcell::GateVerdict v;
  v.parent_id(p.id());
  v.prov(ChildProvenance(ctx_.name(), p.prov(), p.prov().versions(), p.prov().use_time_s(), 0, WallNowNs()));
  v.lineage(p.lineage());
  v.stage(STAGE_APPROVAL);
  v.outcome(OUTCOME_REJECT);
  v.reason(REASON_NOT_AUTHORIZED);
  v.detail(Bounded("input refused: " + why, 512));
  v.id(DeriveRecordId("verdict", p.id(), "reject/not_authorized/" + why));
  v.dialogue_state(MakeDialogueState(p.prov().dialogue().to_string(), OUTCOME_REJECT, QUESTION_KIND_NONE, "", 0, 0));
  verdicts_.Write(v);
}

bool ApprovalGate::TryOpen(const groundcell::Projected& p) {
  if (const std::string gap = ctx_.lineage().CheckRecord(p, STAGE_APPROVAL, p.parent_id()); !gap.empty()) {
    Refuse(p, gap);
    return true;
  }
  if (ProjectedContentHash(p) != p.content_sha256().to_string()) {
    Refuse(p, "the projection's content does not match its content hash");
    return true;
  }
  const std::vector<groundcell::GatePass> lineage(p.lineage().begin(), p.lineage().end());
  const groundcell::IntentRecord* intent = intents_.Find(PassOf(lineage, STAGE_SCHEMA));
  const groundcell::GroundedTask* fresh = fresh_.Find(PassOf(lineage, STAGE_FRESHNESS));
  const std::string* instruction = said_.Find(p.prov().root_id());
  const uint64_t turn = p.prov().turn_id();
  const std::string* answer = turn != 0 && turn != p.prov().root_id() ? said_.Find(turn) : nullptr;
  if (intent == nullptr || fresh == nullptr || instruction == nullptr) return false;  // still on the way
  if (turn != 0 && turn != p.prov().root_id() && answer == nullptr) return false;
  const groundcell::SceneSnapshot* snapshot = scenes_.ById(fresh->snapshot_id());
  if (snapshot == nullptr) return false;
  const int64_t now = WallNowNs();
  if (Expired(p.prov(), now)) {
    RefuseExpired(ctx_, verdicts_, STAGE_APPROVAL, p, "the request was composed after it");
    return true;
  }
  RequestInputs in;
  in.projected = &p;
  in.intent = intent;
  in.fresh = fresh;
  in.said.push_back(*instruction);
  if (answer != nullptr) in.said.push_back(*answer);
  in.timeout_s = cell_.approval_timeout_s;
  in.now_wall_ns = now;
  groundcell::ApprovalRequest r = ComposeRequest(in, cell_);
  const Request q = book_.Open(p.id(), turn, p.content_sha256().to_string(), now);
  r.id(q.id);
  r.expires_wall_ns(q.expires_wall_ns);
  r.lineage(p.lineage());
  // The person's window is a phase of the turn of its own: the request is the gate's to end by
  // its expiry (the timeout, plus the gate's budget to say so); past that, the watchdog ends it.
  groundcell::Provenance prov =
      ChildProvenance(ctx_.name(), p.prov(), p.prov().versions(), p.prov().use_time_s(), 0, now);
  prov.expires_wall_ns(q.expires_wall_ns + Ns(cell_.budgets.Of(STAGE_APPROVAL)));
  prov.deadline_wall_ns(prov.expires_wall_ns());
  r.prov(prov);
  AttachPicture(r, p, *snapshot);
  ctx_.progress().Processed();
  r.prov().published_wall_ns(WallNowNs());  // written now, after its picture (opened at `now`: the timeout's start)
  open_[r.id()] = Open{r, p, *fresh};
  requests_.Write(r);
  ctx_.log().info("approval request {} for projection {} ({}), open until the timeout of {} s", HexU64(r.id()),
                  HexU64(p.id()), p.content_sha256().to_string().substr(0, 12), cell_.approval_timeout_s);
  return true;
}

void ApprovalGate::AttachPicture(groundcell::ApprovalRequest& r, const groundcell::Projected& p,
                                 const groundcell::SceneSnapshot& snapshot) {
  PictureInputs in;
  in.snapshot = &snapshot;
  in.request = &r;
  in.camera = cell_.Camera(snapshot.camera().to_string());
  std::string note;
  if (const std::string* frames = frames_files_.Find(snapshot.playback_id()); frames == nullptr) {
    note = "the playback request of the observation did not reach the approval gate";
  } else if (const auto refused = roots_.Refusal(*frames)) {
    note = "the frames manifest is outside the frame roots: " + *refused;
  } else {
    try {
      const FramesManifest m = LoadFramesManifest(*frames);
      for (const ManifestFrame& f : m.frames) {
        if (f.index != snapshot.frame_index()) continue;
        if (f.rgb.empty()) break;
        if (const auto outside = roots_.Refusal(f.rgb)) {
          note = "the frame is outside the frame roots: " + *outside;
        } else {
          in.rgb_file = f.rgb;
        }
      }
    } catch (const std::exception& e) {
      note = std::string("the frames manifest could not be read: ") + e.what();
    }
  }
  try {
    // the TCP along the straight joint-space segments between waypoints, every 0.05 rad
    const geometry::ArmModel arm(cell_.arm, cell_.gripper);
    std::optional<geometry::Joints> last;
    for (const auto& w : p.path()) {
      geometry::Joints q;
      for (int i = 0; i < 6; ++i) q[i] = w.joints_rad()[i];
      const int steps = last ? std::max(1, static_cast<int>(std::ceil((q - *last).norm() / 0.05))) : 1;
      for (int k = 1; k <= steps; ++k) {
        const geometry::Joints at = last ? geometry::Joints(*last + (q - *last) * (static_cast<double>(k) / steps)) : q;
        in.tcp_path.push_back(arm.Tcp(at).translation());
      }
      last = q;
    }
  } catch (const std::exception& e) {
    note += std::string(note.empty() ? "" : "; ") + "no TCP path: " + e.what();
  }
  const Picture pic = DrawPicture(in);
  if (!pic.note.empty()) note += (note.empty() ? "" : "; ") + pic.note;
  if (!pic.png.empty()) {
    const std::string name = "approvals/" + HexU64(r.id()) + ".png";  // relative to the run directory
    const std::string file = run_dir_ + "/" + name;
    try {
      std::filesystem::create_directories(run_dir_ + "/approvals");
      WriteFileAtomic(file, pic.png);
      r.picture(Bounded(name, 256));
      r.picture_sha256(Sha256Hex(pic.png));
    } catch (const std::exception& e) {
      note += std::string(note.empty() ? "" : "; ") + "the picture could not be written: " + e.what();
    }
  }
  r.picture_note(Bounded(note, 128));
  if (!note.empty()) ctx_.log().warn("approval request {}: picture: {}", HexU64(r.id()), note);
}

const groundcell::SceneSnapshot* ApprovalGate::Newest(const groundcell::GroundedTask& task) const {
  const groundcell::SceneSnapshot* bound = scenes_.ById(task.snapshot_id());
  if (bound == nullptr) return nullptr;
  return scenes_.LatestArrived(bound->scene().to_string(), std::numeric_limits<double>::max()).snapshot;
}

std::string ApprovalGate::ConsoleRefusal(const groundcell::ApprovalDecision& d) const {
  if (!ctx_.lineage().secure()) return "";
  if (std::string bad = ctx_.lineage().CheckPublisher(d); !bad.empty()) return bad;
  // the web console authenticates each approver itself (tokens); a console-APPROVER identity is that approver's alone
  const std::string who = d.prov().publisher().to_string();
  if (who == "console-web" || who == "console-" + d.approver().to_string()) return "";
  return "identity " + who + " may not decide as '" + d.approver().to_string() + "'";
}

void ApprovalGate::OnDecision(const groundcell::ApprovalDecision& d) {
  const int64_t now = WallNowNs();
  DecisionIn in;
  in.id = d.id();
  in.request_id = d.parent_id();
  in.approver = d.approver().to_string();
  in.decision = d.decision();
  in.content_sha256 = d.content_sha256().to_string();
  in.console_refused = ConsoleRefusal(d);
  const auto it = open_.find(d.parent_id());
  std::string stale;
  if (it != open_.end() && d.decision() == DECISION_APPROVE) {
    const Open& o = it->second;
    stale = StaleAtDecision(o.fresh, scenes_.ById(o.fresh.snapshot_id()), Newest(o.fresh), cell_, now);
  }
  const Decided x = book_.Decide(in, stale, now);
  // the request's own record, open or ended: a decision's provenance is the console's word, and
  // is never what the audit or a security event is filed under
  const groundcell::ApprovalRequest* request = it != open_.end() ? &it->second.request : ended_.Find(d.parent_id());
  PublishAudit(request, &d, OutcomeOf(x.kind), x.reason, x.detail, now);
  if (x.security_event) PublishSecurity(d, request != nullptr ? request->prov() : groundcell::Provenance{}, x.detail);
  // the wall-clock age of the newest observation goes to the log, not the hashed records
  const groundcell::SceneSnapshot* newest = it != open_.end() ? Newest(it->second.fresh) : nullptr;
  const double age_s = newest != nullptr && newest->observed_wall_ns() > 0
                           ? static_cast<double>(now - newest->observed_wall_ns()) / 1e9
                           : -1;
  ctx_.log().info("decision {} by '{}' ({}) for request {}: {} (newest observation {:.3f} s old)", HexU64(d.id()),
                  in.approver, d.console().to_string(), HexU64(d.parent_id()), x.detail, age_s);
  if (!x.ends_turn || it == open_.end()) return;
  if (x.kind == Decided::Kind::kSend) {
    PublishSent(it->second, d, now);
  } else {
    PublishReject(it->second, x.reason, x.detail, now);
  }
  ended_.Add(it->first, it->second.request);
  open_.erase(it);
}

void ApprovalGate::PublishSent(const Open& o, const groundcell::ApprovalDecision& d, int64_t now) {
  groundcell::Sent s;
  s.parent_id(o.request.id());
  s.decision_id(d.id());
  s.request_id(o.request.id());
  s.projected_id(o.projected.id());
  s.skills(o.projected.skills());
  s.path(o.projected.path());
  s.approver(d.approver());
  s.content_sha256(o.projected.content_sha256());
  // approved work starts the execution phase of the turn: a deadline of its own from now
  groundcell::Provenance from = o.request.prov();
  from.deadline_wall_ns(now + Ns(cell_.budgets.end_to_end_s));
  s.prov(ChildProvenance(ctx_.name(), from, from.versions(), from.use_time_s(),
                         cell_.budgets.Of(STAGE_CONTROLLER), now));
  s.lineage(o.projected.lineage());
  ctx_.lineage().Seal(s, STAGE_APPROVAL, o.projected.id(), ctx_.name());
  sent_.Write(s);
}

void ApprovalGate::PublishReject(const Open& o, Reason reason, const std::string& detail, int64_t now) {
  groundcell::GateVerdict v;
  v.parent_id(o.request.id());
  v.prov(ChildProvenance(ctx_.name(), o.request.prov(), o.request.prov().versions(), o.request.prov().use_time_s(), 0,
                         now));
  v.lineage(o.projected.lineage());
  v.stage(STAGE_APPROVAL);
  v.outcome(OUTCOME_REJECT);
  v.reason(reason);
  v.detail(Bounded(detail, 512));
  v.id(DeriveRecordId("verdict", o.request.id(), "reject/" + std::string(idl::ToString(reason))));
  v.dialogue_state(
      MakeDialogueState(o.request.prov().dialogue().to_string(), OUTCOME_REJECT, QUESTION_KIND_NONE, "", 0, 0));
  verdicts_.Write(v);
}

void ApprovalGate::PublishAudit(const groundcell::ApprovalRequest* request, const groundcell::ApprovalDecision* d,
                                ApprovalOutcome outcome, Reason reason, const std::string& detail, int64_t now) {
  groundcell::ApprovalAudit a;
  // a decision for a request this gate never opened belongs to no dialogue: filed under none
  const groundcell::Provenance none;
  const groundcell::Provenance& from = request != nullptr ? request->prov() : none;
  a.prov(MakeProvenance(ctx_.name(), from.root_id(), from.dialogue().to_string(), from.versions(), from.use_time_s()));
  a.prov().turn_id(from.turn_id());
  a.prov().published_wall_ns(now);
  if (request != nullptr) {
    a.parent_id(request->id());
    a.request_id(request->id());
    a.request_sha256(request->content_sha256());
    a.open_ns(now - request->prov().published_wall_ns());
  }
  if (d != nullptr) {
    a.request_id(d->parent_id());
    a.decision_id(d->id());
    a.console(d->console());
    a.approver(d->approver());
    a.decision(d->decision());
    a.decision_sha256(d->content_sha256());
  }
  a.outcome(outcome);
  a.reason(reason);
  a.decided_wall_ns(now);
  a.detail(Bounded(detail, 256));
  a.id(DeriveRecordId("approval_audit", a.request_id(),
                      std::to_string(a.decision_id()) + "/" + std::string(idl::ToString(outcome))));
  audit_.Write(a);
}

void ApprovalGate::PublishSecurity(const groundcell::ApprovalDecision& d, const groundcell::Provenance& prov,
                                   const std::string& why) {
  groundcell::SecurityEvent e;
  e.parent_id(d.id());
  e.prov(MakeProvenance(ctx_.name(), prov.root_id(), prov.dialogue().to_string(), prov.versions(), prov.use_time_s()));
  e.kind(SECURITY_KIND_UNAUTHORIZED_DECISION);
  e.stage(STAGE_APPROVAL);
  e.speaker(Bounded(d.approver().to_string(), 32));
  e.matched(Bounded(why, 128));
  e.excerpt(Bounded("decision " + HexU64(d.id()) + " from console '" + d.console().to_string() + "' for request " +
                        HexU64(d.parent_id()) + ", content " + d.content_sha256().to_string(),
                    512));
  e.id(DeriveRecordId("security", d.id(), "decision/" + why));
  security_.Write(e);
  ctx_.log().warn("security event unauthorized_decision: {}", why);
}

}  // namespace groundcell::approval
