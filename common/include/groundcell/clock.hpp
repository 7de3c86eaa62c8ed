// Host wall clock. Recording-clock times are plain seconds (double) carried in records.
#pragma once

#include <chrono>
#include <cstdint>

namespace groundcell {

/** Nanoseconds since the Unix epoch (the IDL WallClockNs). */
inline int64_t WallNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

/** Monotonic nanoseconds, for durations and latency. */
inline int64_t MonotonicNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace groundcell
