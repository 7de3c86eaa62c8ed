// Benchmark (not a test): what DDS Security costs a hop (issue "Authority enforced by the
// transport", item 6; docs/security.md). The one-hop latency of a ping-pong between this process
// and an echo process through the groundcell bus, plain and with DDS Security (PKI-DH
// authentication, access control, AES-GCM-GMAC with every topic's data and metadata encrypted,
// the cell's governance from `pki::Init`), in alternating rounds of the same run; and the time
// from creating a participant to its writer matching the echo's reader (the handshake), each way.
//
// With --mesh-rounds M, also the whole mesh M times each way, alternating: `groundcell up` until
// every service beats, and `groundcell say` of one instruction to its proposal (a whole command,
// as an operator runs it: its participant's start and handshakes are in it), secure and --insecure.
//
// With --e2e-rounds E, also the end-to-end latency inside a running mesh, E rounds each way,
// alternating: `groundcell up` (secure with the default cell's PKI, or --insecure), a live camera
// and an operator (bench/mesh_operator: as `cli` and `perception` when secure), then --e2e-samples
// instructions that pass, one at a time, from the write to their projection on gc/projected.
// Every hop is in it: signed lineage (each gate verifies the whole chain and signs its pass) and
// DDS Security's encryption on the secure side.
//
//   gc-bench-secure [--samples N] [--rounds R] [--payload BYTES] [--domain D] [--mesh-rounds M]
//                   [--e2e-rounds E] [--e2e-samples S]
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "groundcell/fastdds_bus.hpp"
#include "groundcell/provenance.hpp"
#include "mesh_operator.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/topics.hpp"
#include "bus_pingpong.hpp"
#include "pingpong.hpp"
#include "pki_core.hpp"

using groundcell::BenchRecord;
using groundcell::bench::PingPong;

namespace {

constexpr const char* kPkiEnv = "GC_BENCH_PKI";  // the echo process finds the bench's PKI here

/** Wall seconds of `groundcell ARGS` (output to /dev/null); negative when it failed. */
double TimeGroundcell(const std::string& args) {
  const std::string bin = std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = std::system((bin + "/groundcell " + args + " >/dev/null 2>&1").c_str());
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rc == 0 ? s : -s;
}

/** The mesh's start-up and one instruction's `say`, secure and plain, `rounds` times each. */
int MeshRounds(int rounds, int domain) {
  const std::string run = std::filesystem::temp_directory_path() / ("gc-bench-secure-mesh-" + std::to_string(::getpid()));
  const std::string pki = run + "-pki";
  const std::string where = " --domain " + std::to_string(domain) + " --run-dir " + run;
  const std::string say = "say \"Pick up the blue bracket.\" --scene " + groundcell::SourceRoot() +
                          "/scenes/one-blue-bracket --timeout 20" + where;
  std::printf("| mesh round | plain up s | secure up s | plain say s | secure say s | up secure / plain | say secure / plain |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  TimeGroundcell("up" + where + " --pki " + pki);  // makes the PKI: not part of any figure
  TimeGroundcell("down" + where);
  int failed = 0;
  for (int r = 0; r < rounds; ++r) {
    double up[2], said[2];
    for (int secure = 0; secure < 2; ++secure) {
      up[secure] = TimeGroundcell("up" + where + (secure ? " --pki " + pki : std::string(" --insecure")));
      said[secure] = TimeGroundcell(say + (secure ? " --pki " + pki : std::string(" --insecure")));
      TimeGroundcell("down" + where);
      failed += up[secure] < 0 || said[secure] < 0 ? 1 : 0;
    }
    std::printf("| %d | %.2f | %.2f | %.2f | %.2f | %.1fx | %.1fx |\n", r + 1, up[0], up[1], said[0], said[1],
                up[1] / up[0], said[1] / said[0]);
  }
  std::filesystem::remove_all(pki);
  if (failed > 0) std::printf("\n%d of the runs above failed (negative: the command's exit was not 0)\n", failed);
  return failed == 0 ? 0 : 1;
}

/** One instruction that passes, said `samples` times one at a time in a mesh; ms from write to projection. */
std::vector<double> EndToEnd(bool secure, int samples, int domain) {
  namespace bench = groundcell::bench;
  const std::string session = "bench-secure-e2e-" + std::to_string(::getpid()) + (secure ? "-s" : "-p");
  bench::BenchMesh mesh("gc-bench-secure-e2e", domain, secure);
  std::vector<double> ms;
  if (!mesh.up()) {
    std::printf("groundcell up failed (%s)\n", secure ? "secure" : "plain");
    return ms;
  }
  {
    const groundcell::CellConfig cell = groundcell::LoadCell(groundcell::DefaultCellFile());
    bench::MeshOperator op(domain, cell, "bench-secure-e2e", secure ? bench::DefaultBenchPki() : "");
    bench::LiveCamera camera(op, cell, session);
    const std::vector<std::string> oracle = bench::IdleOracle(op, session);
    if (oracle[0] != "projected") {
      std::printf("the passing case got %s with the mesh idle (%s): no figures\n", oracle[0].c_str(),
                  secure ? "secure" : "plain");
    } else {
      for (int i = 0; i < samples; ++i) {
        op.Send(0, groundcell::MakeInstruction("bench", session + "-" + std::to_string(i), "operator",
                                               bench::kBenchCases[0].text, bench::kBenchSaidAt, session));
        op.Drain(5.0);
        for (const auto& [id, s] : op.Take()) {
          if (s.outcome == "projected") ms.push_back(static_cast<double>(s.first_ns - s.sent_ns) / 1e6);
        }
      }
    }
  }
  mesh.Finish();
  return ms;
}

/** `rounds` of plain and secure end-to-end runs; `json` gets their figures (",\"e2e_ms\":{...}"). */
int E2eRounds(int rounds, int samples, int domain, std::string& json) {
  std::printf("| e2e round | plain p50 ms | secure p50 ms | plain p99 ms | secure p99 ms | projected plain / secure | secure / plain (p50) |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  std::vector<double> all[2];
  int failed = 0;
  for (int r = 0; r < rounds; ++r) {
    std::vector<double> ms[2];
    for (int secure = 0; secure < 2; ++secure) {
      ms[secure] = EndToEnd(secure != 0, samples, domain);
      failed += static_cast<int>(ms[secure].size()) < samples ? 1 : 0;
      all[secure].insert(all[secure].end(), ms[secure].begin(), ms[secure].end());
    }
    const double p0 = groundcell::bench::Percentile(ms[0], 0.5), p1 = groundcell::bench::Percentile(ms[1], 0.5);
    std::printf("| %d | %.2f | %.2f | %.2f | %.2f | %zu / %zu of %d | %.2fx |\n", r + 1, p0, p1,
                groundcell::bench::Percentile(ms[0], 0.99), groundcell::bench::Percentile(ms[1], 0.99), ms[0].size(),
                ms[1].size(), samples, p0 > 0 ? p1 / p0 : 0.0);
    std::fflush(stdout);
  }
  const double p0 = groundcell::bench::Percentile(all[0], 0.5), p1 = groundcell::bench::Percentile(all[1], 0.5);
  std::printf("| all | %.2f | %.2f | %.2f | %.2f | %zu / %zu | %.2fx |\n", p0, p1,
              groundcell::bench::Percentile(all[0], 0.99), groundcell::bench::Percentile(all[1], 0.99), all[0].size(),
              all[1].size(), p0 > 0 ? p1 / p0 : 0.0);
  if (failed > 0) std::printf("\n%d of the rounds above did not project every instruction\n", failed);
  json = ",\"e2e_ms\":{\"plain\":" + groundcell::bench::StatsJson(all[0]) +
               ",\"secure\":" + groundcell::bench::StatsJson(all[1]) + "}";
  return failed == 0 ? 0 : 1;
}

groundcell::FastDdsBusOptions Options(int domain, bool echo, bool secure) {
  const std::string who = echo ? "bench-pong" : "bench-ping";
  groundcell::FastDdsBusOptions o{domain, groundcell::DefaultQosFile(), "groundcell.participant", who};
  if (secure) o.security = {std::getenv(kPkiEnv), who};
  return o;
}

groundcell::bench::PingPongFactory Factory(bool secure) {
  return [secure](int domain, bool echo) -> std::unique_ptr<PingPong> {
    return std::make_unique<groundcell::bench::BusPingPong>(Options(domain, echo, secure), echo);
  };
}

}  // namespace

int main(int argc, char** argv) {
  int samples = 2000, rounds = 3, domain = 81, mesh_rounds = 0, e2e_rounds = 0, e2e_samples = 50;
  size_t payload = 512;
  std::string echo;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--echo") echo = v;
    else if (k == "--samples") samples = std::atoi(v.c_str());
    else if (k == "--rounds") rounds = std::atoi(v.c_str());
    else if (k == "--payload") payload = static_cast<size_t>(std::atoll(v.c_str()));
    else if (k == "--domain") domain = std::atoi(v.c_str());
    else if (k == "--mesh-rounds") mesh_rounds = std::atoi(v.c_str());
    else if (k == "--e2e-rounds") e2e_rounds = std::atoi(v.c_str());
    else if (k == "--e2e-samples") e2e_samples = std::atoi(v.c_str());
    else {
      std::fprintf(stderr, "gc-bench-secure: unknown option %s\n", k.c_str());
      return 2;
    }
  }
  if (!echo.empty()) return groundcell::bench::RunEcho(Factory(echo == "secure"), domain);
  if (samples < 100 || rounds < 1 || domain < 0 || domain > 230 || payload > 60000) {
    std::fprintf(stderr, "gc-bench-secure: need --samples >= 100, --rounds >= 1, --domain 0..230, --payload <= 60000\n");
    return 2;
  }
  // a PKI of two identities: the ping side publishes pings, the echo pongs
  const std::string dir = std::filesystem::temp_directory_path() / ("gc-bench-secure-" + std::to_string(::getpid()));
  groundcell::pki::PkiOptions o;
  o.dir = dir;
  o.cell_id = "bench@1";
  groundcell::pki::Init(o, {{"bench-ping", "service", {"gc/bench/ping"}, {"gc/bench/*"}},
                            {"bench-pong", "service", {"gc/bench/pong"}, {"gc/bench/*"}}});
  setenv(kPkiEnv, dir.c_str(), 1);

  std::printf("# DDS Security on one hop: groundcell bus, BenchRecord of %zu payload bytes, domain %d\n\n", payload,
              domain);
  std::printf("| round | plain p50 us | secure p50 us | plain p99 us | secure p99 us | secure / plain (p50) |\n");
  std::printf("|---|---|---|---|---|---|\n");
  std::vector<double> plain_all, secure_all;
  for (int r = 0; r < rounds; ++r) {
    const auto p = groundcell::bench::Measure("plain", Factory(false), domain, payload, samples);
    const auto s = groundcell::bench::Measure("secure", Factory(true), domain, payload, samples);
    plain_all.insert(plain_all.end(), p.begin(), p.end());
    secure_all.insert(secure_all.end(), s.begin(), s.end());
    const auto ps = groundcell::bench::Summarize(p), ss = groundcell::bench::Summarize(s);
    std::printf("| %d | %.1f | %.1f | %.1f | %.1f | %.2fx |\n", r + 1, ps.p50, ss.p50, ps.p99, ss.p99, ss.p50 / ps.p50);
  }
  const auto ps = groundcell::bench::Summarize(plain_all), ss = groundcell::bench::Summarize(secure_all);
  std::printf("| all | %.1f | %.1f | %.1f | %.1f | %.2fx |\n\n", ps.p50, ss.p50, ps.p99, ss.p99, ss.p50 / ps.p50);

  // start-up: a participant created and its writer matched to a remote reader (the secure handshake)
  std::printf("| start-up (create, match the other side) | plain ms | secure ms | secure / plain |\n|---|---|---|---|\n");
  for (int r = 0; r < rounds; ++r) {
    double ms[2];
    for (int secure = 0; secure < 2; ++secure) {
      const auto t0 = std::chrono::steady_clock::now();
      groundcell::bench::BusPingPong a(Options(domain, false, secure != 0), false);
      groundcell::bench::BusPingPong b(Options(domain, true, secure != 0), true);
      while ((a.Matched() == 0 || b.Matched() == 0) &&
             std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30)) {
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
      ms[secure] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    }
    std::printf("| %d | %.1f | %.1f | %.1fx |\n", r + 1, ms[0], ms[1], ms[1] / ms[0]);
  }
  std::filesystem::remove_all(dir);
  int rc = 0;
  std::string e2e_json;  // empty without --e2e-rounds
  if (mesh_rounds > 0) {
    std::printf("\n");
    rc |= MeshRounds(mesh_rounds, domain);
  }
  if (e2e_rounds > 0) {
    std::printf("\n");
    rc |= E2eRounds(e2e_rounds, std::max(e2e_samples, 1), domain, e2e_json);
  }
  std::printf("\n{\"bench\":\"secure\",\"payload\":%zu,\"hop_us\":{\"plain\":%s,\"secure\":%s}%s}\n", payload,
              groundcell::bench::StatsJson(plain_all).c_str(), groundcell::bench::StatsJson(secure_all).c_str(),
              e2e_json.c_str());
  return rc;
}
