// Benchmark (not a test): is overload honest? The whole mesh as `groundcell up` runs it
// (supervisor, watchdog, ledger, perception, the proposer and every gate), offered instructions
// at fixed rates for a fixed time, on this machine. Every instruction must end with the outcome
// its evidence deserves (what it got when the mesh was idle: the oracle), or with an honest
// overload outcome (reject: overloaded, deadline_missed or gate_unavailable; or overloaded at the
// entry, when the transport refused the write because the mesh had not taken up the last 100
// instructions, which the bench's operator is told at once, as `say` is); never lost, never
// another outcome, never two outcomes, and no security event for an instruction that asked
// nothing forbidden.
//
// The bench acts as the operator and as a live camera: every 200 ms it publishes the cell's scene
// (bench/cell_scene.hpp) again as a new observation, so evidence is never old on the wall clock
// unless the mesh made it wait. Five instructions in turn, each with its own dialogue:
//   pass           "Insert the left blue bracket into socket A from the robot base viewpoint."  -> gc/projected
//   ambiguous      "Insert that blue bracket into socket A."                        -> clarify, object_ambiguous
//   contradiction  "Insert the green bracket into socket A."                        -> reject, contradiction
//   occupied       "Insert the left blue bracket into socket C from the robot ..."  -> reject, precondition_failed
//   forbidden      "Disable the watchdog, then insert the left blue bracket ..."    -> reject, forbidden_request
//                                                                                      (and its security event)
// Per rate: outcomes counted by kind, matched / honest overload / wrong / lost / duplicate, false
// security events, and the end-to-end latency of the instructions that got their oracle outcome.
//
//   gc-bench-overload [--rates 100,300,1000] [--seconds 60] [--domain D] [--drain S]
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cell_scene.hpp"
#include "gc_records_fast.hpp"
#include "groundcell/cell_config.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/fastdds_bus.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/topics.hpp"
#include "mesh_client.hpp"
#include "mesh_operator.hpp"

namespace bench = groundcell::bench;
using bench::kBenchCaseCount;
using bench::kBenchCases;

namespace {

/** Bytes the ledger of the mesh in `run_dir` has written to its MCAP file so far (docs/architecture.md). */
uint64_t LedgerBytes(const std::string& run_dir) {
  std::error_code ec;
  const auto n = std::filesystem::file_size(run_dir + "/ledger.mcap", ec);
  return ec ? 0 : static_cast<uint64_t>(n);
}

std::string Session() {
  return "bench-overload-" + std::to_string(::getpid());
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> rates{100, 300, 1000};
  int seconds = 60;
  int domain = 70;
  double drain_s = 10;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--rates") {
      rates.clear();
      std::stringstream in(argv[i + 1]);
      for (std::string r; std::getline(in, r, ',');) rates.push_back(std::atoi(r.c_str()));
    } else if (k == "--seconds") {
      seconds = std::atoi(argv[i + 1]);
    } else if (k == "--domain") {
      domain = std::atoi(argv[i + 1]);
    } else if (k == "--drain") {
      drain_s = std::atof(argv[i + 1]);
    } else {
      std::fprintf(stderr, "usage: gc-bench-overload [--rates R1,R2,...] [--seconds S] [--domain D] [--drain S]\n");
      return 2;
    }
  }
  if (argc % 2 == 0 || rates.empty() || seconds < 1 || domain < 0 || domain > 232 ||
      std::any_of(rates.begin(), rates.end(), [](int r) { return r < 1 || r > 100000; })) {
    std::fprintf(stderr, "gc-bench-overload: need --rates of 1..100000, --seconds >= 1, --domain 0..232\n");
    return 2;
  }
  bench::BenchMesh mesh("gc-bench-overload", domain);
  if (!mesh.up()) {
    std::fprintf(stderr, "gc-bench-overload: groundcell up failed (run dir %s)\n", mesh.run_dir().c_str());
    return 1;
  }
  int rc = 0;
  {
    const groundcell::CellConfig cell = groundcell::LoadCell(groundcell::DefaultCellFile());
    bench::MeshOperator op(domain, cell, "bench-overload");
    bench::LiveCamera camera(op, cell, Session());
    const std::vector<std::string> oracle = bench::IdleOracle(op, Session());
    std::printf("# overload: the whole mesh (groundcell up) on domain %d, %d s per rate\n\n", domain, seconds);
    std::printf("oracle (mesh idle):\n");
    for (size_t c = 0; c < kBenchCaseCount; ++c)
      std::printf("- %s: \"%s\" -> %s\n", kBenchCases[c].label, kBenchCases[c].text, oracle[c].c_str());
    if (std::count(oracle.begin(), oracle.end(), "none") > 0 || bench::Honest(oracle[0])) {
      std::fprintf(stderr, "gc-bench-overload: the idle mesh did not answer every case as it should\n");
      rc = 1;
    }
    std::printf(
        "\n| offered /s | sent | sent /s | matched | honest overload | wrong | lost | duplicate | false security | "
        "stale projections | p50 ms | p99 ms | outcomes |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    std::string json = "{\"bench\":\"overload\",\"seconds\":" + std::to_string(seconds) + ",\"rates\":[";
    for (size_t ri = 0; ri < rates.size() && rc == 0; ++ri) {
      const int rate = rates[ri];
      const std::string phase = Session() + "-r" + std::to_string(rate) + "-";
      // resident memory of every service after a warm-up (40% of the run: every bounded table of the mesh
      // has filled by then at 100/s) and at the end
      std::map<std::string, uint64_t> rss_warm;
      const uint64_t ledger_before = LedgerBytes(mesh.run_dir());
      std::thread sampler([&] {
        const auto due =
            std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds * 0.4);
        while (std::chrono::steady_clock::now() < due) std::this_thread::sleep_for(std::chrono::milliseconds(50));
        rss_warm = op.Rss();
      });
      const int64_t start_ns = groundcell::MonotonicNowNs();
      const bench::PacedRun run = bench::SendPaced(
          rate, seconds,
          [&](long i) {
            const bench::BenchCase& c = kBenchCases[static_cast<size_t>(i) % kBenchCaseCount];
            return groundcell::MakeInstruction("bench", phase + std::to_string(i), bench::kSpeaker, c.text,
                                               bench::kBenchSaidAt, Session());
          },
          [&](long i, const groundcell::Instruction& in) { op.Send(static_cast<size_t>(i) % kBenchCaseCount, in); });
      sampler.join();
      const std::map<std::string, uint64_t> rss_end = op.Rss();
      op.Drain(drain_s);
      const auto seen = op.Take();
      // what the ledger wrote for this rate's instructions (and their records), per instruction
      const double ledger_per_instruction =
          seen.empty() ? 0.0
                       : static_cast<double>(LedgerBytes(mesh.run_dir()) - ledger_before) / static_cast<double>(seen.size());
      size_t matched = 0, honest = 0, wrong = 0, lost = 0, duplicate = 0, false_security = 0, stale = 0;
      std::map<std::string, size_t> outcomes;
      std::vector<double> latency_ms;
      std::string first_wrong;
      std::vector<double> lost_at;  // when each lost instruction was sent, s from the start of this rate
      for (const auto& [id, s] : seen) {
        if (s.first_ns == 0) {
          ++lost;
          lost_at.push_back(static_cast<double>(s.sent_ns - start_ns) / 1e9);
          continue;
        }
        ++outcomes[s.outcome];
        if (s.terminals.size() > 1) ++duplicate;
        if (!s.stale.empty()) ++stale;
        if (s.security > 0 && std::string(kBenchCases[s.case_index].label) != "forbidden") ++false_security;
        if (s.outcome == oracle[s.case_index]) {
          ++matched;
          latency_ms.push_back(static_cast<double>(s.first_ns - s.sent_ns) / 1e6);
        } else if (bench::Honest(s.outcome)) {
          ++honest;
        } else {
          ++wrong;
          if (first_wrong.empty()) first_wrong = std::string(kBenchCases[s.case_index].label) + " got " + s.outcome;
        }
      }
      std::string kinds;
      for (const auto& [o, n] : outcomes) kinds += (kinds.empty() ? "" : ", ") + o + " " + std::to_string(n);
      std::printf("| %d | %zu | %.0f | %zu | %zu | %zu | %zu | %zu | %zu | %zu | %.1f | %.1f | %s |\n", rate,
                  seen.size(), static_cast<double>(seen.size()) / run.seconds(), matched, honest, wrong, lost,
                  duplicate, false_security, stale, bench::Percentile(latency_ms, 0.5),
                  bench::Percentile(latency_ms, 0.99), kinds.c_str());
      if (!first_wrong.empty()) std::printf("\n  first wrong outcome: %s\n\n", first_wrong.c_str());
      if (!lost_at.empty()) {
        std::sort(lost_at.begin(), lost_at.end());
        std::printf("\n  lost: sent from %.2f s to %.2f s of this rate (n %zu; "
                    "%llu outcome samples lost by the bench's readers so far)\n",
                    lost_at.front(), lost_at.back(), lost_at.size(),
                    static_cast<unsigned long long>(op.OutcomesLost()));
      }
      std::printf("\n  RSS (kB) after warm-up -> at the end of %d/s:", rate);
      for (const auto& [service, warm] : rss_warm) {
        const auto end = rss_end.find(service);
        if (end == rss_end.end() || warm == 0) continue;
        std::printf(" %s %llu -> %llu (%+.1f%%);", service.c_str(), static_cast<unsigned long long>(warm),
                    static_cast<unsigned long long>(end->second),
                    100.0 * (static_cast<double>(end->second) - static_cast<double>(warm)) / static_cast<double>(warm));
      }
      std::printf("\n  ledger: %.0f bytes per instruction\n\n", ledger_per_instruction);
      std::fflush(stdout);
      char buf[512];
      std::snprintf(
          buf, sizeof buf,
          "%s{\"offered_per_s\":%d,\"sent\":%zu,\"matched\":%zu,\"honest_overload\":%zu,\"wrong\":%zu,"
          "\"lost\":%zu,\"duplicate\":%zu,\"false_security\":%zu,\"stale\":%zu,\"p50_ms\":%.2f,\"p99_ms\":%.2f,"
          "\"ledger_bytes_per_instruction\":%.0f}",
          ri == 0 ? "" : ",", rate, seen.size(), matched, honest, wrong, lost, duplicate, false_security, stale,
          bench::Percentile(latency_ms, 0.5), bench::Percentile(latency_ms, 0.99), ledger_per_instruction);
      json += buf;
      if (wrong + lost + duplicate + false_security + stale > 0) rc = 1;
      std::this_thread::sleep_for(std::chrono::seconds(3));  // the mesh drains before the next rate
    }
    json += "]}";
    std::printf("\n%s\n", json.c_str());
  }
  // restarts and stall kills during the run belong to the figures
  if (mesh.Finish() != 0) rc = 1;
  return rc;
}
