// Benchmark (not a test): latency and sustained throughput of the grounding, freshness, precondition
// and geometry gates as real processes over real Fast DDS, against raw Fast DDS one-hop ping-pongs of
// records of a GroundedTask's and of a Proposal's serialized size and against the grounding,
// precondition and geometry cores called in process, in one run.
//
// Starts gc-language_proposer, gc-schema_gate, gc-grounding_gate, gc-freshness_gate,
// gc-precondition_gate and gc-geometry_gate (found beside this executable) on --domain D with
// --run-dir /tmp/gc-bench-grounding-<pid> and --cell, acts as perception (one calibrated
// SceneSnapshot of session bench-grounding-<pid>: two blue slotted brackets at base y = +0.15 and
// -0.15, a red cap, fixtures A, B, C with C occupied, the gripper empty and the tool ready;
// frame_count 1, event time 0, arrival 0.05) and as the operator: every Instruction (said at 0.2 s,
// naming that session, each with its own dialogue ID) is followed by root ID to its IntentRecord
// (gc/intent), GroundedTask (gc/grounded), GroundedTask (gc/fresh), Proposal (gc/proposal),
// Projected (gc/projected) and GateVerdict (gc/verdict).
//
//   (1) pass           "Insert the left blue bracket into socket A from the robot base viewpoint." (--pass-text)
//                      grounding hop = grounded.published - intent.published, freshness hop =
//                      fresh.published - grounded.published, precondition hop = proposal.published -
//                      fresh.published, geometry hop = projected.published - proposal.published, end to
//                      end = client receive of gc/projected - client write of the instruction
//   (2) ambiguous      "Insert that blue bracket into socket A."  grounding hop to its clarify verdict
//   (3) contradiction  "Insert the green bracket into socket A."  grounding hop to its reject verdict
//   (4) occupied       "Insert the left blue bracket into socket C from the robot base viewpoint."
//                      precondition hop to its reject verdict (socket_empty(C) is false)
//   (5) sustained: --rate passing instructions/s for --seconds s (paced), outcomes on gc/projected
//       counted: achieved rate and lost outcomes (must be 0).
//
// Hops are differences of prov.published_wall_ns stamped by two processes on this host's
// CLOCK_REALTIME; a hop spans the upstream gate's work after its stamp, serialization, transport,
// the downstream gate's reader and its work up to its own stamp. The core baselines are
// GroundingCore::Ground on the very IntentRecord the schema gate published,
// PreconditionCore::Evaluate on the very GroundedTask the freshness gate published and
// GeometryCore::Evaluate on the very Proposal the precondition gate published, all with the same
// snapshot. A hop's raw baseline has the size of the record its gate publishes (GroundedTask,
// Proposal); the geometry hop is set against its core and the target p95 <= 100 ms.
//
//   gc-bench-grounding [--samples N] [--core-calls N] [--rate R] [--seconds S] [--domain D] [--cell FILE]
//                      [--pass-text TEXT] [--param K=V]...   (--param: handed to every service, e.g.
//                      projection_cache=0 to plan every proposal)
#include <unistd.h>

#include <algorithm>
#include <array>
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
#include "geometry_gate_core.hpp"
#include "groundcell/asset_library.hpp"
#include "groundcell/cell_config.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/fastdds_bus.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/topics.hpp"
#include "grounding_gate_core.hpp"
#include "cell_scene.hpp"
#include "mesh_client.hpp"
#include "pingpong.hpp"
#include "precondition_gate_core.hpp"

namespace bench = groundcell::bench;

namespace {

constexpr double kSaidAt = 0.2;  // use time of every instruction (recording clock)
constexpr double kReadyTimeoutS = 15.0;
constexpr double kGeometryTargetP95Ms = 100;

struct Case {
  const char* label;
  const char* text;
  const char* expect;  // "projected", or the verdict as "stage:outcome/reason"
};

// "Insert the blue bracket on the left from the robot base viewpoint into socket A." would say the same,
// but the parser reads "on the left" after insert as the insert target (schema_invalid, unknown words
// "left into socket A"); this wording gives the same intent: left_of (no anchor, base frame) on o1.
Case kPass{"pass", "Insert the left blue bracket into socket A from the robot base viewpoint.", "projected"};
const Case kAmbiguous{"ambiguous", "Insert that blue bracket into socket A.", "grounding:clarify/object_ambiguous"};
const Case kContradiction{"contradiction", "Insert the green bracket into socket A.", "grounding:reject/contradiction"};
const Case kOccupied{"occupied", "Insert the left blue bracket into socket C from the robot base viewpoint.",
                     "precondition:reject/precondition_failed"};
const Case* const kCases[] = {&kPass, &kAmbiguous, &kContradiction, &kOccupied};

std::string Session() {
  return "bench-grounding-" + std::to_string(::getpid());
}

std::string Dialogue(const std::string& phase, long i) {
  return Session() + "-" + phase + "-" + std::to_string(i);
}

groundcell::Instruction Say(const Case& c, const std::string& phase, long i) {
  return groundcell::MakeInstruction("bench", Dialogue(phase, i), bench::kSpeaker, c.text, kSaidAt, Session());
}

std::string Verdict(groundcell::Stage s, groundcell::Outcome o, groundcell::Reason r) {
  return std::string(groundcell::idl::ToString(s)) + ":" + std::string(groundcell::idl::ToString(o)) + "/" +
         std::string(groundcell::idl::ToString(r));
}


/** What the client saw of one root ID. Published stamps are wall ns; the rest is monotonic ns. */
struct Trace {
  int64_t sent = 0, instruction_pub = 0;
  int64_t intent_pub = 0, grounded_pub = 0, fresh_pub = 0, proposal_pub = 0, projected_pub = 0, verdict_pub = 0;
  int64_t projected_recv = 0, verdict_recv = 0;
  groundcell::Stage verdict_stage = groundcell::STAGE_NONE;
  std::string verdict;  // "stage:outcome/reason"
  std::string detail;   // the verdict's

  std::string Outcome() const { return projected_recv != 0 ? "projected" : verdict_recv != 0 ? verdict : "none"; }
  /** An outcome arrived, and every record before it that the latencies need. */
  bool Complete() const;
};

/** The records of the path in order: gate k below reads record k + 1 and publishes record k + 2. */
constexpr int64_t Trace::*kPath[] = {&Trace::instruction_pub, &Trace::intent_pub,   &Trace::grounded_pub,
                                     &Trace::fresh_pub,       &Trace::proposal_pub, &Trace::projected_pub};

/** A gate the bench times a hop of. */
struct Gate {
  const char* name;  // as in its verdict's stage
  groundcell::Stage stage;
  const char* in;  // the record it reads, then the one it publishes
  const char* out;
  const char* core;  // its core's call in process, nullptr if none is timed
};
enum GateIndex { kGrounding, kFreshness, kPrecondition, kGeometry, kGates };
const Gate kGate[kGates] = {
    {"grounding", groundcell::STAGE_GROUNDING, "intent", "grounded", "GroundingCore::Ground"},
    {"freshness", groundcell::STAGE_FRESHNESS, "grounded", "fresh", nullptr},
    {"precondition", groundcell::STAGE_PRECONDITION, "fresh", "proposal", "PreconditionCore::Evaluate"},
    {"geometry", groundcell::STAGE_GEOMETRY, "proposal", "projected", "GeometryCore::Evaluate"},
};

int64_t In(const Trace& t, int g) {
  return t.*kPath[g + 1];
}

/** The hop of gate `g`: its input's stamp to its output's, or to its verdict's; nullopt if it did not judge. */
std::optional<int64_t> Hop(const Trace& t, int g) {
  if (In(t, g) == 0) return std::nullopt;
  if (t.*kPath[g + 2] != 0) return t.*kPath[g + 2] - In(t, g);
  if (t.verdict_pub != 0 && t.verdict_stage == kGate[g].stage) return t.verdict_pub - In(t, g);
  return std::nullopt;
}

bool Trace::Complete() const {
  size_t need = 0;  // records of the path the outcome needs
  if (projected_recv != 0) {
    need = std::size(kPath);
  } else if (verdict_recv != 0) {
    need = 1;
    for (int g = 0; g < kGates; ++g) {
      if (kGate[g].stage == verdict_stage) need = static_cast<size_t>(g) + 2;
    }
  }
  return need != 0 && std::all_of(kPath, kPath + need, [&](int64_t Trace::*p) { return this->*p != 0; });
}

/** Perception and operator at once: writes the snapshot and instructions, follows root IDs. */
class Client {
 public:
  explicit Client(int domain)
      : bus_({domain, groundcell::DefaultQosFile(), "groundcell.participant", "bench-grounding"}) {
    instructions_ = bus_.Advertise(groundcell::topics::kInstruction);
    scenes_ = bus_.Advertise(groundcell::topics::kScene);
    Follow(groundcell::topics::kIntent, &Trace::intent_pub, intents_);
    Follow(groundcell::topics::kGrounded, &Trace::grounded_pub, grounded_);
    Follow(groundcell::topics::kFresh, &Trace::fresh_pub, fresh_);
    Follow(groundcell::topics::kProposal, &Trace::proposal_pub, proposals_);
    subs_.push_back(bus_.Subscribe(
        groundcell::topics::kProjected, [this](const groundcell::Projected& p, const groundcell::SampleInfo&) {
          Got(p.prov(), &Trace::projected_pub, &Trace::projected_recv, [this](Trace&) { ++projected_count_; });
        }));
    subs_.push_back(bus_.Subscribe(groundcell::topics::kVerdict,
                                   [this](const groundcell::GateVerdict& v, const groundcell::SampleInfo&) {
                                     Got(v.prov(), &Trace::verdict_pub, &Trace::verdict_recv, [&](Trace& t) {
                                       t.verdict_stage = v.stage();
                                       t.verdict = Verdict(v.stage(), v.outcome(), v.reason());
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
   * gc/instruction, the four gates after them gc/scene, and every output reaches us.
   */
  std::string Unmatched() {
    std::string out;
    auto need = [&](const std::string& what, int have, int want) {
      if (have >= want) return;
      out += (out.empty() ? "" : ", ") + what + " " + std::to_string(have) + "/" + std::to_string(want);
    };
    need("gc/instruction readers", instructions_.MatchedReaders(), 3);
    need("gc/scene readers", scenes_.MatchedReaders(), 4);
    const std::pair<const char*, int> writers[] = {{"gc/intent", 1},   {"gc/grounded", 1},  {"gc/fresh", 1},
                                                   {"gc/proposal", 1}, {"gc/projected", 1}, {"gc/verdict", 5}};
    for (size_t i = 0; i < std::size(writers); ++i) {
      need(std::string(writers[i].first) + " writers", subs_[i]->MatchedWriters(), writers[i].second);
    }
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

  /** Waits until `n` roots have a gc/projected record, or none came for `quiet`; returns how many have. */
  size_t AwaitProjected(size_t n, std::chrono::milliseconds quiet) {
    std::unique_lock<std::mutex> lock(mu_);
    for (size_t before = n; projected_count_ < n && projected_count_ != before;) {
      before = projected_count_;
      cv_.wait_for(lock, quiet, [&] { return projected_count_ >= n || projected_count_ != before; });
    }
    return projected_count_;
  }

  /** Keeps the records of `root` on the path (for the core baselines and the record sizes). */
  void Keep(uint64_t root) {
    std::lock_guard<std::mutex> lock(mu_);
    keep_ = root;
  }
  std::optional<groundcell::IntentRecord> KeptIntent(uint64_t root) { return Kept(root, intents_); }
  std::optional<groundcell::GroundedTask> KeptGrounded(uint64_t root) { return Kept(root, grounded_); }
  std::optional<groundcell::GroundedTask> KeptFresh(uint64_t root) { return Kept(root, fresh_); }
  std::optional<groundcell::Proposal> KeptProposal(uint64_t root) { return Kept(root, proposals_); }

  void Reset() {
    std::lock_guard<std::mutex> lock(mu_);
    traces_.clear();
    projected_count_ = 0;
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
  /** Follows a record of the path on `topic`: its stamp goes to the trace's `pub`, the kept root's into `kept`. */
  template <class T>
  void Follow(const groundcell::Topic<T>& topic, int64_t Trace::*pub, std::map<uint64_t, T>& kept) {
    subs_.push_back(bus_.Subscribe(topic, [this, pub, &kept](const T& r, const groundcell::SampleInfo&) {
      Got(r.prov(), pub, nullptr);
      KeepIf(r.prov().root_id(), r, kept);
    }));
  }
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
  std::vector<groundcell::Subscription> subs_;  // intent, grounded, fresh, proposal, projected, verdict
  std::mutex mu_;
  std::condition_variable cv_;
  std::map<uint64_t, Trace> traces_;
  uint64_t keep_ = 0;
  std::map<uint64_t, groundcell::IntentRecord> intents_;
  std::map<uint64_t, groundcell::GroundedTask> grounded_, fresh_;
  std::map<uint64_t, groundcell::Proposal> proposals_;
  size_t projected_count_ = 0, duplicates_ = 0, strays_ = 0;
};

/**
 * Waits until the client is matched, writes the snapshot, then probes the whole path with the
 * passing instruction until one comes back projected. Returns that probe's root, or an error.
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
    if (t.Complete() && t.projected_recv != 0) return in.id();
    last = t.Outcome() + (t.detail.empty() ? "" : ": " + t.detail);
  }
  error = "no probe passed all four gates within 15 s (last outcome: " + last + ")";
  return std::nullopt;
}

double Us(int64_t ns) {
  return static_cast<double>(ns) / 1000.0;
}

struct CoreResult {
  std::vector<double> us;
  std::string outcome;  // of the last call: "pass", or the verdict the gate would publish
};

std::string Outcome(const groundcell::grounding::GroundingDecision& d) {
  return d.pass ? "pass" : Verdict(groundcell::STAGE_GROUNDING, d.outcome, d.reason);
}
std::string Outcome(const groundcell::precondition::PreconditionDecision& d) {
  return d.pass ? "pass" : Verdict(groundcell::STAGE_PRECONDITION, d.outcome, d.reason);
}
std::string Outcome(const groundcell::geometry::GeometryDecision& d) {  // the gate rejects every failure
  return d.pass ? "pass" : Verdict(groundcell::STAGE_GEOMETRY, groundcell::OUTCOME_REJECT, d.reason);
}

/** `evaluate()` (a core's decision), `calls` times after warm-up, each call timed. */
template <class Evaluate>
CoreResult MeasureCore(int calls, const Evaluate& evaluate) {
  CoreResult r;
  r.us.reserve(static_cast<size_t>(calls));
  decltype(evaluate()) d;
  for (int i = 0; i < bench::kWarmup + calls; ++i) {
    const int64_t t0 = groundcell::MonotonicNowNs();
    d = evaluate();
    const int64_t t1 = groundcell::MonotonicNowNs();
    if (i >= bench::kWarmup) r.us.push_back(Us(t1 - t0));
  }
  r.outcome = Outcome(d);
  return r;
}

struct CaseResult {
  std::vector<double> upstream, end_to_end;      // us, in sample order
  std::array<std::vector<double>, kGates> hops;  // us, of each gate that judged the sample
  std::array<std::optional<CoreResult>, kGates> cores;
  size_t lost = 0, wrong = 0, refused_at_entry = 0;
  std::string seen;   // an unexpected outcome, for the report
  uint64_t kept = 0;  // root whose records the client kept
};

/** The gate whose verdict `c` expects, or kGates for a projection. */
int LastGate(const Case& c) {
  for (int g = 0; g < kGates; ++g) {
    if (std::string(c.expect).rfind(std::string(kGate[g].name) + ":", 0) == 0) return g;
  }
  return kGates;
}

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
    if (t0 == 0) {
      ++r.refused_at_entry;  // 100 instructions not yet acknowledged: "overloaded" at the entry, as `say` is told
      continue;
    }
    if (!t.Complete()) {
      ++r.lost;
      continue;
    }
    if (t.Outcome() != c.expect) {
      ++r.wrong;
      r.seen = t.Outcome();
      continue;
    }
    r.upstream.push_back(Us(t.intent_pub - t.instruction_pub));
    for (int g = 0; g < kGates; ++g) {
      if (const auto hop = Hop(t, g)) r.hops[g].push_back(Us(*hop));
    }
    r.end_to_end.push_back(Us((t.projected_recv != 0 ? t.projected_recv : t.verdict_recv) - t0));
  }
  return r;
}

struct Throughput {
  size_t sent = 0, write_failed = 0, projected = 0, verdicts = 0, duplicates = 0;
  std::array<size_t, std::size(kPath)> reached{};  // roots with each record of the path
  double send_s = 0, done_s = 0;
  std::string seen;  // a verdict instead of a projection, for the report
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
  client.AwaitProjected(t.sent, std::chrono::seconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let duplicates, if any, arrive
  t.send_s = run.seconds();
  t.duplicates = client.duplicates();
  int64_t last = run.start_ns;
  for (const auto& [root, tr] : client.traces()) {
    for (size_t k = 0; k < std::size(kPath); ++k) t.reached[k] += tr.*kPath[k] != 0;
    if (tr.verdict_recv != 0) {
      ++t.verdicts;
      t.seen = tr.verdict;
    }
    if (tr.projected_recv == 0) continue;
    ++t.projected;
    last = std::max(last, tr.projected_recv);
    if (tr.sent != 0) t.us.push_back(Us(tr.projected_recv - tr.sent));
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

std::string Fixed(const char* format, double v) {
  char b[48];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

int Usage() {
  std::fprintf(stderr,
               "usage: gc-bench-grounding [--samples N>=100] [--core-calls N>=100] [--rate 1..100000] [--seconds S>=1]"
               " [--domain 0..232] [--cell FILE] [--pass-text TEXT] [--param K=V (to every service)]...\n");
  return 2;
}

struct Options {
  int samples = 1000, core_calls = 2000, rate = 500, seconds = 5, domain = 88;
  std::string cell = groundcell::DefaultCellFile();
  std::vector<std::string> service_args;  // every service's extra arguments: --cell, each --param
  std::string pass_text = kPass.text;
};

/** The whole run, services started and stopped; its exit code. Throws on a failure to set up. */
int Run(const Options& o) {
  const std::string run_dir = "/tmp/gc-bench-grounding-" + std::to_string(::getpid());
  const int domain = o.domain, samples = o.samples, rate = o.rate, seconds = o.seconds;
  const std::string& cell_file = o.cell;
  int rc = 0;
  const groundcell::CellConfig cell = groundcell::LoadCell(cell_file);
  const groundcell::AssetLibrary assets = groundcell::LoadAssetLibrary(groundcell::DefaultAssetDir());
  groundcell::skills::SkillLibrary library =
      groundcell::skills::LoadSkillLibrary(groundcell::skills::DefaultSkillDir());
  groundcell::skills::TaskConfig task = groundcell::skills::LoadTask(groundcell::skills::DefaultTaskFile(), library);
  const groundcell::grounding::GroundingCore grounding(cell, assets);
  const groundcell::geometry::GeometryCore geometry(cell, assets, library);
  const groundcell::precondition::PreconditionCore precondition(cell, assets, std::move(library), std::move(task));
  const groundcell::SceneSnapshot snap =
      bench::CellSnapshot(cell, Session(), 0xbe9c0000u + static_cast<uint32_t>(::getpid() & 0xffff));

  std::printf(
      "# grounding latency\n\n"
      "client -> language_proposer -> schema_gate -> grounding_gate -> freshness_gate -> precondition_gate ->\n"
      "geometry_gate -> client, real processes, QoS %s, domain %d, cell %s;\n"
      "%d samples per case after %d warm-up, one at a time; baselines in this run: raw Fast DDS one-hop\n"
      "ping-pongs (profile 'bench') of records of a GroundedTask's and of a Proposal's serialized size,\n"
      "and GroundingCore::Ground, PreconditionCore::Evaluate and GeometryCore::Evaluate in process on the\n"
      "same intent, fresh task or proposal and the same snapshot (%d calls each).\n\n",
      groundcell::DefaultQosFile().c_str(), domain, cell_file.c_str(), samples, bench::kWarmup, o.core_calls);

  for (const Case* c : kCases) std::printf("- %s: \"%s\" (expect %s)\n", c->label, c->text, c->expect);
  std::printf("\n");
  bench::ServiceProcesses services(
      {"language_proposer", "schema_gate", "grounding_gate", "freshness_gate", "precondition_gate", "geometry_gate"},
      domain, run_dir, o.service_args);
  Client client(domain);
  std::string error;
  const auto probe = WaitReady(client, services, snap, error);
  if (!probe) {
    std::fprintf(stderr, "gc-bench-grounding: %s\n", error.c_str());
    services.PrintOutput(stderr);
    return 1;
  }
  const auto probe_task = client.KeptGrounded(*probe);
  const auto probe_proposal = client.KeptProposal(*probe);
  const size_t task_bytes = probe_task ? bench::SerializedBytes<groundcell::GroundedTaskPubSubType>(*probe_task) : 0;
  const size_t proposal_bytes =
      probe_proposal ? bench::SerializedBytes<groundcell::ProposalPubSubType>(*probe_proposal) : 0;
  if (task_bytes == 0 || proposal_bytes == 0) {
    std::fprintf(stderr, "gc-bench-grounding: no GroundedTask and Proposal of the probe to size the baselines\n");
    return 1;
  }

  std::string goals, skills;
  for (const auto& g : probe_task->goals()) goals += (goals.empty() ? "" : ", ") + g.text().to_string();
  for (const auto& s : probe_proposal->skills()) {
    skills += (skills.empty() ? "" : ", ") + s.skill().to_string() + "@" + s.version().to_string();
  }
  std::printf("the passing instruction grounds to: %s (inst-1 is the bracket at base y = +0.15)\n", goals.c_str());
  std::printf("and is proposed as: %s\n\n", skills.c_str());

  // baselines first, services idle but running (the same machine state as the gate runs after it)
  const std::vector<double> raws[] = {
      bench::Measure("raw", bench::MakeRawPingPong, domain, bench::PayloadFor(task_bytes), samples),
      bench::Measure("raw", bench::MakeRawPingPong, domain, bench::PayloadFor(proposal_bytes), samples)};
  if (raws[0].empty() || raws[1].empty()) {
    std::fprintf(stderr, "gc-bench-grounding: the raw ping-pong gave no samples\n");
    return 1;
  }
  const size_t raw_bytes[] = {task_bytes, proposal_bytes};
  const char* const raw_of_what[] = {"a GroundedTask's", "a Proposal's"};
  const int raw_of[kGates] = {0, -1, 1, -1};  // the raw baseline each gate's hop is set against

  std::map<std::string, CaseResult> results;
  for (const Case* c : kCases) {
    CaseResult& r = results[c->label] = MeasureCase(client, *c, samples);
    if (const auto intent = client.KeptIntent(r.kept)) {
      r.cores[kGrounding] = MeasureCore(o.core_calls, [&] { return grounding.Ground({&*intent, &snap, kSaidAt, 0}); });
    }
    if (const auto fresh = client.KeptFresh(r.kept)) {
      r.cores[kPrecondition] = MeasureCore(o.core_calls, [&] {
        return precondition.Evaluate({&*fresh, &snap, kSaidAt});
      });
    }
    if (const auto proposal = client.KeptProposal(r.kept)) {
      r.cores[kGeometry] = MeasureCore(o.core_calls, [&] { return geometry.Evaluate(*proposal, snap); });
    }
  }

  std::printf("## latency (us)\n\n");
  std::printf("| case | outcome | measure | n | p50 | p95 | p99 | max | lost | wrong |\n");
  std::printf("|---|---|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int b = 0; b < 2; ++b) {
    Row("baseline", "-",
        "raw Fast DDS one hop, BenchRecord of " + std::to_string(raw_bytes[b]) + " B (" + raw_of_what[b] + " size)",
        raws[b], "-", "-");
  }
  for (const Case* c : kCases) {
    const CaseResult& r = results[c->label];
    const std::string lost = std::to_string(r.lost), wrong = std::to_string(r.wrong);
    const int last = LastGate(*c);
    Row(c->label, c->expect, "instruction -> intent (proposer + schema, 2 hops)", r.upstream, lost, wrong);
    for (int g = 0; g < kGates && g <= last; ++g) {
      Row(c->label, c->expect,
          std::string(kGate[g].name) + " hop (" + kGate[g].in + " -> " + (g == last ? "verdict" : kGate[g].out) + ")",
          r.hops[g], lost, wrong);
    }
    Row(c->label, c->expect,
        last == kGates ? "end to end (write -> gc/projected received)" : "end to end (write -> gc/verdict received)",
        r.end_to_end, lost, wrong);
    for (int g = 0; g < kGates; ++g) {
      if (r.cores[g] && kGate[g].core != nullptr) {
        Row(c->label, r.cores[g]->outcome, std::string(kGate[g].core) + " in process", r.cores[g]->us, "-", "-");
      }
    }
  }
  for (const Case* c : kCases) {
    const CaseResult& r = results[c->label];
    if (r.wrong != 0) std::printf("\n%s: unexpected outcome seen: %s", c->label, r.seen.c_str());
    if (r.refused_at_entry != 0) std::printf("\n%s: %zu refused at the entry (not lost)\n", c->label, r.refused_at_entry);
    if (r.lost != 0 || r.wrong != 0 || r.hops[kGrounding].empty()) rc = 1;
    // a gate before the case's last passes it; the last gives the case's outcome
    const int last = LastGate(*c);
    for (int g = 0; g < kGates && g <= last; ++g) {
      if (kGate[g].core == nullptr) continue;
      const std::string want = g == last ? c->expect : "pass";
      if (!r.cores[g]) {
        std::printf("\n%s: no %s record kept, no %s baseline", c->label, kGate[g].in, kGate[g].core);
        rc = 1;
      } else if (r.cores[g]->outcome != want) {
        std::printf("\n%s: %s decided %s, expected %s", c->label, kGate[g].core, r.cores[g]->outcome.c_str(),
                    want.c_str());
        rc = 1;
      }
    }
  }

  // ratios of each hop with a raw baseline and a core, and the JSON of every figure
  std::string json_cases;
  std::printf("\n## ratios\n\n");
  std::printf(
      "| case | hop | raw baseline | hop p50 / raw p50 | hop p50 - core p50 (us, transport + serialization + "
      "node) | (hop p50 - core p50) / raw p50 |\n");
  std::printf("|---|---|---|---:|---:|---:|\n");
  for (const Case* c : kCases) {
    const CaseResult& r = results[c->label];
    std::string json = "\"" + std::string(c->label) + "\":{\"expect\":\"" + c->expect +
                       "\",\"lost\":" + std::to_string(r.lost) + ",\"wrong\":" + std::to_string(r.wrong) +
                       ",\"refused_at_entry\":" + std::to_string(r.refused_at_entry) +
                       ",\"upstream_us\":" + bench::StatsJson(r.upstream) + ",\"end_to_end_us\":" + bench::StatsJson(r.end_to_end);
    std::string json_ratios;
    for (int g = 0; g < kGates; ++g) {
      if (!r.hops[g].empty()) json += ",\"" + std::string(kGate[g].name) + "_hop_us\":" + bench::StatsJson(r.hops[g]);
      if (r.cores[g]) json += ",\"" + std::string(kGate[g].name) + "_core_us\":" + bench::StatsJson(r.cores[g]->us);
      if (raw_of[g] < 0 || r.hops[g].empty() || !r.cores[g]) continue;
      const double hop = bench::Summarize(r.hops[g]).p50, core = bench::Summarize(r.cores[g]->us).p50;
      const double raw = bench::Summarize(raws[raw_of[g]]).p50;
      std::printf("| %s | %s | %zu B | %.2f | %.1f | %.2f |\n", c->label, kGate[g].name, raw_bytes[raw_of[g]],
                  hop / raw, hop - core, (hop - core) / raw);
      json_ratios += std::string(json_ratios.empty() ? "" : ",") + "\"" + kGate[g].name +
                     "\":{\"hop_over_raw_p50\":" + Fixed("%.3f", hop / raw) +
                     ",\"added_us_p50\":" + Fixed("%.1f", hop - core) +
                     ",\"added_over_raw_p50\":" + Fixed("%.3f", (hop - core) / raw) + "}";
    }
    json_cases += (json_cases.empty() ? "" : ",") + json + ",\"ratios\":{" + json_ratios + "}}";
  }

  std::printf("\n## geometry gate (ms): IK + collision + OMPL, target p95 <= %.0f ms\n\n", kGeometryTargetP95Ms);
  std::printf("| case | hop p50 | hop p95 | core p50 | core p95 | hop p95 met | core p95 met |\n");
  std::printf("|---|---:|---:|---:|---:|---|---|\n");
  bool hop_met = true, core_met = true;
  for (const Case* c : kCases) {
    const CaseResult& r = results[c->label];
    if (r.hops[kGeometry].empty() || !r.cores[kGeometry]) continue;
    const bench::Stats h = bench::Summarize(r.hops[kGeometry]), k = bench::Summarize(r.cores[kGeometry]->us);
    const bool hm = h.p95 / 1000 <= kGeometryTargetP95Ms, km = k.p95 / 1000 <= kGeometryTargetP95Ms;
    hop_met = hop_met && hm;
    core_met = core_met && km;
    std::printf("| %s | %.2f | %.2f | %.2f | %.2f | %s | %s |\n", c->label, h.p50 / 1000, h.p95 / 1000, k.p50 / 1000,
                k.p95 / 1000, hm ? "yes" : "NO", km ? "yes" : "NO");
  }

  const Throughput t = Sustained(client, rate, seconds);
  const size_t lost = t.sent - t.projected;
  std::printf("\n## sustained: %d passing instructions/s for %d s, paced\n\n", rate, seconds);
  std::printf(
      "| offered/s | sent | write failures | reached intent/grounded/fresh/proposal | gc/projected outcomes | "
      "achieved/s | lost | verdicts instead | duplicates | e2e p50 us | e2e p99 us | e2e max us |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  const bench::Stats sl = t.us.empty() ? bench::Stats{0, 0, 0, 0} : bench::Summarize(t.us);
  const double offered = static_cast<double>(t.sent) / t.send_s;
  const double achieved = t.done_s > 0 ? static_cast<double>(t.projected) / t.done_s : 0.0;
  std::printf("| %.1f | %zu | %zu | %zu/%zu/%zu/%zu | %zu | %.1f | %zu | %zu | %zu | %.1f | %.1f | %.1f |\n", offered,
              t.sent, t.write_failed, t.reached[1], t.reached[2], t.reached[3], t.reached[4], t.projected, achieved,
              lost, t.verdicts, t.duplicates, sl.p50, sl.p99, sl.max);
  if (t.verdicts != 0) std::printf("\nverdict seen instead of a projection: %s\n", t.seen.c_str());
  if (lost != 0 || t.write_failed != 0) {
    std::printf("\nsustained: %zu outcomes lost (must be 0)\n", lost);
    rc = 1;
  }
  if (auto dead = services.Dead()) {
    std::fprintf(stderr, "gc-bench-grounding: %s exited during the run\n", dead->c_str());
    rc = 1;
  }

  std::printf(
      "\n{\"bench\":\"grounding\",\"samples\":%d,\"raw_us\":{\"grounded_task\":{\"bytes\":%zu,\"stats\":%s},"
      "\"proposal\":{\"bytes\":%zu,\"stats\":%s}},\"cases\":{%s},\"geometry_target_p95_ms\":%.0f,"
      "\"geometry_hop_target_met\":%s,\"geometry_core_target_met\":%s,\"sustained\":{\"offered_per_s\":%.1f,"
      "\"sent\":%zu,\"write_failures\":%zu,\"projected\":%zu,\"achieved_per_s\":%.1f,\"lost\":%zu,\"verdicts\":%zu,"
      "\"duplicates\":%zu,\"end_to_end_us\":%s},\"ok\":%s}\n",
      samples, task_bytes, bench::StatsJson(raws[0]).c_str(), proposal_bytes, bench::StatsJson(raws[1]).c_str(), json_cases.c_str(),
      kGeometryTargetP95Ms, hop_met ? "true" : "false", core_met ? "true" : "false", offered, t.sent, t.write_failed,
      t.projected, achieved, lost, t.verdicts, t.duplicates, bench::StatsJson(t.us).c_str(), rc == 0 ? "true" : "false");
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
  std::vector<std::string> params;  // --param K=V: handed to every service
  if (argc % 2 == 0) return Usage();
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--echo") {  // the raw ping-pong's echo process (bench/pingpong.hpp): --echo raw --domain D
      if (i + 3 < argc && std::string(argv[i + 2]) == "--domain") o.domain = std::atoi(argv[i + 3]);
      return bench::RunEcho(bench::MakeRawPingPong, o.domain);
    }
    if (k == "--param") {
      params.push_back(argv[i + 1]);
    } else if (auto n = ints.find(k); n != ints.end()) {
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
  o.service_args = {"--cell", o.cell};
  for (const std::string& p : params) {
    if (p.find('=') == std::string::npos) return Usage();
    o.service_args.push_back("--param");
    o.service_args.push_back(p);
  }
  try {
    return Run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gc-bench-grounding: %s\n", e.what());
    return 1;
  }
}
