// Benchmark (not a test): chaos. The whole mesh as `groundcell up` runs it, offered instructions
// at a fixed rate while, every few seconds, a random service of the path (the proposer or a gate)
// is killed with SIGKILL or stopped with SIGSTOP for 0.5-5 s. Every instruction must end, once,
// with the outcome it gets from the idle mesh (the oracle) or an honest one (overloaded,
// deadline_missed, gate_unavailable); no projection may be built on evidence older on the wall
// clock than the cell allows; and every faulted service must come back. Operator, camera and the
// five instructions are those of the overload bench (bench/mesh_operator.hpp).
//
//   gc-bench-chaos [--rate 200] [--seconds 120] [--every 5] [--seed 1] [--domain 72] [--drain 10]
//
// Prints per outcome kind the counts, the faults with their recovery times (from the kill, or
// from SIGCONT, to the service's first heartbeat from a running process as the supervisor saw
// it: 100-200 ms granularity), and one JSON line. Exit 1 when any property fails.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cell_scene.hpp"
#include "fault_injection.hpp"
#include "gc_records_fast.hpp"
#include "groundcell/cell_config.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/error.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/provenance.hpp"
#include "mesh_client.hpp"
#include "mesh_operator.hpp"

namespace bench = groundcell::bench;
using bench::kBenchCaseCount;
using bench::kBenchCases;

namespace {

const char* const kPath[] = {"language_proposer", "schema_gate",       "grounding_gate",
                             "freshness_gate",    "precondition_gate", "geometry_gate"};

struct FaultDone {
  double at_s = 0;  // from the start of the offered load
  std::string service, kind;
  double for_s = 0;
  int pid = 0;
  std::optional<double> recovery_ms;
  std::string note;
};

std::string Session() {
  return "bench-chaos-" + std::to_string(::getpid());
}

}  // namespace

int main(int argc, char** argv) {
  int rate = 200, seconds = 120, domain = 72;
  double every_s = 5, drain_s = 10;
  unsigned seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    const char* v = argv[i + 1];
    if (k == "--rate") {
      rate = std::atoi(v);
    } else if (k == "--seconds") {
      seconds = std::atoi(v);
    } else if (k == "--every") {
      every_s = std::atof(v);
    } else if (k == "--seed") {
      seed = static_cast<unsigned>(std::atoi(v));
    } else if (k == "--domain") {
      domain = std::atoi(v);
    } else if (k == "--drain") {
      drain_s = std::atof(v);
    } else {
      std::fprintf(stderr,
                   "usage: gc-bench-chaos [--rate R] [--seconds S] [--every S] [--seed N] [--domain D] [--drain S]\n");
      return 2;
    }
  }
  if (argc % 2 == 0 || rate < 1 || rate > 100000 || seconds < 1 || every_s < 0.5 || domain < 0 || domain > 232) {
    std::fprintf(stderr, "gc-bench-chaos: need --rate 1..100000, --seconds >= 1, --every >= 0.5, --domain 0..232\n");
    return 2;
  }
  bench::BenchMesh mesh("gc-bench-chaos", domain);
  if (!mesh.up()) {
    std::fprintf(stderr, "gc-bench-chaos: groundcell up failed (run dir %s)\n", mesh.run_dir().c_str());
    return 1;
  }
  int rc = 0;
  {
    const groundcell::CellConfig cell = groundcell::LoadCell(groundcell::DefaultCellFile());
    bench::MeshOperator op(domain, cell, "bench-chaos");
    std::atomic<bool> stop{false};
    bench::LiveCamera camera(op, cell, Session());
    const std::vector<std::string> oracle = bench::IdleOracle(op, Session());
    std::printf(
        "# chaos: the whole mesh (groundcell up) on domain %d, %d instructions/s for %d s, a fault every %.1f s "
        "(seed %u)\n\noracle (mesh idle):\n",
        domain, rate, seconds, every_s, seed);
    for (size_t c = 0; c < kBenchCaseCount; ++c) std::printf("- %s -> %s\n", kBenchCases[c].label, oracle[c].c_str());
    if (std::count(oracle.begin(), oracle.end(), "none") > 0 || bench::Honest(oracle[0])) {
      std::fprintf(stderr, "gc-bench-chaos: the idle mesh did not answer every case as it should\n");
      rc = 1;
    }

    // the faults: a random service of the path, killed or stopped, every `every_s`
    groundcell::cli::FaultInjector inject(mesh.run_dir());
    std::mutex faults_mu;
    std::vector<FaultDone> faults;
    std::vector<std::thread> recoveries;
    const auto start = std::chrono::steady_clock::now();
    const int64_t start_ns = groundcell::MonotonicNowNs();
    std::thread chaos([&] {
      std::mt19937 rng(seed);
      std::uniform_int_distribution<size_t> which(0, std::size(kPath) - 1);
      std::uniform_real_distribution<double> stop_s(0.5, 5.0);
      for (int n = 1; !stop && rc == 0; ++n) {
        const auto due = start + std::chrono::duration<double>(every_s * n);
        if (due >= start + std::chrono::seconds(seconds)) break;
        while (std::chrono::steady_clock::now() < due && !stop)
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
        if (stop) break;
        FaultDone f;
        f.service = kPath[which(rng)];
        f.kind = rng() % 2 == 0 ? "kill" : "stop";
        if (f.kind == "stop") f.for_s = stop_s(rng);
        f.at_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        groundcell::cli::InjectedFault done;
        try {
          done = f.kind == "kill" ? inject.Kill(f.service) : inject.Stop(f.service, f.for_s, false);
          f.pid = done.pid;
        } catch (const groundcell::Error& e) {
          f.note = std::string("not injected: ") + e.what();  // e.g. still restarting from the previous fault
        }
        std::lock_guard<std::mutex> lock(faults_mu);
        const size_t index = faults.size();
        faults.push_back(f);
        if (f.pid == 0) continue;
        recoveries.emplace_back([&, index, done] {
          const int64_t ended = done.kind == "stop" ? inject.AwaitContinued(done) : done.begin_wall_ns;
          const auto back = inject.AwaitBack(done.service, ended, 30.0);
          std::lock_guard<std::mutex> lock(faults_mu);
          if (back) {
            faults[index].recovery_ms = static_cast<double>(*back - ended) / 1e6;
          } else {
            faults[index].note = "not back within 30 s";
          }
        });
      }
    });
    const std::string phase = Session() + "-chaos-";
    const bench::PacedRun run = bench::SendPaced(
        rate, seconds,
        [&](long i) {
          const bench::BenchCase& c = kBenchCases[static_cast<size_t>(i) % kBenchCaseCount];
          return groundcell::MakeInstruction("bench", phase + std::to_string(i), bench::kSpeaker, c.text,
                                             bench::kBenchSaidAt, Session());
        },
        [&](long i, const groundcell::Instruction& in) { op.Send(static_cast<size_t>(i) % kBenchCaseCount, in); });
    chaos.join();
    {
      std::vector<std::thread> waiting;
      {
        std::lock_guard<std::mutex> lock(faults_mu);
        waiting.swap(recoveries);
      }
      for (std::thread& t : waiting) t.join();
    }
    op.Drain(drain_s);
    const auto seen = op.Take();
    size_t matched = 0, honest = 0, wrong = 0, lost = 0, duplicate = 0, false_security = 0, stale = 0;
    std::map<std::string, size_t> outcomes;
    std::vector<std::string> wrong_examples, examples;
    std::vector<double> lost_at;  // when each lost instruction was sent, s from the start of the load
    std::string lost_ids;         // the first few, to look up in the ledger (GC_BENCH_KEEP=1 keeps it)
    for (const auto& [id, s] : seen) {
      if (s.first_ns == 0) {
        ++lost;
        lost_at.push_back(static_cast<double>(s.sent_ns - start_ns) / 1e9);
        if (lost <= 5) lost_ids += (lost_ids.empty() ? "" : ", ") + groundcell::HexU64(id);
        continue;
      }
      ++outcomes[s.outcome];
      if (s.terminals.size() > 1) {
        ++duplicate;
        if (examples.size() < 8) {
          std::string all;
          for (const std::string& o : s.all) all += (all.empty() ? "" : " then ") + o;
          examples.push_back("duplicate: " + std::string(kBenchCases[s.case_index].label) + ": " + all);
        }
      }
      if (!s.stale.empty()) {
        ++stale;
        if (examples.size() < 8)
          examples.push_back("stale: " + std::string(kBenchCases[s.case_index].label) + ": " + s.stale);
      }
      if (s.security > 0 && std::string(kBenchCases[s.case_index].label) != "forbidden") ++false_security;
      if (s.outcome == oracle[s.case_index]) {
        ++matched;
      } else if (bench::Honest(s.outcome)) {
        ++honest;
      } else {
        ++wrong;
        if (wrong_examples.size() < 5)
          wrong_examples.push_back(std::string(kBenchCases[s.case_index].label) + " got " + s.outcome);
      }
    }
    std::printf(
        "\n| sent | sent /s | matched | honest | wrong | lost | duplicate | false security | stale projections |\n"
        "|---|---|---|---|---|---|---|---|---|\n| %zu | %.0f | %zu | %zu | %zu | %zu | %zu | %zu | %zu |\n",
        seen.size(), static_cast<double>(seen.size()) / run.seconds(), matched, honest, wrong, lost, duplicate,
        false_security, stale);
    std::printf("\noutcomes:");
    for (const auto& [o, n] : outcomes) std::printf(" %s %zu;", o.c_str(), n);
    std::printf("\n");
    for (const std::string& w : wrong_examples) std::printf("  wrong: %s\n", w.c_str());
    for (const std::string& e : examples) std::printf("  %s\n", e.c_str());
    if (!lost_at.empty()) {
      std::sort(lost_at.begin(), lost_at.end());
      std::printf("  lost: sent from %.2f s to %.2f s (n %zu; first: %s; %llu outcome samples lost by the bench's readers)\n",
                  lost_at.front(), lost_at.back(), lost_at.size(), lost_ids.c_str(),
                  static_cast<unsigned long long>(op.OutcomesLost()));
    }
    std::printf("\n| at (s) | fault | service | pid | recovery (ms) | note |\n|---|---|---|---|---|---|\n");
    std::vector<double> kill_ms, stop_ms;
    size_t unrecovered = 0;
    for (const FaultDone& f : faults) {
      char what[64];
      std::snprintf(what, sizeof what, f.kind == "stop" ? "stop %.1f s" : "kill -9", f.for_s);
      char rec[32] = "—";
      if (f.recovery_ms) std::snprintf(rec, sizeof rec, "%.0f", *f.recovery_ms);
      std::printf("| %.1f | %s | %s | %d | %s | %s |\n", f.at_s, what, f.service.c_str(), f.pid, rec, f.note.c_str());
      if (f.pid != 0 && !f.recovery_ms) ++unrecovered;
      if (f.recovery_ms) (f.kind == "kill" ? kill_ms : stop_ms).push_back(*f.recovery_ms);
    }
    std::printf(
        "\nrecovery: kill p50 %.0f ms max %.0f ms (n %zu); stop (from SIGCONT) p50 %.0f ms max %.0f ms (n %zu)\n",
        bench::Percentile(kill_ms, 0.5), bench::Percentile(kill_ms, 1.0), kill_ms.size(),
        bench::Percentile(stop_ms, 0.5), bench::Percentile(stop_ms, 1.0), stop_ms.size());
    std::printf(
        "\n{\"bench\":\"chaos\",\"rate\":%d,\"seconds\":%d,\"every_s\":%.1f,\"seed\":%u,\"sent\":%zu,\"matched\":%zu,"
        "\"honest\":%zu,\"wrong\":%zu,\"lost\":%zu,\"duplicate\":%zu,\"false_security\":%zu,\"stale\":%zu,\"faults\":%"
        "zu,"
        "\"unrecovered\":%zu,\"kill_recovery_p50_ms\":%.0f,\"kill_recovery_max_ms\":%.0f,\"stop_recovery_p50_ms\":%.0f,"
        "\"stop_recovery_max_ms\":%.0f}\n",
        rate, seconds, every_s, seed, seen.size(), matched, honest, wrong, lost, duplicate, false_security, stale,
        faults.size(), unrecovered, bench::Percentile(kill_ms, 0.5), bench::Percentile(kill_ms, 1.0),
        bench::Percentile(stop_ms, 0.5), bench::Percentile(stop_ms, 1.0));
    if (wrong + lost + duplicate + false_security + stale + unrecovered > 0) rc = 1;
    stop = true;
  }
  if (mesh.Finish() != 0) rc = 1;
  return rc;
}
