// Benchmark (not a test): one-hop record latency through the groundcell bus against a raw Fast
// DDS ping-pong of the same record, same QoS profile and same transport, in the same run.
//
// A ping travels to an echo process that writes it back as a pong; one-way latency = RTT / 2.
// Rounds alternate raw and bus so machine drift hits both alike. Also reports each service's
// start-up time (exec to first heartbeat) and resident memory.
//
//   gc-bench-bus [--samples N] [--rounds R] [--domain D]
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "groundcell/clock.hpp"
#include "groundcell/fastdds_bus.hpp"
#include "groundcell/qos.hpp"
#include "bus_pingpong.hpp"
#include "pingpong.hpp"

using groundcell::BenchRecord;
using groundcell::bench::PingPong;

namespace {

std::unique_ptr<PingPong> Make(const std::string& kind, int domain, bool echo) {
  if (kind == "bus") {
    return std::make_unique<groundcell::bench::BusPingPong>(
        groundcell::FastDdsBusOptions{domain, groundcell::DefaultQosFile(), "groundcell.participant",
                                      echo ? "bench-echo" : "bench"},
        echo);
  }
  return groundcell::bench::MakeRawPingPong(domain, echo);
}

groundcell::bench::PingPongFactory Factory(const std::string& kind) {
  return [kind](int domain, bool echo) { return Make(kind, domain, echo); };
}

long RssKb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

/** Start-up (exec to first heartbeat seen) and resident memory after 1 s of every service; their JSON. */
std::string ServiceFootprint(int domain) {
  const std::string bin = std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
  const std::string run = "/tmp/gc-bench-run-" + std::to_string(::getpid());
  std::printf("\nservice start-up (exec to first heartbeat seen) and resident memory after 1 s:\n");
  std::printf("%-18s %12s %10s\n", "service", "startup_ms", "rss_MiB");
  std::string json;
  for (const std::string name : {"watchdog", "ledger", "language_proposer", "schema_gate", "perception", "grounding_gate",
                                 "freshness_gate", "precondition_gate", "geometry_gate", "approval_gate",
                                 "controller_stub", "evaluator"}) {
    groundcell::FastDdsBus bus({domain, groundcell::DefaultQosFile(), "groundcell.participant", "bench-observer"});
    std::atomic<int64_t> first{0};
    // a service beats in the DDS partition of its own name (docs/security.md)
    auto sub = bus.Subscribe(
        groundcell::topics::kHeartbeat,
        [&](const groundcell::Heartbeat& hb, const groundcell::SampleInfo&) {
          if (hb.service().to_string() == name && first.load() == 0) first = groundcell::MonotonicNowNs();
        },
        {}, name);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // observer discovered first
    const int64_t t0 = groundcell::MonotonicNowNs();
    const pid_t pid = ::fork();
    if (pid == 0) {
      const std::string exe = bin + "/gc-" + name;
      const std::string d = std::to_string(domain);
      ::execl(exe.c_str(), exe.c_str(), "--domain", d.c_str(), "--run-dir", run.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    while (first.load() == 0 && groundcell::MonotonicNowNs() - t0 < 10'000'000'000LL) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    std::this_thread::sleep_for(std::chrono::seconds(1));
    const long rss = RssKb(pid);
    ::kill(pid, SIGTERM);
    int status = 0;
    ::waitpid(pid, &status, 0);
    const double startup_ms = first.load() ? static_cast<double>(first.load() - t0) / 1e6 : -1.0;
    std::printf("%-18s %12.1f %10.1f\n", name.c_str(), startup_ms, static_cast<double>(rss) / 1024.0);
    char b[160];
    std::snprintf(b, sizeof b, "%s\"%s\":{\"startup_ms\":%.1f,\"rss_mib\":%.1f}", json.empty() ? "" : ",", name.c_str(),
                  startup_ms, static_cast<double>(rss) / 1024.0);
    json += b;
  }
  std::filesystem::remove_all(run);
  return "{" + json + "}";
}

}  // namespace

int main(int argc, char** argv) {
  setenv("SKIP_DEFAULT_XML_FILE", "1", 1);
  int samples = 2000;
  int rounds = 3;
  int domain = 61;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--echo") {
      for (int j = i + 2; j + 1 < argc; j += 2) {
        if (std::string(argv[j]) == "--domain") domain = std::atoi(argv[j + 1]);
      }
      if (std::string(argv[i + 1]) == "listener") return groundcell::bench::RunListener(domain);
      return groundcell::bench::RunEcho(Factory(argv[i + 1]), domain);
    }
    if (k == "--samples") {
      samples = std::atoi(argv[i + 1]);
    } else if (k == "--rounds") {
      rounds = std::atoi(argv[i + 1]);
    } else if (k == "--domain") {
      domain = std::atoi(argv[i + 1]);
    } else {
      std::fprintf(stderr, "usage: gc-bench-bus [--samples N] [--rounds R] [--domain D]\n");
      return 2;
    }
  }
  if (samples < 100 || rounds < 1 || domain < 0 || domain > 232) {
    std::fprintf(stderr, "gc-bench-bus: need --samples >= 100, --rounds >= 1, --domain 0..232\n");
    return 2;
  }
  std::printf("one-hop latency, bus vs raw Fast DDS ping-pong (QoS profile 'bench', %s), %d rounds x %d samples\n",
              groundcell::DefaultQosFile().c_str(), rounds, samples);
  std::printf("%-8s %-5s %9s %9s %9s %9s\n", "record", "path", "p50_us", "p95_us", "p99_us", "max_us");
  // payload so that the serialized record is 256 B / 4 KiB: header is 4+8+8+4 bytes + 4 length
  std::string json;
  for (const size_t record : {size_t{256}, size_t{4096}}) {
    const size_t payload = record - 28;
    std::vector<double> raw, bus;
    for (int r = 0; r < rounds; ++r) {
      auto a = groundcell::bench::Measure("raw", Factory("raw"), domain, payload, samples);
      raw.insert(raw.end(), a.begin(), a.end());
      auto b = groundcell::bench::Measure("bus", Factory("bus"), domain, payload, samples);
      bus.insert(bus.end(), b.begin(), b.end());
    }
    const groundcell::bench::Stats sr = groundcell::bench::Summarize(raw);
    const groundcell::bench::Stats sb = groundcell::bench::Summarize(bus);
    const char* label = record == 256 ? "256B" : "4KiB";
    std::printf("%-8s %-5s %9.1f %9.1f %9.1f %9.1f\n", label, "raw", sr.p50, sr.p95, sr.p99, sr.max);
    std::printf("%-8s %-5s %9.1f %9.1f %9.1f %9.1f\n", label, "bus", sb.p50, sb.p95, sb.p99, sb.max);
    std::printf("%-8s ratio bus/raw: p50 %.2f  p95 %.2f  p99 %.2f  (target p50 <= 1.5)\n", label, sb.p50 / sr.p50,
                sb.p95 / sr.p95, sb.p99 / sr.p99);
    json += std::string(json.empty() ? "" : ",") + "\"" + std::to_string(record) + "\":{\"raw_us\":" +
            groundcell::bench::StatsJson(raw) + ",\"bus_us\":" + groundcell::bench::StatsJson(bus) + "}";
  }
  // the raw hop when each write goes to more readers than the one that answers: a gate's output
  // goes to the next gate and to every other reader of its topic (one datagram each on loopback)
  std::printf("\nraw Fast DDS hop of 256 B with more readers of each topic (processes that only read)\n");
  std::printf("%-10s %9s %9s %9s %9s %12s\n", "readers", "p50_us", "p95_us", "p99_us", "max_us", "p50 / 1 rdr");
  std::string fanout;
  double one = 0;
  for (const int listeners : {0, 2, 4}) {
    std::vector<double> us;
    for (int r = 0; r < rounds; ++r) {
      auto a = groundcell::bench::Measure("raw", Factory("raw"), domain, 256 - 28, samples, listeners);
      us.insert(us.end(), a.begin(), a.end());
    }
    const groundcell::bench::Stats st = groundcell::bench::Summarize(us);
    if (listeners == 0) one = st.p50;
    std::printf("%-10d %9.1f %9.1f %9.1f %9.1f %12.2f\n", 1 + listeners, st.p50, st.p95, st.p99, st.max, st.p50 / one);
    fanout += std::string(fanout.empty() ? "" : ",") + "\"" + std::to_string(1 + listeners) +
              "\":" + groundcell::bench::StatsJson(us);
  }
  const std::string services = ServiceFootprint(domain);
  std::printf("\n{\"bench\":\"bus\",\"samples\":%d,\"rounds\":%d,\"records\":{%s},\"raw_readers_us\":{%s},"
              "\"services\":%s}\n",
              samples, rounds, json.c_str(), fanout.c_str(), services.c_str());
  return 0;
}
