// Where a hop's time goes: named durations a process records while it works, off unless the
// environment variable GROUNDCELL_SPANS names a directory. A service writes what it recorded to
// GROUNDCELL_SPANS/<name>.spans.json when it stops (docs/performance.md, "Spans"); the benchmarks
// read those files and print the budget of every hop.
//
// Disabled, a span costs one relaxed atomic load. Enabled, one steady_clock read at each end and a
// short critical section to append the sample (at most kMaxSamples are kept per name).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

namespace groundcell::spans {

inline constexpr size_t kMaxSamples = 200000;

namespace detail {
extern std::atomic<bool> g_enabled;
}

/** Whether spans are being recorded (GROUNDCELL_SPANS was set when the process started, or Enable). */
inline bool Enabled() { return detail::g_enabled.load(std::memory_order_relaxed); }
/** Records from now on, whatever the environment (tests, benchmarks in process). */
void Enable();

inline int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

/** One sample of `name`, `ns` long (negative durations, from clocks of two processes, are kept as 0). */
void Record(std::string_view name, int64_t ns);

/** Records the time from its construction to its destruction as `name` (a literal: it is not copied). */
class Scope {
 public:
  explicit Scope(const char* name) : name_(name), start_(Enabled() ? NowNs() : 0) {}
  ~Scope() {
    if (start_ != 0) Record(name_, NowNs() - start_);
  }
  Scope(const Scope&) = delete;
  Scope& operator=(const Scope&) = delete;

 private:
  const char* name_;
  int64_t start_;
};

/** Calls `f` and records its time as `name`; returns what it returns. */
template <class F>
auto Timed(const char* name, F&& f) {
  Scope span(name);
  return f();
}

/**
 * Every name recorded so far as JSON: {"name": {"count", "mean_us", "p50_us", "p95_us", "p99_us",
 * "max_us"}, ...}, names sorted. Count and mean are over every sample; the percentiles and the
 * maximum over the first kMaxSamples of each name (a process keeps at most 1.6 MB per name).
 */
std::string SummaryJson();

/**
 * Writes SummaryJson to GROUNDCELL_SPANS/<service>.spans.json (atomically: a temporary file
 * renamed). Does nothing when spans are off; returns what went wrong, "" when written or off.
 */
std::string Dump(const std::string& service);

}  // namespace groundcell::spans
