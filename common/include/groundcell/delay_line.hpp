// A delay line: work posted with a due time runs on a thread of its own once that time has come,
// in due order. ServiceContext puts a service's inputs through one when a fault delays them
// (docs/faults.md); otherwise it is idle.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <thread>

namespace groundcell {

class DelayLine {
 public:
  DelayLine();
  ~DelayLine();
  DelayLine(const DelayLine&) = delete;
  DelayLine& operator=(const DelayLine&) = delete;

  /** Runs `work` at monotonic time `due_ns` (at once when that has passed); equal times keep their order. */
  void Post(int64_t due_ns, std::function<void()> work);
  /** Drops what waits and ends the thread; a running item finishes first. Idempotent. */
  void Stop();

 private:
  void Loop();

  std::mutex mu_;
  std::condition_variable cv_;
  std::multimap<int64_t, std::function<void()>> due_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace groundcell
