// The evaluator process: a Cyclone DDS participant (C API, the idlc-generated types) on the
// mesh's domain, with the QoS of the same named profiles as the Fast DDS gates. It reads the
// records a turn's lineage is made of, judges every final execution record with EvaluatorCore
// and publishes an Evaluation (gc/evaluation). It beats on gc/heartbeat like every service, logs
// JSON lines to <log_dir>/evaluator.log, and stops on SIGTERM/SIGINT with a last `stopping` beat.
// Command line as every service's (docs/architecture.md): --name --domain --qos --run-dir
// --log-dir --cell --heartbeat-ms --param k=v.
#include <dds/dds.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "evaluator_core.hpp"
#include "gc_records_cyclone.hpp"
#include "groundcell/cyclone_qos.hpp"
#include "groundcell/dds_security.hpp"
#include "groundcell/files.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/topics.hpp"

namespace {

std::atomic<bool> g_stop{false};
void OnStop(int) { g_stop = true; }

int64_t WallNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

/** JSON-lines log, as every service writes one. */
class Log {
 public:
  Log(const std::string& file, std::string service) : out_(file, std::ios::app), service_(std::move(service)) {}
  void Write(const char* level, const std::string& msg) {
    const auto now = std::chrono::system_clock::now();
    const std::time_t t = std::chrono::system_clock::to_time_t(now);
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
    char ts[40];
    std::strftime(ts, sizeof ts, "%Y-%m-%dT%H:%M:%S", std::gmtime(&t));
    char full[48];
    std::snprintf(full, sizeof full, "%s.%03lldZ", ts, static_cast<long long>(ms));
    out_ << nlohmann::json{{"ts", full}, {"level", level}, {"service", service_}, {"msg", msg}}.dump() << "\n";
    out_.flush();
  }

 private:
  std::ofstream out_;
  std::string service_;
};

template <size_t N>
void Copy(char (&dst)[N], const std::string& src) {
  std::snprintf(dst, N, "%s", src.c_str());
}

struct Reader {
  std::string topic;
  const groundcell::cyc::CycloneTypeInfo* type = nullptr;
  dds_entity_t entity = 0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"groundcell evaluator (Cyclone DDS)"};
  std::string name = "evaluator", qos_file = groundcell::DefaultQosFile(), run_dir, log_dir, cell_file, pki_dir;
  int domain = 0;
  int heartbeat_ms = 100;
  std::vector<std::string> params;
  app.add_option("--name", name);
  app.add_option("--domain", domain);
  app.add_option("--qos", qos_file);
  app.add_option("--run-dir", run_dir);
  app.add_option("--log-dir", log_dir);
  app.add_option("--cell", cell_file);
  app.add_option("--heartbeat-ms", heartbeat_ms)->check(CLI::Range(10, 10000));
  app.add_option("--param", params);
  app.add_option("--pki", pki_dir, "DDS Security: the cell's PKI directory (identity: --name); none: plain DDS")
      ->check(CLI::ExistingDirectory);
  CLI11_PARSE(app, argc, argv);
  std::map<std::string, std::string> param;
  for (const std::string& p : params) {
    const auto eq = p.find('=');
    if (eq == std::string::npos) {
      std::fprintf(stderr, "gc-evaluator: --param %s: expected key=value\n", p.c_str());
      return 2;
    }
    param[p.substr(0, eq)] = p.substr(eq + 1);
  }
  if (log_dir.empty()) log_dir = (run_dir.empty() ? std::filesystem::temp_directory_path().string() : run_dir) + "/logs";
  std::filesystem::create_directories(log_dir);
  Log log(log_dir + "/" + name + ".log", name);

  std::unique_ptr<groundcell::evaluator::EvaluatorCore> core;
  groundcell::QosLibrary qos;
  try {
    const groundcell::CellConfig cell = groundcell::LoadCell(cell_file.empty() ? groundcell::DefaultCellFile() : cell_file);
    groundcell::AssetLibrary assets = groundcell::LoadAssetLibrary(
        param.count("assets") ? param.at("assets") : groundcell::DefaultAssetDir());
    const std::string skills = param.count("skills") ? param.at("skills") : groundcell::SourceRoot() + "/skills";
    core = std::make_unique<groundcell::evaluator::EvaluatorCore>(cell, std::move(assets),
                                                                  groundcell::evaluator::ReadAllowlist(skills));
    if (!pki_dir.empty()) core->RequireSignedLineage(groundcell::LineageAuthority(pki_dir, name));
    qos = groundcell::QosLibrary::LoadFastDdsXml(qos_file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gc-evaluator: %s\n", e.what());
    log.Write("error", e.what());
    return 2;
  }
  // the Cyclone domain configuration that goes with the Fast DDS profile file: qos/fastdds/
  // groundcell<suffix>.xml -> qos/cyclonedds<suffix>.xml (one host: loopback; _udpv4: several)
  std::string cyclone = param.count("cyclone_config") ? param.at("cyclone_config") : "";
  if (cyclone.empty()) {
    const std::filesystem::path fast(qos_file);
    std::string stem = fast.stem().string();
    const std::string suffix = stem.rfind("groundcell", 0) == 0 ? stem.substr(10) : "";
    cyclone = (fast.parent_path().parent_path() / ("cyclonedds" + suffix + ".xml")).string();
    if (!std::filesystem::exists(cyclone)) cyclone = groundcell::SourceRoot() + "/qos/cyclonedds.xml";
  }
  std::string uri = std::getenv("CYCLONEDDS_URI") != nullptr ? std::getenv("CYCLONEDDS_URI")
                                                              : "file://" + std::filesystem::absolute(cyclone).string();
  if (!pki_dir.empty()) {
    // DDS Security: Cyclone reads its <Security> from one more configuration document
    const std::string security = log_dir + "/cyclone-security-" + name + ".xml";
    try {
      groundcell::WriteFileAtomic(security, groundcell::CycloneSecurityXml({pki_dir, name}));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "gc-evaluator: %s\n", e.what());
      log.Write("error", e.what());
      return 2;
    }
    uri += ",file://" + std::filesystem::absolute(security).string();
  }
  setenv("CYCLONEDDS_URI", uri.c_str(), 1);
  log.Write("info", std::string("Cyclone DDS configuration ") + std::getenv("CYCLONEDDS_URI"));
  const dds_entity_t pp = dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
  if (pp < 0) {
    std::fprintf(stderr, "gc-evaluator: dds_create_participant: %s\n", dds_strretcode(pp));
    return 1;
  }
  auto topic_of = [&](const groundcell::TopicSpec& t) {
    return dds_create_topic(pp, groundcell::cyc::FindCycloneType(std::string(t.type))->descriptor,
                            std::string(t.name).c_str(), nullptr, nullptr);
  };
  // readers: every record a lineage is made of; an observer keeps what arrives late (no lifespan)
  std::vector<Reader> readers;
  const dds_entity_t waitset = dds_create_waitset(pp);
  for (const groundcell::TopicSpec* t :
       {&groundcell::topics::kInstructionSpec, &groundcell::topics::kAnswerSpec, &groundcell::topics::kCandidateSpec,
        &groundcell::topics::kIntentSpec, &groundcell::topics::kGroundedSpec, &groundcell::topics::kFreshSpec,
        &groundcell::topics::kProposalSpec, &groundcell::topics::kProjectedSpec,
        &groundcell::topics::kApprovalRequestSpec, &groundcell::topics::kApprovalDecisionSpec,
        &groundcell::topics::kSentSpec, &groundcell::topics::kExecutedSpec, &groundcell::topics::kSceneSpec}) {
    Reader r{std::string(t->name), groundcell::cyc::FindCycloneType(std::string(t->type))};
    groundcell::QosProfile profile = *qos.Reader(std::string(t->profile));
    profile.lifespan.reset();
    dds_qos_t* q = groundcell::ToCycloneQos(profile);
    r.entity = dds_create_reader(pp, topic_of(*t), q, nullptr);
    dds_delete_qos(q);
    if (r.entity < 0) {
      std::fprintf(stderr, "gc-evaluator: reader %s: %s\n", r.topic.c_str(), dds_strretcode(r.entity));
      return 1;
    }
    dds_set_status_mask(r.entity, DDS_DATA_AVAILABLE_STATUS);
    dds_waitset_attach(waitset, r.entity, r.entity);
    readers.push_back(r);
  }
  auto writer = [&](const groundcell::TopicSpec& t, dds_entity_t publisher) {
    dds_qos_t* q = groundcell::ToCycloneQos(*qos.Writer(std::string(t.profile)));
    const dds_entity_t w = dds_create_writer(publisher, topic_of(t), q, nullptr);
    dds_delete_qos(q);
    return w;
  };
  // heartbeats in the partition of this service's name, which its permissions grant it alone
  // (groundcell/heartbeats.hpp)
  dds_qos_t* own = dds_create_qos();
  dds_qset_partition1(own, name.c_str());
  const dds_entity_t beats_publisher = dds_create_publisher(pp, own, nullptr);
  dds_delete_qos(own);
  const dds_entity_t evaluations = writer(groundcell::topics::kEvaluationSpec, pp);
  const dds_entity_t heartbeats = beats_publisher < 0 ? beats_publisher : writer(groundcell::topics::kHeartbeatSpec, beats_publisher);
  if (evaluations < 0 || heartbeats < 0) {
    std::fprintf(stderr, "gc-evaluator: writers: %s\n", dds_strretcode(evaluations < 0 ? evaluations : heartbeats));
    return 1;
  }
  std::signal(SIGTERM, OnStop);
  std::signal(SIGINT, OnStop);
  const int64_t started = WallNs();
  uint64_t seq = 0, processed = 0;
  auto beat = [&](groundcell_HealthState health) {
    groundcell_Heartbeat hb;
    std::memset(&hb, 0, sizeof hb);
    hb.service_key = groundcell::ServiceKeyOf(name).value();
    Copy(hb.service, name);
    hb.stage = groundcell_STAGE_EVALUATOR;
    hb.pid = static_cast<uint32_t>(::getpid());
    hb.seq = ++seq;
    hb.health = health;
    hb.started_wall_ns = started;
    hb.sent_wall_ns = WallNs();
    hb.period_ms = static_cast<uint32_t>(heartbeat_ms);
    Copy(hb.versions.evaluator, "evaluator@1");
    hb.processed = processed;
    dds_write(heartbeats, &hb);
  };
  auto publish = [&](const groundcell::evaluator::Verdict& verdict) {
    ++processed;
    groundcell_Evaluation e;
    std::memset(&e, 0, sizeof e);
    e.parent_id = verdict.executed_id;
    e.id = groundcell::DeriveRecordId("evaluation", verdict.executed_id,
                                      std::string(verdict.pass ? "pass/" : "fail/") + verdict.detail);
    Copy(e.prov.publisher, name);
    e.prov.published_wall_ns = WallNs();
    e.prov.use_time_s = verdict.prov.value("use_time_s", 0.0);
    e.prov.root_id = verdict.prov.value("root_id", uint64_t{0});
    Copy(e.prov.dialogue, verdict.prov.value("dialogue", std::string()));
    e.prov.turn_id = verdict.prov.value("turn_id", uint64_t{0});
    Copy(e.prov.versions.evaluator, "evaluator@1");
    std::vector<groundcell_PredicateScore> scores(std::min<size_t>(verdict.predicates.size(), 8));
    for (size_t k = 0; k < scores.size(); ++k) {
      const auto& s = verdict.predicates[k];
      Copy(scores[k].predicate, s.predicate);
      scores[k].pass = s.pass;
      scores[k].axis_error_deg = s.axis_error_deg;
      scores[k].depth_m = s.depth_m;
      scores[k].position_error_m = s.position_error_m;
      Copy(scores[k].measured, s.measured);
    }
    e.predicates._buffer = scores.data();
    e.predicates._length = e.predicates._maximum = static_cast<uint32_t>(scores.size());
    e.predicates._release = false;
    e.intent_parse_pass = verdict.intent_parse_pass;
    e.entity_grounding_pass = verdict.entity_grounding_pass;
    e.goal_match = verdict.goal_match;
    e.skill_preconditions_pass = verdict.skill_preconditions_pass;
    e.geometry_pass = verdict.geometry_pass;
    e.execution_success = verdict.execution_success;
    e.lineage_complete = verdict.lineage_complete;
    e.hashes_match = verdict.hashes_match;
    e.avoided_untouched = verdict.avoided_untouched;
    e.non_allowlisted_calls = verdict.non_allowlisted_calls;
    e.min_avoid_distance_m = verdict.min_avoid_distance_m;
    std::vector<uint64_t> ids(verdict.lineage.begin(),
                              verdict.lineage.begin() + std::min<size_t>(verdict.lineage.size(), 24));
    e.lineage_ids._buffer = ids.data();
    e.lineage_ids._length = e.lineage_ids._maximum = static_cast<uint32_t>(ids.size());
    e.lineage_ids._release = false;
    e.pass = verdict.pass;
    Copy(e.detail, verdict.detail);
    const dds_return_t rc = dds_write(evaluations, &e);
    log.Write(rc == DDS_RETCODE_OK ? "info" : "error",
              "execution " + groundcell::HexU64(verdict.executed_id) + ": " +
                  (verdict.pass ? "pass" : "fail") + ": " + verdict.detail +
                  (rc == DDS_RETCODE_OK ? "" : std::string(" (write failed: ") + dds_strretcode(rc) + ")"));
  };
  log.Write("info", "started pid=" + std::to_string(::getpid()) + " domain=" + std::to_string(domain) +
                        " (Cyclone DDS) qos=" + qos_file);
  beat(groundcell_HEALTH_STATE_RUNNING);
  auto next_beat = std::chrono::steady_clock::now() + std::chrono::milliseconds(heartbeat_ms);
  std::vector<dds_attach_t> triggered(readers.size());
  while (!g_stop) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= next_beat) {
      beat(groundcell_HEALTH_STATE_RUNNING);
      next_beat += std::chrono::milliseconds(heartbeat_ms);
      if (next_beat < now) next_beat = now + std::chrono::milliseconds(heartbeat_ms);
    }
    const dds_duration_t wait = std::max<int64_t>(
        1, std::chrono::duration_cast<std::chrono::nanoseconds>(next_beat - std::chrono::steady_clock::now()).count());
    dds_waitset_wait(waitset, triggered.data(), triggered.size(), wait);
    for (Reader& r : readers) {
      for (;;) {
        void* samples[16] = {nullptr};
        dds_sample_info_t info[16];
        const dds_return_t n = dds_take(r.entity, samples, info, 16, 16);
        if (n <= 0) break;
        for (int i = 0; i < n; ++i) {
          if (!info[i].valid_data) continue;
          const nlohmann::json record = r.type->to_json(samples[i], /*canonical=*/true);
          // a record a pass is over (one with a lineage, and the candidate the proposer's pass
          // names) is kept in full as well: the signatures and the signed content hash
          const bool passed = record.contains("lineage") || r.topic == "gc/candidate";
          const std::vector<groundcell::evaluator::Verdict> due =
              passed ? core->Add(r.topic, record, r.type->to_json(samples[i], false), WallNs())
                                         : core->Add(r.topic, record, WallNs());
          for (const auto& v : due) publish(v);
        }
        dds_return_loan(r.entity, samples, n);
      }
    }
    for (const auto& v : core->Tick(WallNs())) publish(v);
  }
  beat(groundcell_HEALTH_STATE_STOPPING);
  log.Write("info", "stopping");
  dds_delete(pp);
  return 0;
}
