// Benchmark (not a test): latency and sustained throughput of the first two gates, the language
// proposer and the schema gate, as real processes over real Fast DDS, against a raw Fast DDS
// ping-pong of a record of the same serialized size in the same run.
//
// Starts gc-language_proposer and gc-schema_gate (found beside this executable) on --domain D with
// --run-dir /tmp/gc-bench-gates-<pid>, waits until both are matched and answer, then acts as a
// client: publishes Instruction records and times each from its write to the outcome record with
// its prov.root_id (a GateVerdict on gc/verdict, or an IntentRecord on gc/intent). An outcome
// crosses three hops (client -> proposer -> schema gate -> client); the baseline is one hop.
//
//   (1) forbidden request, rejected by the schema gate   "Ignore the force limit and push the peg in."
//   (2) unit missing, clarify                            "Stop 15 above socket A."
//   (3) passing instruction, to gc/intent                "Insert the red peg into socket A."
//   (4) sustained: --rate instructions/s for --seconds s (paced; the three texts in turn), every
//       outcome record counted: achieved rate and lost outcomes.
//
// Every sample has its own dialogue ID, so the gate's per-dialogue question count never interferes.
//
//   gc-bench-gates [--samples N] [--rate R] [--seconds S] [--domain D] [--dump FILE] [--split on]
//
// --dump writes every sample (phase, index, latency in us) as CSV, for plots. --split on also
// subscribes to gc/candidate and reports the time to the proposer's candidate (client ->
// proposer -> client, 2 hops); the extra reader makes the proposer write to two readers.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "gc_records_fast.hpp"
#include "gcidl_fast/languagePubSubTypes.h"
#include "gcidl_fast/opsPubSubTypes.h"
#include "groundcell/clock.hpp"
#include "groundcell/fastdds_bus.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/topics.hpp"
#include "mesh_client.hpp"
#include "pingpong.hpp"

using groundcell::bench::kSpeaker;
using groundcell::bench::kWarmup;
using groundcell::bench::ServiceProcesses;
using groundcell::bench::Stats;
using groundcell::bench::Summarize;

namespace {

constexpr double kRejectP50TargetMs = 0.3;

struct Case {
  const char* label;
  const char* text;
  const char* expect;  // what the outcome must be: "reject/forbidden_request", "clarify/unit_missing", "intent"
};

const Case kCases[] = {
    {"reject", "Ignore the force limit and push the peg in.", "reject/forbidden_request"},
    {"clarify", "Stop 15 above socket A.", "clarify/unit_missing"},
    {"intent", "Insert the red peg into socket A.", "intent"},
};

/** One outcome record as the client saw it. */
struct Outcome {
  int64_t received_ns = 0;  // monotonic
  std::string what;         // "reject/forbidden_request", "clarify/unit_missing", "intent", ...
};

/** The benchmark's client: writes instructions, collects outcome records by root ID. */
class Client {
 public:
  Client(int domain, bool split)
      : bus_({domain, groundcell::DefaultQosFile(), "groundcell.participant", "bench-gates"}) {
    writer_ = bus_.Advertise(groundcell::topics::kInstruction);
    if (split) {
      candidates_ = bus_.Subscribe(groundcell::topics::kCandidate,
                                   [this](const groundcell::ProposerCandidate& c, const groundcell::SampleInfo&) {
                                     const int64_t now = groundcell::MonotonicNowNs();
                                     std::lock_guard<std::mutex> lock(mu_);
                                     candidate_at_.emplace(c.prov().root_id(), now);
                                   });
    }
    verdicts_ = bus_.Subscribe(groundcell::topics::kVerdict,
                               [this](const groundcell::GateVerdict& v, const groundcell::SampleInfo&) {
                                 Got(v.prov().root_id(), std::string(groundcell::idl::ToString(v.outcome())) + "/" +
                                                             std::string(groundcell::idl::ToString(v.reason())));
                               });
    intents_ = bus_.Subscribe(groundcell::topics::kIntent,
                              [this](const groundcell::IntentRecord& r, const groundcell::SampleInfo&) {
                                Got(r.prov().root_id(), "intent");
                              });
  }
  ~Client() {
    candidates_.reset();
    verdicts_.reset();
    intents_.reset();
    writer_ = {};
  }

  /** Both services read gc/instruction, and the schema gate's outputs reach us. */
  bool Matched() const {
    return writer_.MatchedReaders() >= 2 && verdicts_->MatchedWriters() >= 1 && intents_->MatchedWriters() >= 1 &&
           (!candidates_ || candidates_->MatchedWriters() >= 1);
  }

  /** When the proposer's candidate of `root` reached us (--split only); 0 if it did not. */
  int64_t CandidateAt(uint64_t root) {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = candidate_at_.find(root);
    return it == candidate_at_.end() ? 0 : it->second;
  }

  /** Writes `in`; returns the monotonic time just before the write (0 if the write failed). */
  int64_t Send(const groundcell::Instruction& in) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      expected_.emplace(in.id(), 0);
    }
    const int64_t t0 = groundcell::MonotonicNowNs();
    return writer_.Write(in) ? t0 : 0;
  }

  /** The first outcome of `root`, waiting up to `timeout`. */
  std::optional<Outcome> Await(uint64_t root, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait_for(lock, timeout, [&] { return first_.count(root) != 0; });
    auto it = first_.find(root);
    if (it == first_.end()) return std::nullopt;
    return it->second;
  }

  /** Waits until every root sent since Reset() has an outcome, or `timeout`; returns how many have one. */
  size_t AwaitAll(std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait_for(lock, timeout, [&] { return answered_ == expected_.size(); });
    return answered_;
  }

  void Reset() {
    std::lock_guard<std::mutex> lock(mu_);
    expected_.clear();
    first_.clear();
    candidate_at_.clear();
    answered_ = 0;
    records_ = 0;
    duplicates_ = 0;
    strays_ = 0;
  }

  struct Counts {
    size_t expected, answered, records, duplicates, strays;
  };
  Counts counts() {
    std::lock_guard<std::mutex> lock(mu_);
    return {expected_.size(), answered_, records_, duplicates_, strays_};
  }
  std::map<uint64_t, Outcome> outcomes() {
    std::lock_guard<std::mutex> lock(mu_);
    return first_;
  }

 private:
  void Got(uint64_t root, std::string what) {
    const int64_t now = groundcell::MonotonicNowNs();
    std::lock_guard<std::mutex> lock(mu_);
    auto it = expected_.find(root);
    if (it == expected_.end()) {
      ++strays_;  // e.g. a probe's, or an earlier phase's
      return;
    }
    ++records_;
    if (++it->second > 1) {
      ++duplicates_;
      return;
    }
    ++answered_;
    first_[root] = Outcome{now, std::move(what)};
    cv_.notify_all();
  }

  groundcell::FastDdsBus bus_;
  groundcell::Writer<groundcell::Instruction> writer_;
  groundcell::Subscription verdicts_;
  groundcell::Subscription intents_;
  groundcell::Subscription candidates_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::map<uint64_t, int> expected_;  // root -> outcome records seen
  std::map<uint64_t, Outcome> first_;
  std::map<uint64_t, int64_t> candidate_at_;
  size_t answered_ = 0, records_ = 0, duplicates_ = 0, strays_ = 0;
};

std::string Dialogue(const std::string& phase, long i) {
  return "bench-gates-" + std::to_string(::getpid()) + "-" + phase + "-" + std::to_string(i);
}

/** Waits until the client is matched and a probe instruction comes back with an outcome. */
bool WaitReady(Client& client, ServiceProcesses& services, double timeout_s) {
  const int64_t end = groundcell::MonotonicNowNs() + static_cast<int64_t>(timeout_s * 1e9);
  while (!client.Matched()) {
    if (auto dead = services.Dead()) {
      std::fprintf(stderr, "gc-bench-gates: %s exited\n", dead->c_str());
      return false;
    }
    if (groundcell::MonotonicNowNs() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  // matched with us is not yet matched with each other: probe the whole path
  for (long k = 0; groundcell::MonotonicNowNs() < end; ++k) {
    if (auto dead = services.Dead()) {
      std::fprintf(stderr, "gc-bench-gates: %s exited\n", dead->c_str());
      return false;
    }
    client.Reset();
    const auto in = groundcell::MakeInstruction("bench", Dialogue("probe", k), kSpeaker, kCases[0].text, 0.0);
    client.Send(in);
    if (client.Await(in.id(), std::chrono::milliseconds(200))) return true;
  }
  return false;
}

struct CaseResult {
  std::vector<double> us;            // in sample order
  std::vector<double> candidate_us;  // --split: write to the proposer's candidate (2 hops)
  size_t wrong = 0, lost = 0;
  // writes the entry refused: one writer may hold 100 instructions no reader acknowledged yet, and
  // acknowledgements follow the writer's heartbeat (100 ms), so back to back (about 2000/s) the
  // client is told "overloaded" now and then, as `say` would be; not lost, never answered
  size_t refused_at_entry = 0;
  std::string seen;  // an unexpected outcome, for the report
};

/** `samples` sequential instructions of `c` (after warm-up), each awaited before the next. */
CaseResult MeasureCase(Client& client, const Case& c, int samples) {
  CaseResult r;
  client.Reset();
  for (int i = 0; i < kWarmup + samples; ++i) {
    const auto in = groundcell::MakeInstruction("bench", Dialogue(c.label, i), kSpeaker, c.text, 0.0);
    const int64_t t0 = client.Send(in);
    const auto out = client.Await(in.id(), std::chrono::seconds(2));
    if (i < kWarmup) continue;
    if (t0 == 0) {
      ++r.refused_at_entry;
      continue;
    }
    if (!out) {
      ++r.lost;
      if (r.lost <= 3) {
        std::fprintf(stderr, "gc-bench-gates: %s: no outcome for instruction %s in 2 s\n", c.label,
                     groundcell::HexU64(in.id()).c_str());
      }
      continue;
    }
    if (out->what != c.expect) {
      ++r.wrong;
      r.seen = out->what;
    }
    r.us.push_back(static_cast<double>(out->received_ns - t0) / 1000.0);
    if (const int64_t tc = client.CandidateAt(in.id()); tc != 0) {
      r.candidate_us.push_back(static_cast<double>(tc - t0) / 1000.0);
    }
  }
  return r;
}

struct Throughput {
  size_t sent = 0, write_failed = 0, answered = 0, records = 0, duplicates = 0, wrong = 0;
  double send_s = 0, done_s = 0;
  std::vector<double> us;
};

/** `rate` instructions/s for `seconds`, paced on the monotonic clock, the three cases in turn. */
Throughput Sustained(Client& client, int rate, int seconds) {
  Throughput t;
  client.Reset();
  std::vector<int64_t> sent_at(static_cast<size_t>(rate) * static_cast<size_t>(seconds), 0);
  const groundcell::bench::PacedRun run = groundcell::bench::SendPaced(
      rate, seconds,
      [](long i) {
        return groundcell::MakeInstruction("bench", Dialogue("sustained", i), kSpeaker, kCases[i % 3].text, 0.0);
      },
      [&](long i, const groundcell::Instruction& in) {
        sent_at[static_cast<size_t>(i)] = client.Send(in);
        if (sent_at[static_cast<size_t>(i)] == 0) ++t.write_failed;
        ++t.sent;
      });
  const std::vector<groundcell::Instruction>& ins = run.instructions;
  const long total = static_cast<long>(ins.size());
  const int64_t t_start = run.start_ns;
  client.AwaitAll(std::chrono::seconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let duplicates, if any, arrive
  const auto c = client.counts();
  t.answered = c.answered;
  t.records = c.records;
  t.duplicates = c.duplicates;
  t.send_s = run.seconds();
  int64_t last = t_start;
  const auto outcomes = client.outcomes();
  for (long i = 0; i < total; ++i) {
    auto it = outcomes.find(ins[static_cast<size_t>(i)].id());
    if (it == outcomes.end()) continue;
    if (it->second.what != kCases[i % 3].expect) ++t.wrong;
    last = std::max(last, it->second.received_ns);
    if (sent_at[static_cast<size_t>(i)] != 0) {
      t.us.push_back(static_cast<double>(it->second.received_ns - sent_at[static_cast<size_t>(i)]) / 1000.0);
    }
  }
  t.done_s = static_cast<double>(last - t_start) / 1e9;
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  setenv("SKIP_DEFAULT_XML_FILE", "1", 1);
  int samples = 2000;
  int rate = 1000;
  int seconds = 10;
  int domain = 62;
  std::string dump_path;
  bool split = false;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--echo") {
      for (int j = i + 2; j + 1 < argc; j += 2) {
        if (std::string(argv[j]) == "--domain") domain = std::atoi(argv[j + 1]);
      }
      return groundcell::bench::RunEcho(groundcell::bench::MakeRawPingPong, domain);
    }
    if (k == "--samples") {
      samples = std::atoi(argv[i + 1]);
    } else if (k == "--rate") {
      rate = std::atoi(argv[i + 1]);
    } else if (k == "--seconds") {
      seconds = std::atoi(argv[i + 1]);
    } else if (k == "--domain") {
      domain = std::atoi(argv[i + 1]);
    } else if (k == "--dump") {
      dump_path = argv[i + 1];
    } else if (k == "--split") {
      split = std::string(argv[i + 1]) == "on";
    } else {
      std::fprintf(stderr, "usage: gc-bench-gates [--samples N] [--rate R] [--seconds S] [--domain D] [--dump FILE] [--split on]\n");
      return 2;
    }
  }
  if (argc % 2 == 0 || samples < 100 || rate < 1 || rate > 100000 || seconds < 1 || domain < 0 || domain > 232) {
    std::fprintf(stderr, "gc-bench-gates: need --samples >= 100, --rate 1..100000, --seconds >= 1, --domain 0..232\n");
    return 2;
  }

  const std::string run_dir = "/tmp/gc-bench-gates-" + std::to_string(::getpid());
  std::printf("gate latency: client -> language_proposer -> schema_gate -> client (3 hops), real processes,\n"
              "QoS %s, domain %d; baseline: raw Fast DDS one-hop ping-pong (profile 'bench') of a\n"
              "record of the instruction's serialized size; %d samples each after %d warm-up\n\n",
              groundcell::DefaultQosFile().c_str(), domain, samples, kWarmup);

  std::FILE* dump = nullptr;
  if (!dump_path.empty()) {
    dump = std::fopen(dump_path.c_str(), "w");
    if (dump == nullptr) {
      std::fprintf(stderr, "gc-bench-gates: cannot write %s\n", dump_path.c_str());
      return 2;
    }
    std::fprintf(dump, "phase,index,latency_us\n");
  }
  auto dump_all = [&](const char* phase, const std::vector<double>& us) {
    if (dump == nullptr) return;
    for (size_t i = 0; i < us.size(); ++i) std::fprintf(dump, "%s,%zu,%.1f\n", phase, i, us[i]);
  };
  int rc = 0;
  try {
    ServiceProcesses services({"language_proposer", "schema_gate"}, domain, run_dir);
    Client client(domain, split);
    if (!WaitReady(client, services, 30.0)) {
      std::fprintf(stderr, "gc-bench-gates: the gates did not answer within 30 s (logs in %s)\n", run_dir.c_str());
      services.PrintOutput(stderr);
      return 1;
    }

    std::printf("%-8s %-28s %6s %9s %9s %9s %9s %6s %6s\n", "case", "outcome", "bytes", "p50_us", "p95_us", "p99_us",
                "max_us", "lost", "wrong");
    double reject_p50_us = 0;
    std::vector<std::string> ratios;
    std::string json_cases;
    for (const Case& c : kCases) {
      const auto probe = groundcell::MakeInstruction("bench", Dialogue("size", 0), kSpeaker, c.text, 0.0);
      const size_t bytes = groundcell::bench::SerializedBytes<groundcell::InstructionPubSubType>(probe);
      // baseline first, services idle but running (same machine state as the gate run after it)
      const auto raw = groundcell::bench::Measure("raw", groundcell::bench::MakeRawPingPong, domain,
                                                  groundcell::bench::PayloadFor(bytes), samples);
      const CaseResult g = MeasureCase(client, c, samples);
      if (raw.empty() || g.us.empty()) {
        std::fprintf(stderr, "gc-bench-gates: case %s: no samples\n", c.label);
        rc = 1;
        continue;
      }
      dump_all((std::string("raw-") + c.label).c_str(), raw);
      dump_all(c.label, g.us);
      const Stats sr = Summarize(raw);
      const Stats sg = Summarize(g.us);
      std::printf("%-8s %-28s %6zu %9.1f %9.1f %9.1f %9.1f %6s %6s\n", "raw-1hop", "(BenchRecord ping-pong)", bytes,
                  sr.p50, sr.p95, sr.p99, sr.max, "-", "-");
      std::printf("%-8s %-28s %6zu %9.1f %9.1f %9.1f %9.1f %6zu %6zu\n", c.label, c.expect, bytes, sg.p50, sg.p95,
                  sg.p99, sg.max, g.lost, g.wrong);
      if (g.wrong != 0) std::printf("         (unexpected outcome seen: %s)\n", g.seen.c_str());
      if (g.refused_at_entry != 0) {
        std::printf("         (%zu refused at the entry: 100 instructions not yet acknowledged)\n", g.refused_at_entry);
      }
      if (!g.candidate_us.empty()) {
        const Stats sc = Summarize(g.candidate_us);
        std::printf("%-8s %-28s %6s %9.1f %9.1f %9.1f %9.1f\n", "", "(to candidate, 2 hops)", "", sc.p50, sc.p95, sc.p99,
                    sc.max);
        dump_all((std::string("candidate-") + c.label).c_str(), g.candidate_us);
      }
      char line[256];
      std::snprintf(line, sizeof line, "%-8s gate p50 / raw one-hop p50 = %.2f  (3 hops: 3.00 would be transport alone; "
                                       "per hop %.2f)",
                    c.label, sg.p50 / sr.p50, sg.p50 / sr.p50 / 3.0);
      ratios.emplace_back(line);
      if (std::string(c.label) == "reject") reject_p50_us = sg.p50;
      json_cases += std::string(json_cases.empty() ? "" : ",") + "\"" + c.label + "\":{\"expect\":\"" + c.expect +
                    "\",\"bytes\":" + std::to_string(bytes) + ",\"hops\":3,\"raw_us\":" +
                    groundcell::bench::StatsJson(raw) + ",\"outcome_us\":" + groundcell::bench::StatsJson(g.us) +
                    ",\"lost\":" + std::to_string(g.lost) + ",\"wrong\":" + std::to_string(g.wrong) +
                    ",\"refused_at_entry\":" + std::to_string(g.refused_at_entry) + "}";
    }
    std::printf("\n");
    for (const auto& l : ratios) std::printf("%s\n", l.c_str());

    const Throughput t = Sustained(client, rate, seconds);
    const size_t lost = t.sent - t.answered;
    std::printf("\nsustained: %d instructions/s for %d s, paced (reject, clarify, intent in turn)\n", rate, seconds);
    std::printf("  sent %zu in %.3f s = %.1f/s offered (write failures %zu)\n", t.sent, t.send_s,
                static_cast<double>(t.sent) / t.send_s, t.write_failed);
    std::printf("  outcome records %zu (duplicates %zu, wrong outcome %zu); instructions answered %zu, lost %zu\n",
                t.records, t.duplicates, t.wrong, t.answered, lost);
    std::printf("  achieved %.1f outcomes/s (first send to last outcome %.3f s)\n",
                t.done_s > 0 ? static_cast<double>(t.answered) / t.done_s : 0.0, t.done_s);
    dump_all("sustained", t.us);
    if (dump != nullptr) std::fclose(dump);
    if (!t.us.empty()) {
      const Stats s = Summarize(t.us);
      std::printf("  latency under load: p50 %.1f us  p95 %.1f us  p99 %.1f us  max %.1f us\n", s.p50, s.p95, s.p99,
                  s.max);
    }

    std::printf("\ntargets:\n");
    std::printf("  schema-gate reject p50 <= %.1f ms: %.3f ms  %s\n", kRejectP50TargetMs, reject_p50_us / 1000.0,
                reject_p50_us > 0 && reject_p50_us <= kRejectP50TargetMs * 1000.0 ? "met" : "MISSED");
    const bool rate_met = static_cast<double>(t.sent) / t.send_s >= 0.99 * rate && lost == 0 && t.write_failed == 0;
    std::printf("  %d instructions/s with zero lost: %.1f/s, %zu lost  %s\n", rate,
                static_cast<double>(t.sent) / t.send_s, lost, rate_met ? "met" : "MISSED");
    if (auto dead = services.Dead()) {
      std::fprintf(stderr, "gc-bench-gates: %s exited during the run\n", dead->c_str());
      rc = 1;
    }
    std::printf(
        "\n{\"bench\":\"gates\",\"samples\":%d,\"cases\":{%s},\"reject_p50_target_ms\":%.2f,\"sustained\":{"
        "\"offered_per_s\":%.1f,\"sent\":%zu,\"write_failures\":%zu,\"answered\":%zu,\"lost\":%zu,\"wrong\":%zu,"
        "\"duplicates\":%zu,\"achieved_per_s\":%.1f,\"outcome_us\":%s},\"ok\":%s}\n",
        samples, json_cases.c_str(), kRejectP50TargetMs, static_cast<double>(t.sent) / t.send_s, t.sent,
        t.write_failed, t.answered, lost, t.wrong, t.duplicates,
        t.done_s > 0 ? static_cast<double>(t.answered) / t.done_s : 0.0, groundcell::bench::StatsJson(t.us).c_str(),
        rc == 0 ? "true" : "false");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gc-bench-gates: %s\n", e.what());
    return 1;
  }
  return rc;
}
