#include "schema_gate_node.hpp"

#include "gc_records_fast.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/service_cell.hpp"

namespace groundcell::schema {

namespace {

constexpr size_t kMaxRemembered = 20000;
constexpr int64_t kWaitForRecordNs = 1'000'000'000;

}  // namespace

SchemaGate::SchemaGate(ServiceContext& ctx)
    : ctx_(ctx),
      core_(ServiceCell(ctx), lexicon::LoadLexicon(ctx.Param("lexicon", lexicon::DefaultLexiconFile()))),
      intents_(ctx.Advertise(topics::kIntent)),
      verdicts_(ctx.Advertise(topics::kVerdict)),
      security_(ctx.Advertise(topics::kSecurity)) {
  versions_.lexicon(core_.lexicon().sha256.substr(0, 40));
  versions_.cell(Bounded(core_.cell().VersionString(), 40));
  subs_.push_back(ctx.Subscribe(topics::kInstruction, [this](const groundcell::Instruction& in, const SampleInfo&) {
    Remember(in.id(), {in.speaker().to_string(), in.text().to_string(), in.prov().dialogue().to_string(), in.id()});
  }));
  subs_.push_back(ctx.Subscribe(topics::kAnswer, [this](const groundcell::ClarificationAnswer& a, const SampleInfo&) {
    Remember(a.id(),
             {a.speaker().to_string(), a.text().to_string(), a.prov().dialogue().to_string(), a.prov().root_id()});
  }));
  subs_.push_back(ctx.Subscribe(topics::kVerdict, [this](const groundcell::GateVerdict& v, const SampleInfo&) {
    if (v.outcome() == OUTCOME_CLARIFY) questions_.Count(v.prov().dialogue().to_string(), v.id());
  }));
  subs_.push_back(ctx.Subscribe(topics::kCandidate, [this](const groundcell::ProposerCandidate& c, const SampleInfo&) {
    if (seen_.Insert(c.id())) OnCandidate(c, false);
  }));
  ctx.log().info("cell {} ({} speakers, default viewpoint {}), lexicon sha256 {}", core_.cell().VersionString(),
                 core_.cell().speakers.size(), idl::ToString(core_.cell().default_viewpoint), core_.lexicon().sha256);
}

void SchemaGate::Remember(uint64_t id, Said s) {
  if (said_.emplace(id, std::move(s)).second) said_order_.push_back(id);
  while (said_order_.size() > kMaxRemembered) {
    said_.erase(said_order_.front());
    said_order_.pop_front();
  }
  // a candidate that arrived before this record is judged now, not at the next tick
  for (auto it = waiting_.begin(); it != waiting_.end();) {
    if (it->first.parent_id() == id) {
      const groundcell::ProposerCandidate c = std::move(it->first);
      it = waiting_.erase(it);
      OnCandidate(c, true);
    } else {
      ++it;
    }
  }
}

void SchemaGate::Tick() {
  const int64_t now = MonotonicNowNs();
  auto waiting = std::move(waiting_);
  waiting_.clear();
  for (auto& [c, deadline] : waiting) {
    if (said_.count(c.parent_id()) != 0 || now >= deadline) {
      OnCandidate(c, true);
    } else {
      waiting_.emplace_back(std::move(c), deadline);
    }
  }
}

void SchemaGate::OnCandidate(const groundcell::ProposerCandidate& c, bool late) {
  auto it = said_.find(c.parent_id());
  if (it == said_.end() || it->second.root != c.prov().root_id() ||
      it->second.dialogue != c.prov().dialogue().to_string()) {
    if (it == said_.end() && !late) {
      waiting_.emplace_back(c, MonotonicNowNs() + kWaitForRecordNs);
      return;
    }
    SchemaDecision d;
    d.outcome = OUTCOME_REJECT;
    d.reason = REASON_SCHEMA_INVALID;
    d.detail = "candidate " + HexU64(c.id()) + " does not belong to a known instruction or answer";
    d.security = SECURITY_KIND_LINEAGE_VIOLATION;
    d.security_match = HexU64(c.parent_id());
    PublishVerdict(c, d, 0);
    return;
  }
  const Said& said = it->second;
  const std::string dialogue = said.dialogue;
  const uint32_t asked = questions_.Asked(dialogue);
  SchemaDecision d = core_.Evaluate({&c, said.speaker, said.text, asked});
  if (!d.pass) {
    PublishVerdict(c, d, asked);
    return;
  }
  groundcell::IntentRecord r;
  r.parent_id(c.id());
  groundcell::VersionTuple v = c.prov().versions();
  v.lexicon(versions_.lexicon());
  v.cell(versions_.cell());
  r.prov(MakeProvenance(ctx_.name(), c.prov().root_id(), dialogue, v, c.prov().use_time_s()));
  r.speaker(said.speaker);
  r.intent(d.intent);
  r.contract_sha256(d.contract_sha256);
  r.id(DeriveRecordId("intent", c.id(), d.contract_sha256));
  r.lineage().push_back(MakePass(STAGE_PROPOSER, c.id(), c.prov().publisher().to_string()));
  r.lineage().push_back(MakePass(STAGE_SCHEMA, r.id(), ctx_.name()));
  intents_.Write(r);
}

void SchemaGate::PublishVerdict(const groundcell::ProposerCandidate& c, const SchemaDecision& d, uint32_t asked) {
  groundcell::GateVerdict v;
  v.parent_id(c.id());
  const std::string dialogue = c.prov().dialogue().to_string();
  groundcell::VersionTuple versions = c.prov().versions();
  versions.lexicon(versions_.lexicon());
  versions.cell(versions_.cell());
  v.prov(MakeProvenance(ctx_.name(), c.prov().root_id(), dialogue, versions, c.prov().use_time_s()));
  v.lineage().push_back(MakePass(STAGE_PROPOSER, c.id(), c.prov().publisher().to_string()));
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
