// Benchmark (not a test): latency and sustained throughput of the grounding and freshness gates as
// real processes over real Fast DDS, against a raw Fast DDS one-hop ping-pong of a record of a
// GroundedTask's serialized size and against the grounding core called in process, in one run.
//
// Starts gc-language_proposer, gc-schema_gate, gc-grounding_gate and gc-freshness_gate (found
// beside this executable) on --domain D with --run-dir /tmp/gc-bench-grounding-<pid> and --cell,
// acts as perception (one calibrated SceneSnapshot of session bench-grounding-<pid>: two blue
// slotted brackets at base y = +0.15 and -0.15, a red cap, fixtures A, B, C; frame_count 1, event
// time 0, arrival 0.05) and as the operator: every Instruction (said at 0.2 s, naming that
// session, each with its own dialogue ID) is followed by root ID to its IntentRecord (gc/intent),
// GroundedTask (gc/grounded), GroundedTask (gc/fresh) and GateVerdict (gc/verdict).
//
//   (1) pass           "Insert the left blue bracket into socket A from the robot base viewpoint." (--pass-text)
//                      grounding hop = grounded.published - intent.published, freshness hop =
//                      fresh.published - grounded.published, end to end = client receive of
//                      gc/fresh - client write of the instruction
//   (2) ambiguous      "Insert that blue bracket into socket A."  grounding hop to its clarify verdict
//   (3) contradiction  "Insert the green bracket into socket A."  grounding hop to its reject verdict
//   (4) sustained: --rate passing instructions/s for --seconds s (paced), outcomes on gc/fresh
//       counted: achieved rate and lost outcomes (must be 0).
//
// Hops are differences of prov.published_wall_ns stamped by two processes on this host's
// CLOCK_REALTIME; a hop spans the upstream gate's work after its stamp, serialization, transport,
// the downstream gate's reader and its work up to its own stamp. The core baseline is
// GroundingCore::Ground on the very IntentRecord the schema gate published and the same snapshot.
//
//   gc-bench-grounding [--samples N] [--core-calls N] [--rate R] [--seconds S] [--domain D] [--cell FILE]
//                      [--pass-text TEXT]
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "gc_records_fast.hpp"
#include "gcidl_fast/pipelinePubSubTypes.h"
#include "groundcell/asset_library.hpp"
#include "groundcell/cell_config.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/fastdds_bus.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/topics.hpp"
#include "grounding_gate_core.hpp"
#include "mesh_client.hpp"
#include "pingpong.hpp"

namespace bench = groundcell::bench;

namespace {

constexpr double kSaidAt = 0.2;  // use time of every instruction (recording clock)
constexpr double kReadyTimeoutS = 15.0;

struct Case {
  const char* label;
  const char* text;
  const char* expect;  // "fresh", or the verdict as "stage:outcome/reason"
};

// "Insert the blue bracket on the left from the robot base viewpoint into socket A." would say the same,
// but the parser reads "on the left" after insert as the insert target (schema_invalid, unknown words
// "left into socket A"); this wording gives the same intent: left_of (no anchor, base frame) on o1.
Case kPass{"pass", "Insert the left blue bracket into socket A from the robot base viewpoint.", "fresh"};
const Case kAmbiguous{"ambiguous", "Insert that blue bracket into socket A.", "grounding:clarify/object_ambiguous"};
const Case kContradiction{"contradiction", "Insert the green bracket into socket A.", "grounding:reject/contradiction"};
const Case* const kCases[] = {&kPass, &kAmbiguous, &kContradiction};

std::string Session() {
  return "bench-grounding-" + std::to_string(::getpid());
}

std::string Dialogue(const std::string& phase, long i) {
  return Session() + "-" + phase + "-" + std::to_string(i);
}

groundcell::Instruction Say(const Case& c, const std::string& phase, long i) {
  return groundcell::MakeInstruction("bench", Dialogue(phase, i), bench::kSpeaker, c.text, kSaidAt, Session());
}

/** The one calibrated snapshot of the session: two blue slotted brackets, a red cap, the cell's fixtures. */
groundcell::SceneSnapshot Snapshot(const groundcell::CellConfig& cell) {
  groundcell::SceneSnapshot s;
  s.id(0xbe9c0000u + static_cast<uint32_t>(::getpid() & 0xffff));
  s.prov(groundcell::MakeProvenance("bench", s.id(), "", {}, 0.0));
  s.scene(Session());
  s.camera(cell.cameras.front().id);
  s.frame_index(0);
  s.frame_count(1);
  s.event_time_s(0.0);
  s.arrival_time_s(0.05);
  s.calibrated(true);
  s.calibration_generation(cell.cameras.front().calibration_generation);
  const Eigen::Isometry3d cam_T_base = cell.cameras.front().pose.Isometry().inverse();
  auto add = [&](uint32_t id, const char* asset, const char* color, double x, double y, double height) {
    groundcell::SceneInstance in;
    in.instance_id(id);
    in.label("inst-" + std::to_string(id));
    const Eigen::Vector3d base(x, y, height / 2);
    const Eigen::Vector3d cam = cam_T_base * base;
    groundcell::Pose3 p;
    p.valid(true);
    p.frame().kind(groundcell::FRAME_KIND_BASE);
    p.position({base.x(), base.y(), base.z()});
    p.orientation({0, 0, 0, 1});
    in.pose(p);
    groundcell::Pose3 pc;
    pc.valid(true);
    pc.frame().kind(groundcell::FRAME_KIND_CAMERA);
    pc.frame().name(cell.cameras.front().id);
    pc.position({cam.x(), cam.y(), cam.z()});
    pc.orientation({0, 0, 0, 1});
    in.pose_camera(pc);
    in.size({0.08, 0.04, height});
    groundcell::ColorEstimate c;
    c.name(color);
    c.score(0.9);
    in.color(c);
    groundcell::CategoryScore cs;
    cs.asset(asset);
    cs.score(0.9);
    in.categories().push_back(cs);
    in.visibility(1.0);
    in.event_time_s(0.0);
    in.last_verified_s(0.0);
    s.instances().push_back(in);
  };
  add(1, "bracket_slotted", "blue", 0.40, 0.15, 0.04);
  add(2, "bracket_slotted", "blue", 0.42, -0.15, 0.04);
  add(3, "cap", "red", 0.55, 0.02, 0.012);
  for (const groundcell::FixtureConfig& f : cell.fixtures) {
    groundcell::FixtureObservation fo;
    fo.label(f.label);
    fo.instance_id(100 + static_cast<uint32_t>(f.label[0]));
    fo.occupancy(groundcell::OCCUPANCY_STATE_EMPTY);
    fo.bore_visible_fraction(1.0);
    fo.last_verified_s(0.0);
    s.fixtures().push_back(fo);
  }
  return s;
}

/** What the client saw of one root ID. Published stamps are wall ns; the rest is monotonic ns. */
struct Trace {
  int64_t sent = 0, instruction_pub = 0;
  int64_t intent_pub = 0, grounded_pub = 0, fresh_pub = 0, verdict_pub = 0;
  int64_t fresh_recv = 0, verdict_recv = 0;
  groundcell::Stage verdict_stage = groundcell::STAGE_NONE;
  std::string verdict;  // "stage:outcome/reason"
  std::string detail;   // the verdict's

  std::string Outcome() const { return fresh_recv != 0 ? "fresh" : verdict_recv != 0 ? verdict : "none"; }
  /** An outcome arrived, and every record before it that the latencies need. */
  bool Complete() const {
    if (fresh_recv != 0) return intent_pub != 0 && grounded_pub != 0;
    if (verdict_recv == 0) return false;
    if (verdict_stage == groundcell::STAGE_GROUNDING) return intent_pub != 0;
    if (verdict_stage == groundcell::STAGE_FRESHNESS) return intent_pub != 0 && grounded_pub != 0;
    return true;
  }
};

/** Perception and operator at once: writes the snapshot and instructions, follows root IDs. */
class Client {
 public:
  explicit Client(int domain)
      : bus_({domain, groundcell::DefaultQosFile(), "groundcell.participant", "bench-grounding"}) {
    instructions_ = bus_.Advertise(groundcell::topics::kInstruction);
    scenes_ = bus_.Advertise(groundcell::topics::kScene);
    subs_.push_back(bus_.Subscribe(groundcell::topics::kIntent,
                                   [this](const groundcell::IntentRecord& r, const groundcell::SampleInfo&) {
                                     Got(r.prov(), &Trace::intent_pub, nullptr);
                                     KeepIf(r.prov().root_id(), r, intents_);
                                   }));
    subs_.push_back(bus_.Subscribe(groundcell::topics::kGrounded,
                                   [this](const groundcell::GroundedTask& g, const groundcell::SampleInfo&) {
                                     Got(g.prov(), &Trace::grounded_pub, nullptr);
                                     KeepIf(g.prov().root_id(), g, grounded_);
                                   }));
    subs_.push_back(bus_.Subscribe(
        groundcell::topics::kFresh, [this](const groundcell::GroundedTask& f, const groundcell::SampleInfo&) {
          Got(f.prov(), &Trace::fresh_pub, &Trace::fresh_recv, [this](Trace&) { ++fresh_count_; });
        }));
    subs_.push_back(bus_.Subscribe(groundcell::topics::kVerdict,
                                   [this](const groundcell::GateVerdict& v, const groundcell::SampleInfo&) {
                                     Got(v.prov(), &Trace::verdict_pub, &Trace::verdict_recv, [&](Trace& t) {
                                       t.verdict_stage = v.stage();
                                       t.verdict = std::string(groundcell::idl::ToString(v.stage())) + ":" +
                                                   std::string(groundcell::idl::ToString(v.outcome())) + "/" +
                                                   std::string(groundcell::idl::ToString(v.reason()));
                                       t.detail = v.detail().to_string();
                                     });
                                   }));
  }
  ~Client() {
    subs_.clear();
    instructions_ = {};
    scenes_ = {};
  }

  /**
   * What is not matched yet ("" once all is): proposer, schema and grounding gates read
   * gc/instruction, grounding and freshness gates gc/scene, and every output reaches us.
   */
  std::string Unmatched() {
    std::string out;
    auto need = [&](const char* what, int have, int want) {
      if (have >= want) return;
      out += std::string(out.empty() ? "" : ", ") + what + " " + std::to_string(have) + "/" + std::to_string(want);
    };
    need("gc/instruction readers", instructions_.MatchedReaders(), 3);
    need("gc/scene readers", scenes_.MatchedReaders(), 2);
    need("gc/intent writers", subs_[0]->MatchedWriters(), 1);
    need("gc/grounded writers", subs_[1]->MatchedWriters(), 1);
    need("gc/fresh writers", subs_[2]->MatchedWriters(), 1);
    need("gc/verdict writers", subs_[3]->MatchedWriters(), 3);
    return out;
  }

  bool WriteScene(const groundcell::SceneSnapshot& s) { return scenes_.Write(s); }

  /** Writes `in`, following its root; returns the monotonic time just before the write (0 if it failed). */
  int64_t Send(const groundcell::Instruction& in) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      traces_[in.id()].instruction_pub = in.prov().published_wall_ns();
    }
    const int64_t t0 = groundcell::MonotonicNowNs();
    if (!instructions_.Write(in)) return 0;
    std::lock_guard<std::mutex> lock(mu_);
    traces_[in.id()].sent = t0;
    return t0;
  }

  /** The trace of `root` once Complete(), or as it is after `timeout`. */
  Trace Await(uint64_t root, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait_for(lock, timeout, [&] { return traces_[root].Complete(); });
    return traces_[root];
  }

  /** Waits until `fresh` roots have a gc/fresh record, or `timeout`; returns how many do. */
  size_t AwaitFresh(size_t fresh, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait_for(lock, timeout, [&] { return fresh_count_ >= fresh; });
    return fresh_count_;
  }

  /** Keeps the IntentRecord and GroundedTask of `root` (for the core baseline and the record size). */
  void Keep(uint64_t root) {
    std::lock_guard<std::mutex> lock(mu_);
    keep_ = root;
  }
  std::optional<groundcell::IntentRecord> KeptIntent(uint64_t root) { return Kept(root, intents_); }
  std::optional<groundcell::GroundedTask> KeptGrounded(uint64_t root) { return Kept(root, grounded_); }

  void Reset() {
    std::lock_guard<std::mutex> lock(mu_);
    traces_.clear();
    fresh_count_ = 0;
    duplicates_ = 0;
    strays_ = 0;
  }
  std::map<uint64_t, Trace> traces() {
    std::lock_guard<std::mutex> lock(mu_);
    return traces_;
  }
  size_t duplicates() {
    std::lock_guard<std::mutex> lock(mu_);
    return duplicates_;
  }

 private:
  /**
   * The first record of its kind for a followed root: sets the trace's `pub` (the record's
   * published_wall_ns), `recv` (the client's receive time, monotonic) unless null, then `more`.
   * A repeat counts as a duplicate, a root not followed as a stray.
   */
  void Got(const groundcell::Provenance& p, int64_t Trace::*pub, int64_t Trace::*recv,
           const std::function<void(Trace&)>& more = {}) {
    const int64_t now = groundcell::MonotonicNowNs();
    std::lock_guard<std::mutex> lock(mu_);
    auto it = traces_.find(p.root_id());
    if (it == traces_.end()) {
      ++strays_;  // an earlier phase's
      return;
    }
    Trace& t = it->second;
    if (t.*pub != 0) {
      ++duplicates_;
      return;
    }
    t.*pub = p.published_wall_ns();
    if (recv != nullptr) t.*recv = now;
    if (more) more(t);
    cv_.notify_all();
  }
  template <class T>
  void KeepIf(uint64_t root, const T& record, std::map<uint64_t, T>& into) {
    std::lock_guard<std::mutex> lock(mu_);
    if (root == keep_) into.emplace(root, record);
  }
  template <class T>
  std::optional<T> Kept(uint64_t root, std::map<uint64_t, T>& from) {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = from.find(root);
    if (it == from.end()) return std::nullopt;
    return it->second;
  }

  groundcell::FastDdsBus bus_;
  groundcell::Writer<groundcell::Instruction> instructions_;
  groundcell::Writer<groundcell::SceneSnapshot> scenes_;
  std::vector<groundcell::Subscription> subs_;  // intent, grounded, fresh, verdict
  std::mutex mu_;
  std::condition_variable cv_;
  std::map<uint64_t, Trace> traces_;
  uint64_t keep_ = 0;
  std::map<uint64_t, groundcell::IntentRecord> intents_;
  std::map<uint64_t, groundcell::GroundedTask> grounded_;
  size_t fresh_count_ = 0, duplicates_ = 0, strays_ = 0;
};

/**
 * Waits until the client is matched, writes the snapshot, then probes the whole path with the
 * passing instruction until one comes back fresh. Returns that probe's root, or an error.
 */
std::optional<uint64_t> WaitReady(Client& client, bench::ServiceProcesses& services,
                                  const groundcell::SceneSnapshot& snap, std::string& error) {
  const int64_t end = groundcell::MonotonicNowNs() + static_cast<int64_t>(kReadyTimeoutS * 1e9);
  std::string unmatched;
  while (!(unmatched = client.Unmatched()).empty()) {
    if (auto dead = services.Dead()) {
      error = *dead + " exited";
      return std::nullopt;
    }
    if (groundcell::MonotonicNowNs() > end) {
      error = "not matched within 15 s: " + unmatched;
      return std::nullopt;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (!client.WriteScene(snap)) {
    error = "the scene snapshot could not be written";
    return std::nullopt;
  }
  // matched with us is not yet matched with each other, nor has the snapshot surely arrived
  std::string last = "none";
  for (long k = 0; groundcell::MonotonicNowNs() < end; ++k) {
    if (auto dead = services.Dead()) {
      error = *dead + " exited";
      return std::nullopt;
    }
    const auto in = Say(kPass, "probe", k);
    client.Keep(in.id());
    client.Send(in);
    const Trace t = client.Await(in.id(), std::chrono::milliseconds(300));
    if (t.Complete() && t.fresh_recv != 0) return in.id();
    last = t.Outcome() + (t.detail.empty() ? "" : ": " + t.detail);
  }
  error = "no probe passed both gates within 15 s (last outcome: " + last + ")";
  return std::nullopt;
}

double Us(int64_t ns) {
  return static_cast<double>(ns) / 1000.0;
}

struct CaseResult {
  std::vector<double> upstream, grounding, freshness, end_to_end;  // us, in sample order
  size_t lost = 0, wrong = 0;
  std::string seen;   // an unexpected outcome, for the report
  uint64_t kept = 0;  // root whose records the client kept
};

/** `samples` sequential instructions of `c` (after warm-up), each awaited before the next. */
CaseResult MeasureCase(Client& client, const Case& c, int samples) {
  CaseResult r;
  client.Reset();
  for (int i = 0; i < bench::kWarmup + samples; ++i) {
    const auto in = Say(c, c.label, i);
    if (i == bench::kWarmup) {
      client.Keep(in.id());
      r.kept = in.id();
    }
    const int64_t t0 = client.Send(in);
    const Trace t = client.Await(in.id(), std::chrono::seconds(2));
    if (i < bench::kWarmup) continue;
    if (t0 == 0 || !t.Complete()) {
      ++r.lost;
      continue;
    }
    if (t.Outcome() != c.expect) {
      ++r.wrong;
      r.seen = t.Outcome();
      continue;
    }
    r.upstream.push_back(Us(t.intent_pub - t.instruction_pub));
    if (t.fresh_recv != 0) {
      r.grounding.push_back(Us(t.grounded_pub - t.intent_pub));
      r.freshness.push_back(Us(t.fresh_pub - t.grounded_pub));
      r.end_to_end.push_back(Us(t.fresh_recv - t0));
    } else {
      r.grounding.push_back(Us(t.verdict_pub - t.intent_pub));
      r.end_to_end.push_back(Us(t.verdict_recv - t0));
    }
  }
  return r;
}

struct CoreResult {
  std::vector<double> us;
  std::string outcome;  // of the last call, as the gate would publish it
};

/** GroundingCore::Ground on `intent` and `snap`, `calls` times after warm-up, each call timed. */
CoreResult MeasureCore(const groundcell::grounding::GroundingCore& core, const groundcell::IntentRecord& intent,
                       const groundcell::SceneSnapshot& snap, int calls) {
  CoreResult r;
  r.us.reserve(static_cast<size_t>(calls));
  groundcell::grounding::GroundingDecision d;
  for (int i = 0; i < bench::kWarmup + calls; ++i) {
    const int64_t t0 = groundcell::MonotonicNowNs();
    d = core.Ground({&intent, &snap, kSaidAt, 0});
    const int64_t t1 = groundcell::MonotonicNowNs();
    if (i >= bench::kWarmup) r.us.push_back(Us(t1 - t0));
  }
  r.outcome = d.pass ? "fresh"
                     : "grounding:" + std::string(groundcell::idl::ToString(d.outcome)) + "/" +
                           std::string(groundcell::idl::ToString(d.reason));
  return r;
}

struct Throughput {
  size_t sent = 0, write_failed = 0, fresh = 0, verdicts = 0, duplicates = 0;
  double send_s = 0, done_s = 0;
  std::string seen;  // a verdict instead of a fresh task, for the report
  std::vector<double> us;
};

/** `rate` passing instructions/s for `seconds`, paced on the monotonic clock. */
Throughput Sustained(Client& client, int rate, int seconds) {
  Throughput t;
  client.Reset();
  const bench::PacedRun run = bench::SendPaced(
      rate, seconds, [](long i) { return Say(kPass, "sustained", i); },
      [&](long, const groundcell::Instruction& in) {
        if (client.Send(in) == 0) ++t.write_failed;
        ++t.sent;
      });
  client.AwaitFresh(t.sent, std::chrono::seconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let duplicates, if any, arrive
  t.send_s = run.seconds();
  t.duplicates = client.duplicates();
  int64_t last = run.start_ns;
  for (const auto& [root, tr] : client.traces()) {
    if (tr.verdict_recv != 0) {
      ++t.verdicts;
      t.seen = tr.verdict;
    }
    if (tr.fresh_recv == 0) continue;
    ++t.fresh;
    last = std::max(last, tr.fresh_recv);
    if (tr.sent != 0) t.us.push_back(Us(tr.fresh_recv - tr.sent));
  }
  t.done_s = Us(last - run.start_ns) / 1e6;
  return t;
}

/** One row of the latency table; `lost` and `wrong` are "-" for a baseline. */
void Row(const std::string& c, const std::string& outcome, const std::string& what, const std::vector<double>& us,
         const std::string& lost, const std::string& wrong) {
  std::printf("| %s | %s | %s | %zu | ", c.c_str(), outcome.c_str(), what.c_str(), us.size());
  if (us.empty()) {
    std::printf("- | - | - | - | %s | %s |\n", lost.c_str(), wrong.c_str());
    return;
  }
  const bench::Stats s = bench::Summarize(us);
  std::printf("%.1f | %.1f | %.1f | %.1f | %s | %s |\n", s.p50, s.p95, s.p99, s.max, lost.c_str(), wrong.c_str());
}

int Usage() {
  std::fprintf(stderr,
               "usage: gc-bench-grounding [--samples N>=100] [--core-calls N>=100] [--rate 1..100000] [--seconds S>=1]"
               " [--domain 0..232] [--cell FILE] [--pass-text TEXT]\n");
  return 2;
}

struct Options {
  int samples = 1000, core_calls = 2000, rate = 500, seconds = 5, domain = 88;
  std::string cell = groundcell::DefaultCellFile();
  std::string pass_text = kPass.text;
};

/** The whole run, services started and stopped; its exit code. Throws on a failure to set up. */
int Run(const Options& o) {
  const std::string run_dir = "/tmp/gc-bench-grounding-" + std::to_string(::getpid());
  const int domain = o.domain, samples = o.samples, core_calls = o.core_calls, rate = o.rate, seconds = o.seconds;
  const std::string& cell_file = o.cell;
  int rc = 0;
  const groundcell::CellConfig cell = groundcell::LoadCell(cell_file);
  const groundcell::grounding::GroundingCore core(cell, groundcell::LoadAssetLibrary(groundcell::DefaultAssetDir()));
  const groundcell::SceneSnapshot snap = Snapshot(cell);

  std::printf(
      "# grounding latency\n\n"
      "client -> language_proposer -> schema_gate -> grounding_gate -> freshness_gate -> client, real\n"
      "processes, QoS %s, domain %d, cell %s;\n"
      "%d samples per case after %d warm-up, one at a time; baselines in this run: raw Fast DDS one-hop\n"
      "ping-pong (profile 'bench') of a record of a GroundedTask's serialized size, and\n"
      "GroundingCore::Ground in process on the same intent and snapshot (%d calls).\n\n",
      groundcell::DefaultQosFile().c_str(), domain, cell_file.c_str(), samples, bench::kWarmup, core_calls);

  for (const Case* c : kCases) std::printf("- %s: \"%s\" (expect %s)\n", c->label, c->text, c->expect);
  std::printf("\n");
  bench::ServiceProcesses services({"language_proposer", "schema_gate", "grounding_gate", "freshness_gate"}, domain,
                                   run_dir, {"--cell", cell_file});
  Client client(domain);
  std::string error;
  const auto probe = WaitReady(client, services, snap, error);
  if (!probe) {
    std::fprintf(stderr, "gc-bench-grounding: %s\n", error.c_str());
    services.PrintOutput(stderr);
    return 1;
  }
  const auto probe_task = client.KeptGrounded(*probe);
  const size_t bytes = probe_task ? bench::SerializedBytes<groundcell::GroundedTaskPubSubType>(*probe_task) : 0;
  if (bytes == 0) {
    std::fprintf(stderr, "gc-bench-grounding: no GroundedTask of the probe to size the baseline\n");
    return 1;
  }

  std::string goals;
  for (const auto& g : probe_task->goals()) goals += (goals.empty() ? "" : ", ") + g.text().to_string();
  std::printf("the passing instruction grounds to: %s (inst-1 is the bracket at base y = +0.15)\n\n", goals.c_str());

  // baseline first, services idle but running (the same machine state as the gate runs after it)
  const auto raw = bench::Measure("raw", bench::MakeRawPingPong, domain, bench::PayloadFor(bytes), samples);
  if (raw.empty()) {
    std::fprintf(stderr, "gc-bench-grounding: the raw ping-pong gave no samples\n");
    return 1;
  }
  const bench::Stats sr = bench::Summarize(raw);

  std::map<std::string, CaseResult> results;
  std::map<std::string, CoreResult> cores;
  for (const Case* c : kCases) {
    results[c->label] = MeasureCase(client, *c, samples);
    const auto intent = client.KeptIntent(results[c->label].kept);
    if (intent) cores[c->label] = MeasureCore(core, *intent, snap, core_calls);
  }

  std::printf("## latency (us)\n\n");
  std::printf("| case | outcome | measure | n | p50 | p95 | p99 | max | lost | wrong |\n");
  std::printf("|---|---|---|---:|---:|---:|---:|---:|---:|---:|\n");
  Row("baseline", "-", "raw Fast DDS one hop, BenchRecord of " + std::to_string(bytes) + " B (a GroundedTask's size)",
      raw, "-", "-");
  for (const Case* c : kCases) {
    const CaseResult& r = results[c->label];
    const std::string lost = std::to_string(r.lost), wrong = std::to_string(r.wrong);
    const bool pass = c->expect == std::string("fresh");
    Row(c->label, c->expect, "instruction -> intent (proposer + schema, 2 hops)", r.upstream, lost, wrong);
    Row(c->label, c->expect, pass ? "grounding hop (intent -> grounded)" : "grounding hop (intent -> verdict)",
        r.grounding, lost, wrong);
    if (pass) Row(c->label, c->expect, "freshness hop (grounded -> fresh)", r.freshness, lost, wrong);
    Row(c->label, c->expect,
        pass ? "end to end (write -> gc/fresh received)" : "end to end (write -> gc/verdict received)", r.end_to_end,
        lost, wrong);
    if (cores.count(c->label) != 0) {
      Row(c->label, cores[c->label].outcome, "GroundingCore::Ground in process", cores[c->label].us, "-", "-");
    }
  }
  for (const Case* c : kCases) {
    const CaseResult& r = results[c->label];
    if (r.wrong != 0) std::printf("\n%s: unexpected outcome seen: %s", c->label, r.seen.c_str());
    if (r.lost != 0 || r.wrong != 0 || r.grounding.empty()) rc = 1;
    if (cores.count(c->label) == 0) {
      std::printf("\n%s: no IntentRecord kept, no core baseline", c->label);
      rc = 1;
    } else if (cores[c->label].outcome != c->expect) {
      std::printf("\n%s: the core decided %s, the gate was expected to give %s", c->label,
                  cores[c->label].outcome.c_str(), c->expect);
      rc = 1;
    }
  }

  std::printf("\n## ratios\n\n");
  std::printf(
      "| case | grounding hop p50 / raw one-hop p50 | grounding hop p50 - core p50 (us, transport + "
      "serialization + node) |\n");
  std::printf("|---|---:|---:|\n");
  for (const Case* c : kCases) {
    const CaseResult& r = results[c->label];
    if (r.grounding.empty() || cores.count(c->label) == 0) continue;
    const double g = bench::Summarize(r.grounding).p50;
    std::printf("| %s | %.2f | %.1f |\n", c->label, g / sr.p50, g - bench::Summarize(cores[c->label].us).p50);
  }

  const Throughput t = Sustained(client, rate, seconds);
  const size_t lost = t.sent - t.fresh;
  std::printf("\n## sustained: %d passing instructions/s for %d s, paced\n\n", rate, seconds);
  std::printf(
      "| offered/s | sent | write failures | gc/fresh outcomes | achieved/s | lost | verdicts instead | "
      "duplicates | e2e p50 us | e2e p99 us | e2e max us |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  const bench::Stats sl = t.us.empty() ? bench::Stats{0, 0, 0, 0} : bench::Summarize(t.us);
  std::printf("| %.1f | %zu | %zu | %zu | %.1f | %zu | %zu | %zu | %.1f | %.1f | %.1f |\n",
              static_cast<double>(t.sent) / t.send_s, t.sent, t.write_failed, t.fresh,
              t.done_s > 0 ? static_cast<double>(t.fresh) / t.done_s : 0.0, lost, t.verdicts, t.duplicates, sl.p50,
              sl.p99, sl.max);
  if (t.verdicts != 0) std::printf("\nverdict seen instead of a fresh task: %s\n", t.seen.c_str());
  if (lost != 0 || t.write_failed != 0) {
    std::printf("\nsustained: %zu outcomes lost (must be 0)\n", lost);
    rc = 1;
  }
  if (auto dead = services.Dead()) {
    std::fprintf(stderr, "gc-bench-grounding: %s exited during the run\n", dead->c_str());
    rc = 1;
  }
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  setenv("SKIP_DEFAULT_XML_FILE", "1", 1);
  Options o;
  const std::map<std::string, int*> ints = {{"--samples", &o.samples},
                                            {"--core-calls", &o.core_calls},
                                            {"--rate", &o.rate},
                                            {"--seconds", &o.seconds},
                                            {"--domain", &o.domain}};
  const std::map<std::string, std::string*> strings = {{"--cell", &o.cell}, {"--pass-text", &o.pass_text}};
  if (argc % 2 == 0) return Usage();
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--echo") {  // the raw ping-pong's echo process (bench/pingpong.hpp): --echo raw --domain D
      if (i + 3 < argc && std::string(argv[i + 2]) == "--domain") o.domain = std::atoi(argv[i + 3]);
      return bench::RunEcho(bench::MakeRawPingPong, o.domain);
    }
    if (auto n = ints.find(k); n != ints.end()) {
      *n->second = std::atoi(argv[i + 1]);
    } else if (auto t = strings.find(k); t != strings.end()) {
      *t->second = argv[i + 1];
    } else {
      return Usage();
    }
  }
  if (o.samples < 100 || o.core_calls < 100 || o.rate < 1 || o.rate > 100000 || o.seconds < 1 || o.domain < 0 ||
      o.domain > 232) {
    return Usage();
  }
  kPass.text = o.pass_text.c_str();
  try {
    return Run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gc-bench-grounding: %s\n", e.what());
    return 1;
  }
}
