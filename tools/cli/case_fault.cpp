#include "case_fault.hpp"

#include <chrono>

#include "groundcell/clock.hpp"
#include "groundcell/error.hpp"
#include "mesh_state.hpp"

namespace groundcell::cli {

namespace {

/** How long a restarted or continued service is given to rediscover its peers before the next case. */
constexpr auto kSettle = std::chrono::milliseconds(300);

double MsBetween(int64_t from_ns, int64_t to_ns) {
  return static_cast<double>(to_ns - from_ns) / 1e6;
}

}  // namespace

CaseFaultRun::CaseFaultRun(const CaseFault& fault, FaultInjector& inject, PipelineClient& client, double timeout_s,
                           bool spans_hosts)
    : inject_(inject), client_(client), timeout_s_(timeout_s), spans_hosts_(spans_hosts) {
  record_.spec = fault;
  restarts_before_ = Restarts();
}

CaseFaultRun::~CaseFaultRun() {
  turns_done_ = true;
  if (armed_.joinable()) armed_.join();
}

int CaseFaultRun::Restarts() const {
  try {
    if (const auto st = launcher::ReadMeshState(inject_.run_dir())) {
      for (const auto& s : st->services) {
        if (s.name == record_.spec.service) return s.restarts;
      }
    }
  } catch (const Error&) {
    // counted from the next read
  }
  return 0;
}

void CaseFaultRun::Inject() {
  const CaseFault& f = record_.spec;
  try {
    InjectedFault done;
    if (f.kind == "kill") done = inject_.Kill(f.service);
    if (f.kind == "stop") done = inject_.Stop(f.service, f.for_s, false);
    if (f.kind == "delay") done = inject_.Delay(f.service, f.delay_ms);
    if (f.kind == "drop") {
      if (!spans_hosts_) {
        throw Error("drop is loss on the links between hosts, and every service of this run is on this host "
                    "(run the others elsewhere and start this host's share with --services)");
      }
      loss_.Apply(f.drop);
      done = {"drop", "", 0, WallNowNs()};
    }
    std::lock_guard<std::mutex> lock(mu_);
    injected_ = done;
    record_.injected = true;
    record_.pid = done.pid;
  } catch (const Error& e) {
    std::lock_guard<std::mutex> lock(mu_);
    record_.note = std::string("not injected: ") + e.what();
  }
}

void CaseFaultRun::BeforeInstruction() {
  const CaseFault& f = record_.spec;
  if (f.kind == "drop") {
    Inject();  // for the whole case: the observation crosses the links too
    return;
  }
  if (!f.on_record.empty() || f.at_s >= 0) return;
  Inject();
  std::this_thread::sleep_for(std::chrono::duration<double>(-f.at_s));
}

void CaseFaultRun::AfterInstruction(uint64_t root, int64_t said_wall_ns) {
  said_wall_ns_ = said_wall_ns;
  const CaseFault& f = record_.spec;
  if (f.kind == "drop" || (f.on_record.empty() && f.at_s < 0)) return;
  armed_ = std::thread([this, root, f] {
    if (f.on_record.empty()) {
      // a time after the instruction: injected then even if the turn has ended (the fault hits the mesh, not the turn)
      const int64_t due = said_wall_ns_ + static_cast<int64_t>(f.at_s * 1e9);
      while (WallNowNs() < due) std::this_thread::sleep_for(std::chrono::microseconds(200));
      Inject();
      return;
    }
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s_);
    while (std::chrono::steady_clock::now() < end) {
      for (const Observed& rec : client_.RecordsOf(root)) {
        if (rec.topic == f.on_record) {
          Inject();
          return;
        }
      }
      if (turns_done_) break;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    std::lock_guard<std::mutex> lock(mu_);
    record_.note = "not injected: the case published no record on " + f.on_record;
  });
}

FaultRecord CaseFaultRun::Finish() {
  turns_done_ = true;
  if (armed_.joinable()) armed_.join();
  const CaseFault& f = record_.spec;
  if (!record_.injected) return record_;
  record_.injected_ms = MsBetween(said_wall_ns_, injected_.begin_wall_ns);
  int64_t ended = injected_.begin_wall_ns;
  if (f.kind == "stop") ended = inject_.AwaitContinued(injected_);
  if (f.kind == "drop") {
    try {
      loss_.Clear();
    } catch (const Error& e) {
      record_.note = std::string("loss not cleared: ") + e.what();
    }
    ended = WallNowNs();
  }
  if (f.kind == "delay") {
    // inputs still held keep their delay: let them drain before the next case
    try {
      ended = inject_.Delay(f.service, 0).begin_wall_ns;
    } catch (const Error& e) {
      record_.note = std::string("delay not cleared: ") + e.what();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(f.delay_ms));
  }
  record_.ended_ms = MsBetween(said_wall_ns_, ended);
  if (f.kind == "delay" || f.kind == "drop") {
    record_.recovery_ms = 0;
  } else if (const auto back = client_.AwaitHeartbeat(f.service, ended, 30.0,
                                                      f.kind == "kill" ? static_cast<uint32_t>(injected_.pid) : 0)) {
    // back: its first heartbeat after the fault ended (from a new process after a kill), as this
    // client received it; then as the supervisor sees it, so the next case finds the mesh whole
    record_.recovery_ms = MsBetween(ended, *back);
    if (!inject_.AwaitBack(f.service, ended, 30.0)) {
      record_.recovery_ms.reset();
      record_.note = "the supervisor did not see " + f.service + " back within 30 s";
    }
  } else {
    record_.note = f.service + " was not back in full service 30 s after the fault ended";
  }
  std::this_thread::sleep_for(kSettle);
  record_.restarts = Restarts() - restarts_before_;
  return record_;
}

}  // namespace groundcell::cli
