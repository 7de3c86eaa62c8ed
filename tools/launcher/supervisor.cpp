#include "supervisor.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>

#include "groundcell/clock.hpp"
#include "groundcell/error.hpp"
#include "groundcell/fastdds_bus.hpp"
#include "groundcell/heartbeats.hpp"
#include "groundcell/logging.hpp"
#include "groundcell/run_paths.hpp"

namespace groundcell::launcher {

namespace {

/** A service that runs (not stopped) with no heartbeat this long is hung. */
constexpr int64_t kHungRestartNs = 10'000'000'000;

std::string DescribeExit(int status) {
  if (WIFEXITED(status)) return "exit " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "signal " + std::to_string(WTERMSIG(status));
  return "status " + std::to_string(status);
}

bool Failed(int status) { return !(WIFEXITED(status) && WEXITSTATUS(status) == 0); }

/** argv and output path of one service, prepared before fork (no allocation after it). */
struct Launch {
  std::vector<std::string> args;
  std::vector<char*> argv;
  std::string out_path;
};

}  // namespace

std::string ResolveExec(const std::string& exec, const std::string& bin_dir) {
  const std::filesystem::path p = exec.find('/') == std::string::npos ? std::filesystem::path(bin_dir) / exec
                                                                       : std::filesystem::path(exec);
  if (::access(p.c_str(), X_OK) != 0 || !std::filesystem::is_regular_file(p)) {
    throw Error("service binary '" + exec + "' not found or not executable (looked at " + p.string() + ")");
  }
  return p.string();
}

int CleanSharedMemory(const std::string& shm_dir) {
  // Fast DDS keeps a lock file beside each segment and port, flock()ed while the owner lives:
  // "<name>_el" (segments, ports opened exclusively) or "<name>_sl" (ports opened shared, each
  // listener holding a shared lock). A lock we can take, or a port with no lock file at all,
  // belongs to no one.
  namespace fs = std::filesystem;
  int removed = 0;
  std::error_code ec;
  auto remove = [&](const fs::path& p) {
    if (fs::remove(p, ec)) ++removed;
  };
  auto held = [](const fs::path& p) {
    const int fd = ::open(p.c_str(), O_RDWR);
    if (fd < 0) return true;  // cannot tell: leave it alone
    const bool locked = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
    ::close(fd);
    return locked;
  };
  auto ends_with = [](const std::string& s, std::string_view suffix) {
    return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(shm_dir, ec)) entries.push_back(e.path());
  for (const fs::path& p : entries) {
    const std::string name = p.filename().string();
    if (name.rfind("fastrtps_", 0) != 0) continue;
    const bool exclusive_lock = ends_with(name, "_el");
    if (exclusive_lock || ends_with(name, "_sl")) {
      if (held(p)) continue;
      const std::string base = name.substr(0, name.size() - 3);
      // the port may still be open in the other mode
      const fs::path other = fs::path(shm_dir) / (base + (exclusive_lock ? "_sl" : "_el"));
      if (fs::exists(other) && held(other)) continue;
      remove(p);
      remove(fs::path(shm_dir) / base);
      remove(fs::path(shm_dir) / ("sem." + base + "_mutex"));
    } else if (name.rfind("fastrtps_port", 0) == 0 && !fs::exists(fs::path(shm_dir) / (name + "_el")) &&
               !fs::exists(fs::path(shm_dir) / (name + "_sl"))) {
      remove(p);
      remove(fs::path(shm_dir) / ("sem." + name + "_mutex"));
    }
  }
  return removed;
}

Supervisor::Supervisor(Manifest manifest, SupervisorOptions options)
    : manifest_(std::move(manifest)), options_(std::move(options)) {}

int Supervisor::Run() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGCHLD);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);

  const std::string log_dir = options_.run_dir + "/logs";
  std::filesystem::create_directories(log_dir);
  {
    // a new mesh: what services kept across restarts of the previous one does not apply to it
    std::error_code ec;
    std::filesystem::remove_all(ServiceStateDir(options_.run_dir), ec);
  }
  auto log = MakeJsonLogger("supervisor", log_dir + "/supervisor.log");
  const pid_t self = ::getpid();

  MeshState st;
  st.supervisor_pid = self;
  st.domain = options_.domain;
  st.manifest = manifest_.file;
  st.cell = options_.cell;
  st.run_dir = options_.run_dir;
  st.pki_dir = options_.pki_dir;
  st.started_wall_ns = WallNowNs();

  // every service knows the whole deployment (the watchdog: where a turn ends), also the
  // services of other hosts when this supervisor runs one host's share
  std::vector<std::string> names = options_.deployed;
  if (names.empty()) {
    for (const ServiceSpec& spec : manifest_.services) names.push_back(spec.name);
  }
  std::string deployed;
  for (const std::string& name : names) deployed += (deployed.empty() ? "" : ",") + name;
  std::vector<Launch> launches(manifest_.services.size());
  std::vector<int64_t> restart_at(manifest_.services.size(), 0);
  for (size_t i = 0; i < manifest_.services.size(); ++i) {
    const ServiceSpec& spec = manifest_.services[i];
    ServiceRuntime r;
    r.name = spec.name;
    r.exec = ResolveExec(spec.exec, options_.bin_dir);
    st.services.push_back(r);
    Launch& l = launches[i];
    l.args = {r.exec, "--name", spec.name, "--domain", std::to_string(options_.domain), "--qos", options_.qos_file,
              "--run-dir", options_.run_dir, "--log-dir", log_dir, "--heartbeat-ms",
              std::to_string(manifest_.heartbeat_ms)};
    if (!options_.cell.empty()) {
      l.args.push_back("--cell");
      l.args.push_back(options_.cell);
    }
    if (!options_.pki_dir.empty()) {
      l.args.push_back("--pki");
      l.args.push_back(options_.pki_dir);
    }
    l.args.push_back("--param");
    l.args.push_back("deployed=" + deployed);
    if (!options_.frame_roots.empty()) {
      std::string roots;
      for (const std::string& r : options_.frame_roots) roots += (roots.empty() ? "" : ":") + r;
      l.args.push_back("--param");
      l.args.push_back("frame_roots=" + roots);
    }
    for (const std::string& a : spec.args) l.args.push_back(a);
    for (std::string& a : l.args) l.argv.push_back(a.data());
    l.argv.push_back(nullptr);
    l.out_path = log_dir + "/" + spec.name + ".out";
  }

  std::mutex hb_mu;
  std::map<std::string, std::pair<int64_t, int>> last_hb;  // service -> (wall ns, pid)
  std::unique_ptr<FastDdsBus> bus;
  std::vector<Subscription> hb_sub;
  std::vector<std::string> beating;  // this host's services: each heard only in its own partition
  for (const ServiceSpec& spec : manifest_.services) beating.push_back(spec.name);
  auto join = [&] {
    hb_sub.clear();
    bus = std::make_unique<FastDdsBus>(
        FastDdsBusOptions{options_.domain, options_.qos_file, "groundcell.participant", "supervisor", nullptr, false,
                          nullptr, DdsIdentity{options_.pki_dir, "supervisor"}});
    HeartbeatHandlers h;
    h.on_beat = [&](const groundcell::Heartbeat& hb, const SampleInfo&) {
      std::lock_guard<std::mutex> lock(hb_mu);
      last_hb[hb.service().to_string()] = {WallNowNs(), static_cast<int>(hb.pid())};
    };
    h.on_forged = [&](const std::string& partition, const groundcell::Heartbeat& hb) {
      log->warn("a heartbeat for {} in {}'s partition: dropped", hb.service().to_string(), partition);
    };
    hb_sub = SubscribeHeartbeats(*bus, beating, std::move(h));
  };
  join();
  // A stopped service (SIGSTOP) silent this long is killed and restarted before its peers' lease
  // on its participant runs out, since a process that outlives that lease stopped comes back
  // half-connected (its peers forget its endpoints and are never told them again). A service that
  // runs but is silent is starved (a flooded machine) or hung: it still reads its peers'
  // announcements, so it cannot end half-connected, and killing it would only add a restart to
  // the load; it is killed as hung after kHungRestartNs.
  const int64_t stall_ns = static_cast<int64_t>(manifest_.stall_restart_s * 1e9);
  int64_t last_iteration = MonotonicNowNs();
  int64_t judge_after_wall = 0;  // no stall judgements before this (after the supervisor's own stall)

  auto spawn = [&](size_t i) {
    ServiceRuntime& r = st.services[i];
    Launch& l = launches[i];
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (::getppid() != self) ::_exit(127);
      sigset_t none;
      sigemptyset(&none);
      ::sigprocmask(SIG_SETMASK, &none, nullptr);
      const int out = ::open(l.out_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      const int nul = ::open("/dev/null", O_RDONLY);
      if (out >= 0) {
        ::dup2(out, 1);
        ::dup2(out, 2);
      }
      if (nul >= 0) ::dup2(nul, 0);
      if (const int nice = manifest_.services[i].nice; nice != 0 && ::setpriority(PRIO_PROCESS, 0, nice) != 0) {
        const std::string why = "supervisor: nice " + std::to_string(nice) + " not applied: " + std::strerror(errno) + "\n";
        if (::write(2, why.data(), why.size()) < 0) {
          // nothing more to say: the service starts at its inherited niceness
        }
      }
      ::execv(l.argv[0], l.argv.data());
      ::_exit(127);
    }
    if (pid < 0) {
      log->error("{}: fork failed", r.name);
      r.state = "failed";
      return;
    }
    r.pid = pid;
    r.started_wall_ns = WallNowNs();
    r.state = "starting";
    log->info("{}: started pid {}", r.name, pid);
  };

  for (size_t i = 0; i < st.services.size(); ++i) spawn(i);

  int64_t last_write = 0;
  bool stop = false;
  while (!stop) {
    timespec ts{0, 100 * 1000 * 1000};
    siginfo_t info;
    const int sig = ::sigtimedwait(&set, &info, &ts);
    if (sig == SIGTERM || sig == SIGINT || sig == SIGHUP) stop = true;
    const int64_t iteration = MonotonicNowNs();
    if (iteration - last_iteration > stall_ns) {
      // the supervisor itself was stopped: its peers may have dropped its participant, and the
      // heartbeat ages it holds measure its own silence, not the services'
      log->warn("the supervisor was stopped for {:.1f} s; rejoining DDS and giving every service a fresh {:.1f} s",
                static_cast<double>(iteration - last_iteration) / 1e9, manifest_.stall_restart_s);
      join();
      judge_after_wall = WallNowNs() + stall_ns;
    }
    last_iteration = iteration;
    int status = 0;
    pid_t pid;
    while ((pid = ::waitpid(-1, &status, WNOHANG)) > 0) {
      for (size_t i = 0; i < st.services.size(); ++i) {
        ServiceRuntime& r = st.services[i];
        if (r.pid != pid) continue;
        const ServiceSpec& spec = manifest_.services[i];
        r.pid = 0;
        r.last_exit = DescribeExit(status);
        const bool want = !stop && (spec.restart == RestartPolicy::kAlways ||
                                    (spec.restart == RestartPolicy::kOnFailure && Failed(status)));
        if (want && r.restarts < spec.max_restarts) {
          r.state = "restarting";
          restart_at[i] = MonotonicNowNs() + static_cast<int64_t>(spec.restart_backoff_s * 1e9);
          log->warn("{}: pid {} ended ({}); restart {} of {}", r.name, pid, r.last_exit, r.restarts + 1,
                    spec.max_restarts);
        } else {
          r.state = Failed(status) ? "failed" : "stopped";
          log->warn("{}: pid {} ended ({}); not restarted", r.name, pid, r.last_exit);
        }
      }
    }
    const int64_t now = MonotonicNowNs();
    for (size_t i = 0; i < st.services.size() && !stop; ++i) {
      ServiceRuntime& r = st.services[i];
      if (r.state == "restarting" && now >= restart_at[i]) {
        ++r.restarts;
        spawn(i);
      }
    }
    bool all_up = true;
    bool any_failed = false;
    {
      std::lock_guard<std::mutex> lock(hb_mu);
      for (ServiceRuntime& r : st.services) {
        auto it = last_hb.find(r.name);
        if (it != last_hb.end()) {
          r.last_heartbeat_wall_ns = it->second.first;
          r.heartbeat_pid = it->second.second;
          if (r.state == "starting" && r.heartbeat_pid == r.pid) r.state = "running";
        }
        const int64_t wall_now = WallNowNs();
        const int64_t silent = wall_now - r.last_heartbeat_wall_ns;
        const bool judged = !stop && r.state == "running" && r.pid > 0 && r.heartbeat_pid == r.pid &&
                            wall_now > judge_after_wall;
        const bool stopped = judged && silent > stall_ns && ProcessStopped(r.pid);
        if (stopped || (judged && silent > kHungRestartNs)) {
          char why[160];
          std::snprintf(why, sizeof why, "no heartbeat for %.1f s (%s)", static_cast<double>(silent) / 1e9,
                        stopped ? "stopped" : "running but hung");
          log->warn("{}: {}; killing pid {} to restart it", r.name, why, r.pid);
          ::kill(r.pid, SIGKILL);
          r.state = "killed";
          ++r.stall_kills;
          r.last_stall = why;
        }
        all_up = all_up && r.state == "running";
        any_failed = any_failed || r.state == "failed";
      }
    }
    st.phase = any_failed ? "failed" : (all_up ? "up" : (st.phase == "starting" ? "starting" : "degraded"));
    const int64_t wall = WallNowNs();
    if (wall - last_write > 200 * 1000 * 1000 || stop) {
      st.updated_wall_ns = wall;
      WriteMeshState(st);
      last_write = wall;
    }
  }

  log->info("stopping {} services", st.services.size());
  st.phase = "stopping";
  WriteMeshState(st);
  double timeout_s = 0;
  for (size_t i = st.services.size(); i-- > 0;) {
    timeout_s = std::max(timeout_s, manifest_.services[i].stop_timeout_s);
    if (st.services[i].pid > 0) ::kill(st.services[i].pid, SIGTERM);
  }
  const int64_t deadline = MonotonicNowNs() + static_cast<int64_t>(timeout_s * 1e9);
  auto running = [&] {
    int n = 0;
    for (const ServiceRuntime& r : st.services) n += r.pid > 0 ? 1 : 0;
    return n;
  };
  auto reap = [&](int flags) {
    int status = 0;
    pid_t pid;
    while ((pid = ::waitpid(-1, &status, flags)) > 0) {
      for (ServiceRuntime& r : st.services) {
        if (r.pid == pid) {
          r.pid = 0;
          r.last_exit = DescribeExit(status);
          r.state = "stopped";
          log->info("{}: stopped ({})", r.name, r.last_exit);
        }
      }
      if (flags == 0 && running() == 0) break;
    }
  };
  while (running() > 0 && MonotonicNowNs() < deadline) {
    reap(WNOHANG);
    if (running() > 0) ::usleep(20 * 1000);
  }
  for (ServiceRuntime& r : st.services) {
    if (r.pid > 0) {
      log->warn("{}: did not stop within {} s; killing pid {}", r.name, timeout_s, r.pid);
      ::kill(r.pid, SIGKILL);
    }
  }
  if (running() > 0) reap(0);
  hb_sub.clear();
  bus.reset();
  CleanSharedMemory();
  st.phase = "stopped";
  st.updated_wall_ns = WallNowNs();
  WriteMeshState(st);
  log->info("all services stopped");
  return 0;
}

}  // namespace groundcell::launcher
