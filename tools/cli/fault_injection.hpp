// Faults injected into the services of a running mesh (docs/faults.md): kill -9, SIGSTOP for a
// while, and an input delay (a file the service re-reads on SIGUSR1). Used by `groundcell fault`
// and by `groundcell run` for a suite case's `faults:`. Injecting needs what kill(1) needs.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace groundcell::cli {

/** What was injected, and when (wall clock ns). */
struct InjectedFault {
  std::string kind;  // kill | stop | delay | clear
  std::string service;
  int pid = 0;  // the process it went to
  int64_t begin_wall_ns = 0;
  int64_t end_wall_ns = 0;  // stop: when it was continued (0 until then); kill, delay: begin
  double for_s = 0;
  int64_t delay_ms = 0;
};

class FaultInjector {
 public:
  explicit FaultInjector(std::string run_dir);
  /** Continues every process this injector stopped and has not continued yet. */
  ~FaultInjector();
  FaultInjector(const FaultInjector&) = delete;
  FaultInjector& operator=(const FaultInjector&) = delete;

  const std::string& run_dir() const { return run_dir_; }
  /** The pid of `service` now; throws Error when no mesh runs there or the service does not run. */
  int Pid(const std::string& service) const;
  /** SIGKILL to the service's process (the supervisor restarts it by its policy). */
  InjectedFault Kill(const std::string& service);
  /**
   * SIGSTOP now and SIGCONT `for_s` later from a thread of this injector, unless the process is no
   * longer stopped (the supervisor killed it). `wait`: block until it is continued.
   */
  InjectedFault Stop(const std::string& service, double for_s, bool wait);
  /** Every input of the service handed over `delay_ms` later from now on; 0 clears it. */
  InjectedFault Delay(const std::string& service, int64_t delay_ms);
  /** When the stop of `f` ended (wall ns); waits for it. */
  int64_t AwaitContinued(const InjectedFault& f);
  /**
   * Waits until `service` runs again and has sent a heartbeat from its current process after
   * `since_wall_ns`, as the supervisor saw it; returns that heartbeat's wall time, nullopt after
   * `timeout_s`.
   */
  std::optional<int64_t> AwaitBack(const std::string& service, int64_t since_wall_ns, double timeout_s) const;

 private:
  struct Stopped {
    int pid = 0;
    int64_t begin_wall_ns = 0;
    int64_t continued_wall_ns = 0;  // 0 until it is continued
  };
  void ContinueLater(size_t index, double for_s);

  std::string run_dir_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  bool closing_ = false;
  std::vector<Stopped> stopped_;
  std::vector<std::thread> threads_;
};

}  // namespace groundcell::cli
