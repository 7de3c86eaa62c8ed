// Benchmark (not a test): the approval hop and the whole chain, instruction -> evaluation, with
// the scripted console deciding at once, against raw one-hop Fast DDS ping-pongs of the same
// record sizes measured in the same run.
//
// The whole mesh as `groundcell up` runs it (every gate, the approval gate, the controller stub and
// the evaluator). The bench is the operator and a live camera (bench/mesh_operator.hpp: the cell's
// scene observed again every 200 ms), runs the scripted console of `groundcell run`
// (tools/console/scripted_console: its own participant, approving as soon as a request arrives),
// and observes every stage from its own participant. One instruction at a time, each its own
// dialogue ("Insert the left blue bracket into socket A from the robot base viewpoint."), so
// nothing queues. Per instruction, from the observer's receive times (one clock, one machine):
//
//   said -> projected          the proposer and five gates (the chain of issue 16)
//   projected -> request       the approval hop: the gate composes the request, hashes the
//                              projection and draws its picture, one DDS hop
//   request -> decision        the scripted console, in this process (no person)
//   decision -> sent           the decision hop: the gate judges the decision and re-checks the
//                              evidence, one DDS hop
//   sent -> executed           the controller stub simulating the chain (accepted, per step, executed)
//   executed -> evaluation     the evaluator (Cyclone DDS) walking the lineage
//   said -> evaluation         end to end
//
// Each span runs from one record's publication to the next's (prov.published_wall_ns, stamped by
// each publisher at its write), so it holds one DDS hop and the next stage's work.
//
//   gc-bench-approval [--samples N] [--domain D]
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "gc_records_fast.hpp"
#include "gcidl_fast/pipelinePubSubTypes.h"
#include "groundcell/cell_config.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/fastdds_bus.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/topics.hpp"
#include "mesh_client.hpp"
#include "mesh_operator.hpp"
#include "pingpong.hpp"
#include "scripted_console.hpp"

namespace bench = groundcell::bench;

namespace {

/**
 * When each of one instruction's records was published (its prov.published_wall_ns, stamped by
 * its publisher at the write; one machine, one clock), as the observer received them.
 */
struct Turn {
  int64_t said = 0, projected = 0, request = 0, sent = 0, executed = 0, evaluation = 0;
  bool pass = false;
  std::string end;  // a reject's reason, if the turn ended in one
};

class Observer {
 public:
  explicit Observer(int domain)
      : bus_(groundcell::FastDdsBusOptions{domain, "", "groundcell.participant", "bench-approval-observer", nullptr, true}) {
    using namespace groundcell;
    subs_.push_back(bus_.Subscribe(topics::kProjected, [this](const Projected& r, const SampleInfo&) {
      Mark(r.prov(), &Turn::projected);
    }));
    subs_.push_back(bus_.Subscribe(topics::kApprovalRequest, [this](const ApprovalRequest& r, const SampleInfo&) {
      Mark(r.prov(), &Turn::request);
      std::lock_guard<std::mutex> lock(mu_);
      if (request_bytes_ == 0) request_bytes_ = bench::SerializedBytes<ApprovalRequestPubSubType>(r);
    }));
    subs_.push_back(bus_.Subscribe(topics::kSent, [this](const Sent& r, const SampleInfo&) {
      Mark(r.prov(), &Turn::sent);
      std::lock_guard<std::mutex> lock(mu_);
      if (sent_bytes_ == 0) sent_bytes_ = bench::SerializedBytes<SentPubSubType>(r);
    }));
    subs_.push_back(bus_.Subscribe(topics::kExecuted, [this](const Execution& r, const SampleInfo&) {
      if (r.state() == EXEC_STATE_EXECUTED || r.state() == EXEC_STATE_FAILED) Mark(r.prov(), &Turn::executed);
    }));
    subs_.push_back(bus_.Subscribe(topics::kEvaluation, [this](const Evaluation& r, const SampleInfo&) {
      std::lock_guard<std::mutex> lock(mu_);
      Turn& t = turns_[r.prov().root_id()];
      if (t.evaluation == 0) t.evaluation = r.prov().published_wall_ns(), t.pass = r.pass();
      cv_.notify_all();
    }));
    subs_.push_back(bus_.Subscribe(topics::kVerdict, [this](const GateVerdict& r, const SampleInfo&) {
      std::lock_guard<std::mutex> lock(mu_);
      Turn& t = turns_[r.prov().root_id()];
      if (t.end.empty()) t.end = std::string(idl::ToString(r.reason()));
      cv_.notify_all();
    }));
  }

  static bool Complete(const Turn& t) {
    return t.projected != 0 && t.request != 0 && t.sent != 0 && t.executed != 0 && t.evaluation != 0;
  }
  void Said(uint64_t root) {
    std::lock_guard<std::mutex> lock(mu_);
    turns_[root].said = groundcell::WallNowNs();
  }
  /** Waits until `root` has its evaluation or a reject; returns what was seen. */
  Turn Await(uint64_t root, double timeout_s) {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                 [&] { return Complete(turns_[root]) || !turns_[root].end.empty(); });
    // the stages' records come on different topics: one may reach this observer after the evaluation
    cv_.wait_for(lock, std::chrono::seconds(1), [&] { return Complete(turns_[root]) || !turns_[root].end.empty(); });
    return turns_[root];
  }
  size_t request_bytes() {
    std::lock_guard<std::mutex> lock(mu_);
    return request_bytes_;
  }
  size_t sent_bytes() {
    std::lock_guard<std::mutex> lock(mu_);
    return sent_bytes_;
  }
  /** Samples of each observed topic the observer's readers were told they lost (DDS SAMPLE_LOST). */
  std::string Lost() const {
    static const char* names[] = {"projected", "approval_request", "sent", "executed", "evaluation", "verdict"};
    std::string out;
    for (size_t i = 0; i < subs_.size(); ++i) {
      out += std::string(i ? ", " : "") + names[i] + " " + std::to_string(subs_[i]->SamplesLost());
    }
    return out;
  }
  bool Ready() const {
    for (const auto& s : subs_) {
      if (s->MatchedWriters() == 0) return false;
    }
    return true;
  }

 private:
  void Mark(const groundcell::Provenance& p, int64_t Turn::*field) {
    std::lock_guard<std::mutex> lock(mu_);
    int64_t& t = turns_[p.root_id()].*field;
    if (t == 0) t = p.published_wall_ns();
    cv_.notify_all();
  }

  groundcell::FastDdsBus bus_;
  std::vector<groundcell::Subscription> subs_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::map<uint64_t, Turn> turns_;
  size_t request_bytes_ = 0, sent_bytes_ = 0;
};

double Ms(int64_t ns) { return static_cast<double>(ns) / 1e6; }

}  // namespace

int main(int argc, char** argv) {
  int samples = 200;
  int domain = 79;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--echo") {  // the raw ping-pong's echo process (bench/pingpong.hpp): --echo raw --domain D
      for (int j = 1; j + 1 < argc; j += 2) {
        if (std::string(argv[j]) == "--domain") domain = std::atoi(argv[j + 1]);
      }
      return bench::RunEcho(bench::MakeRawPingPong, domain);
    }
    if (k == "--samples") samples = std::atoi(argv[i + 1]);
    else if (k == "--domain") domain = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "gc-bench-approval: unknown option %s (--samples N, --domain D)\n", k.c_str());
      return 2;
    }
  }
  if (samples < 10 || samples > 100000 || domain < 0 || domain > 232) {
    std::fprintf(stderr, "gc-bench-approval: need --samples of 10..100000 and --domain 0..232\n");
    return 2;
  }
  bench::BenchMesh mesh("gc-bench-approval", domain);
  if (!mesh.up()) {
    std::fprintf(stderr, "gc-bench-approval: groundcell up failed (run dir %s)\n", mesh.run_dir().c_str());
    return 1;
  }
  int rc = 0;
  {
    const std::string session = "bench-approval-" + std::to_string(::getpid());
    const groundcell::CellConfig cell = groundcell::LoadCell(groundcell::DefaultCellFile());
    bench::MeshOperator op(domain, cell, "bench-approval");
    bench::LiveCamera camera(op, cell, session);
    Observer observer(domain);
    groundcell::console::ScriptedConsole console(domain, groundcell::DefaultQosFile(), "suite_runner", nullptr);
    const auto ready_by = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while ((!op.Ready() || !observer.Ready()) && std::chrono::steady_clock::now() < ready_by) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (!console.WaitReady(10) || !observer.Ready()) {
      std::fprintf(stderr, "gc-bench-approval: the mesh's approval gate, controller stub or evaluator never matched\n");
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));

    const int warmup = std::max(5, samples / 10);
    std::map<std::string, std::vector<double>> ms;  // by span
    int passed = 0, ended = 0, lost = 0;
    std::map<std::string, int> ends;
    for (int i = 0; i < warmup + samples; ++i) {
      const std::string dialogue = session + "-" + std::to_string(i);
      console.Expect(dialogue, groundcell::console::ScriptedApproval{});  // approve at once
      groundcell::Instruction in = groundcell::MakeInstruction("bench", dialogue, bench::kSpeaker,
                                                               bench::kBenchCases[0].text, bench::kBenchSaidAt, session);
      observer.Said(in.id());
      op.Send(0, in);
      const Turn t = observer.Await(in.id(), 10.0);
      const auto acted = console.ActedOn(dialogue);
      if (i < warmup) continue;
      if (!t.end.empty()) {
        ++ended;
        ++ends[t.end];
        continue;
      }
      if (t.evaluation == 0 || acted.empty() || t.request == 0 || t.sent == 0 || t.executed == 0 || t.projected == 0) {
        ++lost;
        std::string missing;
        for (const auto& [name, v] : {std::pair<const char*, int64_t>{"projected", t.projected}, {"request", t.request},
                                      {"sent", t.sent}, {"executed", t.executed}, {"evaluation", t.evaluation}}) {
          if (v == 0) missing += std::string(missing.empty() ? "" : ", ") + name;
        }
        if (acted.empty()) missing += std::string(missing.empty() ? "" : ", ") + "the console's decision";
        ++ends["(not seen: " + missing + ")"];
        continue;
      }
      passed += t.pass ? 1 : 0;
      const int64_t decided = acted.front().decided_wall_ns;
      ms["said -> projected"].push_back(Ms(t.projected - t.said));
      ms["projected -> request (approval hop)"].push_back(Ms(t.request - t.projected));
      ms["request -> decision (scripted console)"].push_back(Ms(decided - t.request));
      ms["decision -> sent (decision hop)"].push_back(Ms(t.sent - decided));
      ms["sent -> executed (controller stub)"].push_back(Ms(t.executed - t.sent));
      ms["executed -> evaluation (evaluator)"].push_back(Ms(t.evaluation - t.executed));
      ms["said -> evaluation (end to end)"].push_back(Ms(t.evaluation - t.said));
    }
    const size_t request_bytes = observer.request_bytes(), sent_bytes = observer.sent_bytes();
    if (ms.empty() || request_bytes == 0 || sent_bytes == 0) {
      std::fprintf(stderr, "gc-bench-approval: no instruction ran to its evaluation (%d rejected, %d lost)\n", ended,
                   lost);
      for (const auto& [why, n] : ends) std::fprintf(stderr, "  %s: %d\n", why.c_str(), n);
      return 1;
    }
    // the baseline: one raw Fast DDS hop of each record's size, in this run, on this mesh's machine
    const int raw_samples = 2000;
    const bench::Stats raw_request = bench::Summarize(
        bench::Measure("raw", bench::MakeRawPingPong, domain, bench::PayloadFor(request_bytes), raw_samples));
    const bench::Stats raw_sent = bench::Summarize(
        bench::Measure("raw", bench::MakeRawPingPong, domain, bench::PayloadFor(sent_bytes), raw_samples));
    const double raw_request_ms = raw_request.p50 / 1000, raw_sent_ms = raw_sent.p50 / 1000;

    std::printf("# approval hop and instruction -> evaluation, the whole mesh (groundcell up) on domain %d\n\n", domain);
    std::printf("%d instructions one at a time (after %d warm-up): %d evaluated pass, %d ended in a reject, %d lost\n",
                samples, warmup, passed, ended, lost);
    for (const auto& [why, n] : ends) std::printf("- %s: %d\n", why.c_str(), n);
    std::printf("the observer's readers were told of lost samples (DDS SAMPLE_LOST): %s\n", observer.Lost().c_str());
    std::printf("raw one-hop baseline (this run): ApprovalRequest %zu B p50 %.3f ms; Sent %zu B p50 %.3f ms\n\n",
                request_bytes, raw_request_ms, sent_bytes, raw_sent_ms);
    std::printf("| span | p50 ms | p95 ms | p99 ms | max ms | p50 / raw hop |\n|---|---|---|---|---|---|\n");
    const std::vector<std::string> order{"said -> projected",
                                         "projected -> request (approval hop)",
                                         "request -> decision (scripted console)",
                                         "decision -> sent (decision hop)",
                                         "sent -> executed (controller stub)",
                                         "executed -> evaluation (evaluator)",
                                         "said -> evaluation (end to end)"};
    std::string json = "{\"bench\":\"approval\",\"samples\":" + std::to_string(samples) +
                       ",\"raw_request_p50_ms\":" + std::to_string(raw_request_ms) +
                       ",\"raw_sent_p50_ms\":" + std::to_string(raw_sent_ms) + ",\"spans\":{";
    for (size_t i = 0; i < order.size(); ++i) {
      const auto& v = ms[order[i]];
      const bench::Stats s = bench::Summarize(v);
      const double raw = order[i].find("decision -> sent") != std::string::npos ? raw_sent_ms : raw_request_ms;
      std::printf("| %s | %.3f | %.3f | %.3f | %.3f | %.1fx |\n", order[i].c_str(), s.p50, s.p95, s.p99, s.max,
                  s.p50 / raw);
      json += std::string(i ? "," : "") + "\"" + order[i] + "\":{\"p50\":" + std::to_string(s.p50) +
              ",\"p95\":" + std::to_string(s.p95) + ",\"p99\":" + std::to_string(s.p99) +
              ",\"ratio_to_raw\":" + std::to_string(s.p50 / raw) + "}";
    }
    std::printf("\n%s}}\n", json.c_str());
    if (lost > 0 || passed != samples - ended) rc = 1;
  }
  return mesh.Finish() != 0 ? 1 : rc;
}
