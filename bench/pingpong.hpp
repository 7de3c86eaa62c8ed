// What the benchmarks share: a ping-pong between this process and an echo process (the same
// executable run with `--echo KIND --domain D`), its raw Fast DDS implementation (the baseline
// every benchmark reports its ratios against), and the latency summary.
//
// A ping travels to the echo process, which writes it back as a pong; one-way latency = RTT / 2.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gc_records_fast.hpp"

namespace groundcell::bench {

/** Ping-pong endpoints: pings out and pongs in, or (echo) pings in and pongs out. */
class PingPong {
 public:
  virtual ~PingPong() = default;
  virtual void Send(const groundcell::BenchRecord& r) = 0;
  virtual int Matched() = 0;
  std::function<void(const groundcell::BenchRecord&)> on_receive;
};

/** Endpoints of one kind ("raw", "bus", ...) on `domain`. */
using PingPongFactory = std::function<std::unique_ptr<PingPong>(int domain, bool echo)>;

/**
 * Raw Fast DDS calls, no groundcell bus: topics gc/bench/ping and gc/bench/pong, writer and
 * reader profile "bench" of the QoS file, participant profile "groundcell.participant".
 */
std::unique_ptr<PingPong> MakeRawPingPong(int domain, bool echo);

/** The echo process: writes back every ping until SIGTERM. Returns its exit code. */
int RunEcho(const PingPongFactory& make, int domain);

/** Samples every benchmark makes and drops before it measures (Measure's ping-pongs included). */
inline constexpr int kWarmup = 200;

struct Stats {
  double p50, p95, p99, max;
};

/** Percentiles of `us` (not empty). */
Stats Summarize(std::vector<double> us);

/** {"n":..,"p50":..,"p95":..,"p99":..,"max":..} of `us` (microseconds); "null" when empty: what bench/run-all reads. */
std::string StatsJson(const std::vector<double>& us);

/**
 * One-way latencies (us) of `samples` ping-pongs of a BenchRecord with `payload` bytes, after
 * kWarmup warm-up ones. Starts this executable as the echo process (`--echo kind --domain domain`,
 * which its main must hand to RunEcho) and stops it afterwards. With `listeners`, that many more
 * processes (`--echo listener --domain domain`, for RunListener) read both topics, so each write
 * goes to 1 + listeners readers, as a gate's output goes to the next gate and the others reading
 * its topic.
 */
std::vector<double> Measure(const std::string& kind, const PingPongFactory& make, int domain, size_t payload,
                            int samples, int listeners = 0);

/** A process that only reads gc/bench/ping and gc/bench/pong until SIGTERM (Measure's listeners). */
int RunListener(int domain);

}  // namespace groundcell::bench
