#include "fault_injection.hpp"

#include <signal.h>

#include <chrono>
#include <cstring>

#include "groundcell/clock.hpp"
#include "groundcell/error.hpp"
#include "groundcell/injected_faults.hpp"
#include "mesh_state.hpp"

namespace groundcell::cli {

namespace {

void Signal(int pid, int sig, const std::string& service) {
  if (::kill(pid, sig) != 0) {
    throw Error("cannot signal " + service + " (pid " + std::to_string(pid) + "): " + std::strerror(errno));
  }
}

}  // namespace

FaultInjector::FaultInjector(std::string run_dir) : run_dir_(std::move(run_dir)) {}

FaultInjector::~FaultInjector() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    closing_ = true;
  }
  cv_.notify_all();
  for (std::thread& t : threads_) t.join();
}

int FaultInjector::Pid(const std::string& service) const {
  const auto st = launcher::ReadMeshState(run_dir_);
  if (!st || !launcher::ProcessAlive(st->supervisor_pid)) throw Error("no mesh is up in " + run_dir_);
  for (const auto& s : st->services) {
    if (s.name != service) continue;
    if (s.pid <= 0 || !launcher::ProcessAlive(s.pid))
      throw Error("service " + service + " is not running (" + s.state + ")");
    return s.pid;
  }
  std::string names;
  for (const auto& s : st->services) names += (names.empty() ? "" : ", ") + s.name;
  throw Error("the mesh has no service '" + service + "' (it runs " + names + ")");
}

InjectedFault FaultInjector::Kill(const std::string& service) {
  InjectedFault f{"kill", service, Pid(service), WallNowNs()};
  Signal(f.pid, SIGKILL, service);
  f.end_wall_ns = f.begin_wall_ns;
  return f;
}

InjectedFault FaultInjector::Stop(const std::string& service, double for_s, bool wait) {
  InjectedFault f{"stop", service, Pid(service), WallNowNs()};
  f.for_s = for_s;
  Signal(f.pid, SIGSTOP, service);
  size_t index = 0;
  {
    std::lock_guard<std::mutex> lock(mu_);
    index = stopped_.size();
    stopped_.push_back({f.pid, f.begin_wall_ns, 0});
    threads_.emplace_back([this, index, for_s] { ContinueLater(index, for_s); });
  }
  if (wait) f.end_wall_ns = AwaitContinued(f);
  return f;
}

void FaultInjector::ContinueLater(size_t index, double for_s) {
  std::unique_lock<std::mutex> lock(mu_);
  // an injector that closes early (the run ends, ^C) never leaves a process stopped
  cv_.wait_for(lock, std::chrono::duration<double>(for_s), [this] { return closing_; });
  Stopped& s = stopped_[index];
  // the supervisor may have killed it meanwhile (a stop past stall_restart): then nothing to continue
  if (launcher::ProcessStopped(s.pid)) ::kill(s.pid, SIGCONT);
  s.continued_wall_ns = WallNowNs();
  cv_.notify_all();
}

int64_t FaultInjector::AwaitContinued(const InjectedFault& f) {
  std::unique_lock<std::mutex> lock(mu_);
  for (;;) {
    for (const Stopped& s : stopped_) {
      if (s.pid == f.pid && s.begin_wall_ns == f.begin_wall_ns && s.continued_wall_ns != 0) return s.continued_wall_ns;
    }
    cv_.wait(lock);
  }
}

InjectedFault FaultInjector::Delay(const std::string& service, int64_t delay_ms) {
  InjectedFault f{delay_ms > 0 ? "delay" : "clear", service, Pid(service), WallNowNs()};
  f.delay_ms = delay_ms;
  WriteInjectedFaults(InjectedFaultsFile(run_dir_, service), InjectedFaults{delay_ms});
  Signal(f.pid, SIGUSR1, service);
  f.end_wall_ns = f.begin_wall_ns;
  return f;
}

std::optional<int64_t> FaultInjector::AwaitBack(const std::string& service, int64_t since_wall_ns,
                                                double timeout_s) const {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  do {
    try {
      if (const auto st = launcher::ReadMeshState(run_dir_)) {
        for (const auto& s : st->services) {
          if (s.name == service && s.state == "running" && launcher::HeartbeatCurrent(s, WallNowNs()) &&
              s.last_heartbeat_wall_ns > since_wall_ns) {
            return s.last_heartbeat_wall_ns;
          }
        }
      }
    } catch (const Error&) {
      // the state file is rewritten atomically; a failed read is retried
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  } while (std::chrono::steady_clock::now() < end);
  return std::nullopt;
}

}  // namespace groundcell::cli
