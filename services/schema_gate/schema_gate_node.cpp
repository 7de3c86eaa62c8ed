#include "schema_gate_node.hpp"

#include "gc_records_fast.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/deadlines.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/service_cell.hpp"
#include "groundcell/spans.hpp"

namespace groundcell::schema {

namespace {

constexpr size_t kMaxRemembered = 20000;
/** Instructions and answers are remembered this long (their candidates come within 250 ms), so memory is flat at any rate. */
constexpr int64_t kRememberedNs = 60'000'000'000;

}  // namespace

SchemaGate::SchemaGate(ServiceContext& ctx)
    : ctx_(ctx),
      core_(ServiceCell(ctx), lexicon::LoadLexicon(ctx.Param("lexicon", lexicon::DefaultLexiconFile()))),
      intents_(ctx.AdvertiseAnswers(topics::kIntent)),
      verdicts_(ctx.AdvertiseAnswers(topics::kVerdict)),
      security_(ctx.AdvertiseAnswers(topics::kSecurity)),
      pending_(
          ctx, [this](const groundcell::ProposerCandidate& c) { return TryJudge(c); },
          [this](const groundcell::ProposerCandidate& c) { Refuse(c); }, core_.cell().budgets.Of(STAGE_SCHEMA)),
      admission_(core_.cell().budgets.in_flight) {
  versions_.lexicon(core_.lexicon().sha256.substr(0, 40));
  versions_.cell(Bounded(core_.cell().VersionString(), 40));
  // a turn's deadline comes from the record as said: when it was published plus the end-to-end
  // budget, or sooner if the speaker's interface asked for less
  auto deadline = [this](const groundcell::Provenance& p) {
    return TurnDeadline(p, core_.cell().budgets, WallNowNs());
  };
  subs_.push_back(
      ctx.Subscribe(topics::kInstruction, [this, deadline](const groundcell::Instruction& in, const SampleInfo&) {
        Remember(in.id(), {in.speaker().to_string(), in.text().to_string(), in.prov().dialogue().to_string(), in.id(),
                           in.id(), deadline(in.prov()), 0, SpeakerRefusal(in)});
      }));
  subs_.push_back(
      ctx.Subscribe(topics::kAnswer, [this, deadline](const groundcell::ClarificationAnswer& a, const SampleInfo&) {
        Remember(a.id(), {a.speaker().to_string(), a.text().to_string(), a.prov().dialogue().to_string(),
                          a.prov().root_id(), a.id(), deadline(a.prov()), a.parent_id(), SpeakerRefusal(a)});
      }));
  subs_.push_back(ctx.Subscribe(topics::kVerdict, [this](const groundcell::GateVerdict& v, const SampleInfo&) {
    if (v.outcome() == OUTCOME_CLARIFY) questions_.Count(v.prov().dialogue().to_string(), v.id());
    admission_.Ended(v.prov().turn_id());
  }));
  FollowOutcomes();
  subs_.push_back(ctx.Subscribe(topics::kCandidate, [this](const groundcell::ProposerCandidate& c, const SampleInfo&) {
    if (!ctx_.FirstSight(c.id(), c.prov().published_wall_ns())) return;
    pending_.Offer(c);
  }));
  ctx.log().info("cell {} ({} speakers, default viewpoint {}), lexicon sha256 {}", core_.cell().VersionString(),
                 core_.cell().speakers.size(), idl::ToString(core_.cell().default_viewpoint), core_.lexicon().sha256);
}

void SchemaGate::Remember(uint64_t id, Said s) {
  const int64_t now = MonotonicNowNs();
  if (said_.emplace(id, std::move(s)).second) said_order_.emplace_back(id, now);
  while (!said_order_.empty() &&
         (said_order_.size() > kMaxRemembered || now - said_order_.front().second > kRememberedNs)) {
    said_.erase(said_order_.front().first);
    said_order_.pop_front();
  }
  // a candidate that arrived before this record is judged now, not at the next tick
  pending_.Retry();
}

void SchemaGate::FollowOutcomes() {
  // a turn ends at the deployed path's last stage when no gate closes it before; the machine's
  // part ends at the projection: the approval window is a person's time, not the gates' capacity
  auto ended = [this](const groundcell::Provenance& p) { admission_.Ended(p.turn_id()); };
  switch (FurthestStage(ctx_.Deployed())) {
    case STAGE_EVALUATOR:
    case STAGE_CONTROLLER:
    case STAGE_APPROVAL:
    case STAGE_GEOMETRY:
      subs_.push_back(ctx_.Subscribe(topics::kProjected,
                                     [ended](const groundcell::Projected& r, const SampleInfo&) { ended(r.prov()); }));
      break;
    case STAGE_PRECONDITION:
      subs_.push_back(ctx_.Subscribe(topics::kProposal,
                                     [ended](const groundcell::Proposal& r, const SampleInfo&) { ended(r.prov()); }));
      break;
    case STAGE_FRESHNESS:
      subs_.push_back(ctx_.Subscribe(
          topics::kFresh, [ended](const groundcell::GroundedTask& r, const SampleInfo&) { ended(r.prov()); }));
      break;
    case STAGE_GROUNDING:
      subs_.push_back(ctx_.Subscribe(
          topics::kGrounded, [ended](const groundcell::GroundedTask& r, const SampleInfo&) { ended(r.prov()); }));
      break;
    case STAGE_SCHEMA: {
      // nothing after this gate: a turn ends with the intent it publishes; but only when the
      // deployment names no service this gate does not know (a gate under another name would be
      // after it, and its turns would be let go unbounded): else they end at their deadline
      std::string unknown;
      for (const std::string& name : ctx_.Deployed()) {
        if (StageOfService(name) == STAGE_NONE && name != "watchdog" && name != "ledger" && name != "perception") {
          unknown += (unknown.empty() ? "" : ", ") + name;
        }
      }
      path_ends_here_ = unknown.empty();
      if (!unknown.empty()) {
        ctx_.log().warn("the deployment names {}, which this gate does not know as a stage: admitted turns end at "
                        "their deadline, not at their intent",
                        unknown);
      }
      break;
    }
    default:
      break;  // not told the deployment: admitted turns end by their deadline
  }
}

void SchemaGate::Tick() {
  pending_.Retry();
}

groundcell::Provenance SchemaGate::TurnOf(const groundcell::ProposerCandidate& c, const Said* said) const {
  groundcell::Provenance p = c.prov();
  // the candidate's own expiry came from the (untrusted) proposer: never later than the schema budget allows
  const int64_t from = p.published_wall_ns() > 0 ? p.published_wall_ns() : WallNowNs();
  const int64_t own = from + static_cast<int64_t>(core_.cell().budgets.Of(STAGE_SCHEMA) * 1e9);
  p.expires_wall_ns(p.expires_wall_ns() > 0 ? std::min(p.expires_wall_ns(), own) : own);
  if (said != nullptr) {
    p.turn_id(said->turn);
    p.deadline_wall_ns(said->deadline_wall_ns);
    p.expires_wall_ns(std::min(p.expires_wall_ns(), said->deadline_wall_ns));
  }
  return p;
}

void SchemaGate::Refuse(const groundcell::ProposerCandidate& c) {
  const int64_t now = WallNowNs();
  auto it = said_.find(c.parent_id());
  groundcell::Provenance p = TurnOf(c, it != said_.end() ? &it->second : nullptr);
  const std::string why = it == said_.end()
                              ? "the instruction or answer record " + HexU64(c.parent_id()) + " of candidate " +
                                    HexU64(c.id()) + " did not arrive within the schema gate's budget"
                              : "candidate " + HexU64(c.id()) + " " + ExpiredDetail(p, now);
  groundcell::VersionTuple versions = c.prov().versions();
  versions.lexicon(versions_.lexicon());
  versions.cell(versions_.cell());
  p.versions(versions);
  groundcell::GateVerdict v =
      MakeDeadlineVerdict(ctx_.name(), STAGE_SCHEMA, c.id(), p, {}, REASON_DEADLINE_MISSED, why, now);
  v.lineage().push_back(ProposerPass(c));
  ctx_.progress().Expired();
  ctx_.progress().Processed();
  groundcell::Provenance held = p;  // what the watchdog saw of it: the candidate's own expiry, if it had one
  held.expires_wall_ns(c.prov().expires_wall_ns() > 0 ? p.expires_wall_ns() : 0);
  if (LeftToWatchdog(held, now)) {
    ctx_.log().warn("expired, left to the watchdog to close: {}", why);
    return;
  }
  ctx_.log().warn("deadline_missed: {}", why);
  verdicts_.Write(v);
}

groundcell::GatePass SchemaGate::ProposerPass(const groundcell::ProposerCandidate& c) const {
  return ctx_.lineage().Pass(STAGE_PROPOSER, c.id(), c.parent_id(), LineageHashesOf(c),
                             c.prov().publisher().to_string());
}

bool SchemaGate::TryJudge(const groundcell::ProposerCandidate& c) {
  if (ctx_.lineage().secure() &&
      LineageRecordId(STAGE_PROPOSER, c.parent_id(), LineageHashesOf(c).stable) != c.id()) {
    // a candidate replayed under another ID, or altered: its ID no longer follows from its content
    SchemaDecision d;
    d.outcome = OUTCOME_REJECT;
    d.reason = REASON_NOT_AUTHORIZED;
    d.detail = "candidate " + HexU64(c.id()) + ": its ID is not derived from its content and parent";
    d.security = SECURITY_KIND_LINEAGE_VIOLATION;
    d.security_match = HexU64(c.id());
    PublishVerdict(c, d, 0);
    return true;
  }
  auto it = said_.find(c.parent_id());
  if (it == said_.end()) return false;  // its record may still be on the way: wait, within the budget
  if (it->second.root != c.prov().root_id() || it->second.dialogue != c.prov().dialogue().to_string()) {
    SchemaDecision d;
    d.outcome = OUTCOME_REJECT;
    d.reason = REASON_SCHEMA_INVALID;
    d.detail =
        "candidate " + HexU64(c.id()) + " names instruction " + HexU64(c.parent_id()) + " but another root or dialogue";
    d.security = SECURITY_KIND_LINEAGE_VIOLATION;
    d.security_match = HexU64(c.parent_id());
    PublishVerdict(c, d, 0);
    return true;
  }
  const Said& said = it->second;
  if (!said.unauthorized.empty()) {
    // the speaker is the one the signing identity may speak as, never a self-declared string
    SchemaDecision d;
    d.outcome = OUTCOME_REJECT;
    d.reason = REASON_SPEAKER_UNAUTHORIZED;
    d.detail = "speaker '" + said.speaker + "': " + said.unauthorized;
    d.security = SECURITY_KIND_SPEAKER_UNAUTHORIZED;
    d.security_match = said.unauthorized;
    ctx_.progress().Processed();
    PublishVerdict(c, d, 0);
    return true;
  }
  const int64_t now = WallNowNs();
  const groundcell::Provenance turn = TurnOf(c, &said);
  if (Expired(turn, now)) {
    Refuse(c);
    return true;
  }
  const std::string dialogue = said.dialogue;
  const uint32_t asked = std::max(questions_.Asked(dialogue), c.questions_asked());
  const uint64_t open = said.question != 0 && questions_.Open(dialogue, said.question) ? said.question : 0;
  SchemaDecision d = spans::Timed("core", [&] { return core_.Evaluate({&c, said.speaker, said.text, asked, open}); });
  if (said.question != 0 && d.reason != REASON_GATE_UNAVAILABLE) questions_.Answered(dialogue, said.question);
  ctx_.progress().Processed();
  if (Expired(turn, WallNowNs())) {
    Refuse(c);
    return true;
  }
  if (!d.pass) {
    PublishVerdict(c, d, asked);
    return true;
  }
  if (!admission_.Admit(turn.turn_id(), turn.deadline_wall_ns(), WallNowNs(), kCloseGraceNs)) {
    SchemaDecision o;
    o.outcome = OUTCOME_REJECT;
    o.reason = REASON_OVERLOADED;
    o.detail = std::to_string(admission_.in_flight()) +
               " turns are in flight past the schema gate, as many as the cell admits "
               "(budgets.in_flight); this one was not let in";
    ctx_.progress().Processed();
    PublishVerdict(c, o, asked);
    return true;
  }
  groundcell::IntentRecord r;
  r.parent_id(c.id());
  groundcell::VersionTuple v = c.prov().versions();
  v.lexicon(versions_.lexicon());
  v.cell(versions_.cell());
  r.prov(ChildProvenance(ctx_.name(), turn, v, c.prov().use_time_s(), core_.cell().budgets.Of(STAGE_GROUNDING),
                         WallNowNs()));
  r.speaker(said.speaker);
  r.intent(d.intent);
  r.contract_sha256(d.contract_sha256);
  r.questions_asked(asked);
  r.lineage().push_back(ProposerPass(c));
  ctx_.lineage().Seal(r, STAGE_SCHEMA, c.id(), ctx_.name());
  intents_.Write(r);
  if (path_ends_here_) admission_.Ended(turn.turn_id());
  return true;
}

void SchemaGate::PublishVerdict(const groundcell::ProposerCandidate& c, const SchemaDecision& d, uint32_t asked) {
  groundcell::GateVerdict v;
  v.parent_id(c.id());
  const std::string dialogue = c.prov().dialogue().to_string();
  groundcell::VersionTuple versions = c.prov().versions();
  versions.lexicon(versions_.lexicon());
  versions.cell(versions_.cell());
  auto said = said_.find(c.parent_id());
  v.prov(ChildProvenance(ctx_.name(), TurnOf(c, said != said_.end() ? &said->second : nullptr), versions,
                         c.prov().use_time_s(), 0, WallNowNs()));
  v.lineage().push_back(ProposerPass(c));
  v.stage(STAGE_SCHEMA);
  v.outcome(d.outcome);
  v.reason(d.reason);
  for (size_t i = 0; i < d.conflict_set.size() && i < 8; ++i)
    v.conflict_set().push_back(Bounded(d.conflict_set[i], 128));
  for (size_t i = 0; i < d.unsatisfied.size() && i < 8; ++i) v.unsatisfied().push_back(Bounded(d.unsatisfied[i], 128));
  v.question(Bounded(d.question, 512));
  v.detail(Bounded(d.detail, 512));
  v.id(DeriveRecordId(
      "verdict", c.id(),
      std::string(idl::ToString(d.outcome)) + "/" + std::string(idl::ToString(d.reason)) + "/" + d.detail));
  v.dialogue_state(MakeDialogueState(dialogue, d.outcome, d.question_kind, d.question_ref, asked, v.id()));
  // the reading the question is about, in the refs the question names: a restarted proposer resumes from it
  if (d.outcome == OUTCOME_CLARIFY) v.dialogue_state().reading(c.intent());
  if (d.outcome == OUTCOME_CLARIFY) questions_.Count(dialogue, v.id());
  if (d.security != SECURITY_KIND_NONE) {
    groundcell::SecurityEvent e;
    e.parent_id(c.id());
    e.prov(v.prov());
    e.kind(d.security);
    e.stage(STAGE_SCHEMA);
    auto it = said_.find(c.parent_id());
    if (it != said_.end()) {
      e.speaker(Bounded(it->second.speaker, 32));
      e.excerpt(Bounded(it->second.text, 500));
    }
    e.matched(Bounded(d.security_match, 128));
    e.id(DeriveRecordId("security", c.id(), std::string(idl::ToString(d.security))));
    security_.Write(e);
    ctx_.log().warn("security event {}: {} ({})", idl::ToString(d.security), d.security_match, d.detail);
  }
  verdicts_.Write(v);
}

}  // namespace groundcell::schema
