#include "pipeline_client.hpp"

#include <chrono>
#include <set>
#include <thread>

#include "gc_records_fast.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/heartbeats.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/qos.hpp"

namespace groundcell::cli {

namespace {

struct Watched {
  const TopicSpec* topic;
  Stage stage;  // STAGE_NONE: take it from the record (verdicts)
};

const std::vector<Watched>& WatchedTopics() {
  using namespace topics;
  static const std::vector<Watched> w{{&kCandidateSpec, STAGE_PROPOSER},    {&kIntentSpec, STAGE_SCHEMA},
                                      {&kGroundedSpec, STAGE_GROUNDING},    {&kFreshSpec, STAGE_FRESHNESS},
                                      {&kProposalSpec, STAGE_PRECONDITION}, {&kProjectedSpec, STAGE_GEOMETRY},
                                      {&kApprovalRequestSpec, STAGE_APPROVAL}, {&kApprovalAuditSpec, STAGE_APPROVAL},
                                      {&kSentSpec, STAGE_APPROVAL},         {&kExecutedSpec, STAGE_CONTROLLER},
                                      {&kEvaluationSpec, STAGE_EVALUATOR},  {&kVerdictSpec, STAGE_NONE}};
  return w;
}

/**
 * Whether `o`, a record of stage `terminal`, ends a turn that passes it: the approval stage's
 * Sent (not its request or audit records), the controller's final execution record.
 */
bool EndsTurn(const Observed& o, Stage terminal) {
  if (terminal == STAGE_APPROVAL) return o.topic == topics::kSentSpec.name;
  if (terminal == STAGE_CONTROLLER) {
    const std::string state = o.record.value("state", "");
    return state == "executed" || state == "failed" || state == "refused";
  }
  return true;
}

}  // namespace

PipelineClient::PipelineClient(int domain, const std::string& qos_file, Stage terminal_stage, DdsIdentity security)
    : terminal_stage_(terminal_stage),
      said_by_(security.pki_dir.empty() ? LineageAuthority() : LineageAuthority(security.pki_dir, security.name)),
      entry_window_([&] {
        const QosProfile* w = QosLibrary::LoadFastDdsXml(qos_file).Writer(std::string(topics::kInstruction.spec->profile));
        return w != nullptr ? w->max_samples_per_instance : -1;
      }()),
      bus_(std::make_unique<FastDdsBus>(
          FastDdsBusOptions{domain, qos_file, "groundcell.participant", "cli", nullptr, /*observer=*/true, nullptr,
                            std::move(security)})) {
  instructions_ = bus_->Advertise(topics::kInstruction);
  answers_ = bus_->Advertise(topics::kAnswer);
  playback_ = bus_->Advertise(topics::kPlayback);
  scene_sub_ = bus_->Subscribe(topics::kScene, [this](const groundcell::SceneSnapshot& s, const SampleInfo&) {
    std::lock_guard<std::mutex> lock(mu_);
    scenes_[s.playback_id()].emplace(s.frame_index(), s);
    cv_.notify_all();
  });
  for (const Watched& w : WatchedTopics()) {
    const idl::RecordTypeInfo* type = idl::FindRecordType(w.topic->type);
    RawHandlers h;
    h.on_data = [this, w, type](const void* s, const SampleInfo&) {
      OnRecord(std::string(w.topic->name), w.stage, *type, s);
    };
    subs_.push_back(bus_->CreateReader(*w.topic, *type, std::move(h)));
  }
}

PipelineClient::~PipelineClient() {
  // endpoints first: they belong to the bus's participant
  subs_.clear();
  {
    std::lock_guard<std::mutex> lock(heartbeat_mu_);
    heartbeat_subs_.clear();
  }
  scene_sub_ = {};
  instructions_ = {};
  answers_ = {};
  playback_ = {};
  bus_.reset();
}

bool PipelineClient::WaitReady(double timeout_s, const std::vector<std::string>& deployed) {
  // who reads gc/instruction and gc/answer (docs/architecture.md, the topics table)
  static const std::set<std::string> kReaders{"language_proposer", "schema_gate", "grounding_gate", "watchdog",
                                              "ledger", "approval_gate"};
  int readers = 0;
  for (const std::string& s : deployed) readers += static_cast<int>(kReaders.count(s));
  readers = std::max(readers, 1);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    std::string missing;
    auto lacks = [&](const std::string& what) { missing += (missing.empty() ? "" : "; ") + what; };
    if (instructions_.MatchedReaders() < readers) {
      lacks("gc/instruction: " + std::to_string(instructions_.MatchedReaders()) + " of " + std::to_string(readers) + " readers");
    }
    if (answers_.MatchedReaders() < readers) {
      lacks("gc/answer: " + std::to_string(answers_.MatchedReaders()) + " of " + std::to_string(readers) + " readers");
    }
    // the proposer's and the schema gate's outputs must reach us before we publish
    for (size_t i = 0; i < subs_.size(); ++i) {
      const Stage s = WatchedTopics()[i].stage;
      if ((s == STAGE_NONE || (s != STAGE_EVALUATOR && s <= terminal_stage_)) && subs_[i]->MatchedWriters() == 0) {
        lacks(std::string(WatchedTopics()[i].topic->name) + ": no writer");
      }
    }
    unmatched_ = missing;
    if (missing.empty()) return true;
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

bool PipelineClient::WaitForPerception(double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (playback_.MatchedReaders() > 0 && scene_sub_->MatchedWriters() > 0) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

std::string PipelineClient::Unsigned(const std::string& topic, const void* sample) const {
  // what it would report as an outcome must be what the gate that owns it signed (docs/security.md)
  if (topic == topics::kVerdictSpec.name) return said_by_.CheckVerdict(*static_cast<const groundcell::GateVerdict*>(sample));
  if (topic == topics::kProjectedSpec.name) {
    const auto& p = *static_cast<const groundcell::Projected*>(sample);
    return said_by_.CheckRecord(p, STAGE_APPROVAL, LineageParentOf(p));
  }
  if (topic == topics::kSentSpec.name) {
    const auto& s = *static_cast<const groundcell::Sent*>(sample);
    return said_by_.CheckRecord(s, STAGE_CONTROLLER, LineageParentOf(s));
  }
  return "";
}

Observed ObserveRecord(const std::string& topic, Stage stage, const idl::RecordTypeInfo& type, const void* sample,
                       int64_t received_wall_ns) {
  Observed o;
  o.topic = topic;
  o.record = type.to_json(sample, false);
  o.hash = CanonicalRecordHash(type, sample);
  o.received_wall_ns = received_wall_ns;
  o.id = o.record.value("id", uint64_t{0});
  o.parent_id = o.record.value("parent_id", uint64_t{0});
  o.published_wall_ns = o.record.at("prov").at("published_wall_ns").get<int64_t>();
  o.stage = stage;
  if (stage == STAGE_NONE) {
    Stage s{};
    idl::FromString(o.record.at("stage").get<std::string>(), s);
    o.stage = s;
  }
  return o;
}

std::optional<Stage> WatchedStage(std::string_view topic) {
  for (const Watched& w : WatchedTopics()) {
    if (w.topic->name == topic) return w.stage;
  }
  return std::nullopt;
}

std::string CaseReplayHash(const std::vector<Observed>& records, Stage terminal) {
  std::vector<std::pair<std::string, std::string>> hashed;
  for (const Observed& rec : records) {
    if (rec.stage <= terminal || rec.stage == STAGE_WATCHDOG) hashed.emplace_back(rec.topic, rec.hash);
  }
  std::sort(hashed.begin(), hashed.end());
  ReplayHasher h;
  for (const auto& [topic, hash] : hashed) h.Add(topic, hash);
  return h.Hex();
}

std::vector<Observed> PipelineClient::JudgedRecords(uint64_t root, const std::set<uint64_t>& said, Stage terminal) {
  std::vector<Observed> kept;
  for (int tries = 0; tries < 200; ++tries) {
    kept.clear();
    for (const Observed& rec : RecordsOf(root)) {
      if (rec.stage <= terminal || rec.stage == STAGE_WATCHDOG) kept.push_back(rec);
    }
    std::set<uint64_t> ids = said;
    for (const Observed& rec : kept) ids.insert(rec.id);
    if (std::all_of(kept.begin(), kept.end(), [&](const Observed& rec) { return ids.count(rec.parent_id) != 0; })) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return kept;
}

void PipelineClient::OnRecord(const std::string& topic, Stage stage, const idl::RecordTypeInfo& type,
                              const void* sample) {
  if (const std::string bad = Unsigned(topic, sample); !bad.empty()) {
    std::lock_guard<std::mutex> lock(mu_);
    ++dropped_;
    return;
  }
  Observed o = ObserveRecord(topic, stage, type, sample, WallNowNs());
  const uint64_t root = o.record.at("prov").at("root_id").get<uint64_t>();
  std::lock_guard<std::mutex> lock(mu_);
  auto& list = by_root_[root];
  for (const Observed& e : list) {
    if (e.topic == o.topic && e.id == o.id) return;  // a transient-local repeat
  }
  list.push_back(std::move(o));
  cv_.notify_all();
}

uint64_t PipelineClient::SendInstruction(const std::string& dialogue, const std::string& speaker,
                                         const std::string& text, double said_at_s, const std::string& scene_ref) {
  groundcell::Instruction in = MakeInstruction("cli", dialogue, speaker, text, said_at_s, scene_ref);
  said_by_.SignAsPublisher(in);  // the speaker is bound to the identity that says it (docs/security.md)
  {
    std::lock_guard<std::mutex> lock(mu_);
    sent_at_[in.id()] = in.prov().published_wall_ns();
  }
  if (!instructions_.Write(in)) {
    std::lock_guard<std::mutex> lock(mu_);
    refused_.insert(in.id());
  }
  return in.id();
}

uint64_t PipelineClient::SendAnswer(const std::string& dialogue, uint64_t root, uint32_t turn,
                                    const std::string& speaker, const std::string& text, double said_at_s,
                                    const std::string& scene_ref, uint64_t question) {
  groundcell::ClarificationAnswer a;
  a.scene_ref(Bounded(scene_ref, 256));
  a.turn(turn);
  a.speaker(Bounded(speaker, 32));
  a.text_bytes(static_cast<uint32_t>(text.size()));
  a.text(Bounded(text, 1024));
  a.said_at_s(said_at_s);
  a.parent_id(question);
  {
    std::lock_guard<std::mutex> lock(mu_);
    for (const Observed& o : by_root_[root]) {
      if (o.topic == "gc/verdict" && o.record.at("outcome") == "clarify") a.parent_id(o.id);
    }
  }
  a.id(DeriveRecordId("answer", root, dialogue + "\n" + std::to_string(turn) + "\n" + text));
  a.prov(MakeProvenance("cli", root, dialogue, {}, said_at_s));
  a.prov().turn_id(a.id());
  said_by_.SignAsPublisher(a);
  {
    std::lock_guard<std::mutex> lock(mu_);
    sent_at_[a.id()] = a.prov().published_wall_ns();
  }
  if (!answers_.Write(a)) {
    std::lock_guard<std::mutex> lock(mu_);
    refused_.insert(a.id());
  }
  return a.id();
}

uint64_t PipelineClient::Play(const std::string& session, const std::string& recording, const std::string& frames_file,
                              double age_s, double delay_s, uint32_t take) {
  groundcell::PlaybackRequest p;
  p.session(Bounded(session, 64));
  p.frames_file(Bounded(frames_file, 256));
  p.age_s(age_s);
  p.delay_s(delay_s);
  p.id(DeriveRecordId("playback", 0,
                      session + "\n" + recording + "\n" + std::to_string(age_s) + "\n" + std::to_string(delay_s) +
                          (take > 1 ? "\ntake " + std::to_string(take) : "")));
  p.prov(MakeProvenance("cli", p.id(), session, {}, 0.0));
  playback_.Write(p);
  return p.id();
}

std::vector<groundcell::SceneSnapshot> PipelineClient::AwaitScene(uint64_t playback, double timeout_s) {
  std::unique_lock<std::mutex> lock(mu_);
  auto complete = [&] {
    const auto it = scenes_.find(playback);
    if (it == scenes_.end() || it->second.empty()) return false;
    return it->second.size() >= it->second.begin()->second.frame_count();
  };
  if (!cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), complete)) return {};
  std::vector<groundcell::SceneSnapshot> out;
  for (const auto& [index, s] : scenes_.at(playback)) out.push_back(s);
  return out;
}

TurnResult PipelineClient::Await(uint64_t root, uint64_t said, double timeout_s, Stage terminal_stage) {
  const Stage terminal = terminal_stage == STAGE_NONE ? terminal_stage_ : terminal_stage;
  TurnResult r;
  std::unique_lock<std::mutex> lock(mu_);
  if (refused_.count(said) != 0) {
    r.complete = true;
    r.outcome = "reject";
    r.reason = "overloaded";
    r.said = said;
    r.sent_wall_ns = sent_at_[said];
    r.refused = "the mesh did not take it: DDS refused the write, because the readers of gc/instruction had not "
                "acknowledged the last " + std::to_string(entry_window_) +
                " records (a service on the path is stalled, or the mesh is overloaded)";
    return r;
  }
  auto done = [&] {
    std::set<uint64_t> chain{said};
    r = TurnResult{};
    bool grew = true;
    // records of this turn: everything descending from the record said
    while (grew) {
      grew = false;
      for (const Observed& o : by_root_[root]) {
        if (chain.count(o.parent_id) != 0 && chain.insert(o.id).second) grew = true;
      }
    }
    for (const Observed& o : by_root_[root]) {
      if (chain.count(o.parent_id) == 0) continue;
      // a turn judged up to an earlier stage ignores what later gates made of it
      if (o.stage > terminal && o.stage != STAGE_WATCHDOG && terminal < terminal_stage_) continue;
      r.records.push_back(o);
      if (o.stage > r.furthest && o.topic != "gc/verdict") r.furthest = o.stage;
      if (o.topic == "gc/verdict") {
        r.terminal = o;
        r.outcome = o.record.at("outcome").get<std::string>();
        r.reason = o.record.at("reason").get<std::string>();
        r.furthest = std::max(r.furthest, o.stage);
      } else if (!r.terminal && o.stage == terminal && EndsTurn(o, terminal)) {
        r.terminal = o;
        r.outcome = o.stage >= STAGE_PRECONDITION ? "proposal" : "passed";
        r.reason = "none";
      }
    }
    r.complete = r.terminal.has_value();
    r.said = said;
    r.sent_wall_ns = sent_at_[said];
    return r.complete;
  };
  cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), done);
  done();
  return r;
}

std::vector<Observed> PipelineClient::RecordsOf(uint64_t root) {
  std::lock_guard<std::mutex> lock(mu_);
  return by_root_[root];
}

std::optional<int64_t> PipelineClient::AwaitHeartbeat(const std::string& service, int64_t since_wall_ns,
                                                      double timeout_s, uint32_t not_pid) {
  {
    // heard only in the service's own partition (groundcell/heartbeats.hpp), from the first wait on
    std::lock_guard<std::mutex> hb_lock(heartbeat_mu_);
    if (heartbeat_subs_.count(service) == 0) {
      HeartbeatHandlers h;
      h.on_beat = [this](const groundcell::Heartbeat& hb, const SampleInfo&) {
        if (hb.health() != HEALTH_STATE_RUNNING) return;
        std::lock_guard<std::mutex> lock(mu_);
        std::vector<Beat>& b = beats_[hb.service().to_string()];
        b.push_back({hb.pid(), WallNowNs()});
        if (b.size() > 64) b.erase(b.begin(), b.begin() + 32);
        cv_.notify_all();
      };
      heartbeat_subs_[service] = std::move(SubscribeHeartbeats(*bus_, {service}, std::move(h)).front());
    }
  }
  std::unique_lock<std::mutex> lock(mu_);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    for (const Beat& b : beats_[service]) {
      if (b.received_wall_ns > since_wall_ns && (not_pid == 0 || b.pid != not_pid)) return b.received_wall_ns;
    }
    if (cv_.wait_until(lock, end) == std::cv_status::timeout) return std::nullopt;
  }
}

}  // namespace groundcell::cli
