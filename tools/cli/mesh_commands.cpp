#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "groundcell/cell_config.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/deadlines.hpp"
#include "groundcell/error.hpp"
#include "groundcell/qos.hpp"
#include "manifest.hpp"
#include "mesh_state.hpp"
#include "supervisor.hpp"

namespace groundcell::cli {

namespace {

using launcher::MeshState;

std::string FormatAge(int64_t ns) {
  if (ns <= 0) return "-";
  char buf[32];
  const double s = static_cast<double>(ns) / 1e9;
  if (s < 1.0) {
    std::snprintf(buf, sizeof buf, "%.0f ms", s * 1000.0);
  } else if (s < 120.0) {
    std::snprintf(buf, sizeof buf, "%.1f s", s);
  } else {
    std::snprintf(buf, sizeof buf, "%.0f min", s / 60.0);
  }
  return buf;
}

void PrintTable(const MeshState& st) {
  const int64_t now = WallNowNs();
  std::printf("mesh on domain %d, run dir %s, supervisor pid %d: %s\n", st.domain, st.run_dir.c_str(),
              st.supervisor_pid, st.phase.c_str());
  if (st.pki_dir.empty()) {
    std::printf("*** SECURITY OFF (up --insecure): plain DDS; any participant on domain %d can read every record and "
                "act as any gate ***\n",
                st.domain);
  } else {
    std::printf("security: DDS Security on (PKI-DH, access control, AES-GCM-GMAC), PKI %s\n", st.pki_dir.c_str());
  }
  std::printf("%-20s %8s %10s %12s %9s  %s\n", "SERVICE", "PID", "UPTIME", "HEARTBEAT", "RESTARTS", "STATE");
  for (const auto& r : st.services) {
    const std::string pid = r.pid > 0 ? std::to_string(r.pid) : "-";
    const std::string up = r.pid > 0 ? FormatAge(now - r.started_wall_ns) : "-";
    const bool hb_current = r.pid > 0 && r.heartbeat_pid == r.pid && r.last_heartbeat_wall_ns > 0;
    const int64_t age = now - r.last_heartbeat_wall_ns;
    std::string hb = hb_current ? FormatAge(std::max<int64_t>(1, age)) + " ago" : "none";
    if (hb_current && !launcher::HeartbeatCurrent(r, now)) hb += " STALE";
    std::string state = r.state;
    if (!r.last_exit.empty()) state += " (last " + r.last_exit + ")";
    std::printf("%-20s %8s %10s %12s %9d  %s\n", r.name.c_str(), pid.c_str(), up.c_str(), hb.c_str(), r.restarts,
                state.c_str());
  }
}

/** The state of a live mesh, or nullopt with a message printed. */
std::optional<MeshState> LiveMesh(const MeshLocation& where, const char* cmd) {
  auto st = launcher::ReadMeshState(where.run_dir);
  if (!st) {
    std::fprintf(stderr, "groundcell %s: no mesh is up on domain %d (no %s)\n", cmd, where.domain,
                 launcher::StateFile(where.run_dir).c_str());
    return std::nullopt;
  }
  if (!launcher::ProcessAlive(st->supervisor_pid)) {
    std::fprintf(stderr, "groundcell %s: the supervisor (pid %d) of the mesh in %s is gone; state is stale\n", cmd,
                 st->supervisor_pid, where.run_dir.c_str());
    return std::nullopt;
  }
  return st;
}

bool WaitGone(int pid, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (launcher::ProcessAlive(pid)) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

}  // namespace

std::string BinDir() { return std::filesystem::read_symlink("/proc/self/exe").parent_path().string(); }

std::vector<std::string> HostShare(const launcher::Manifest& manifest, const std::vector<std::string>& only) {
  std::vector<std::string> names;
  for (const auto& s : manifest.services) names.push_back(s.name);
  if (only.empty()) return names;
  if (only == std::vector<std::string>{"none"}) return {};
  for (const std::string& o : only) {
    if (std::find(names.begin(), names.end(), o) == names.end()) {
      std::string all;
      for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
      throw Error("--services: no service '" + o + "' in " + manifest.file + " (" + all + ")");
    }
  }
  std::vector<std::string> share;
  for (const auto& n : names) {
    if (std::find(only.begin(), only.end(), n) != only.end()) share.push_back(n);
  }
  return share;
}

int Up(const UpOptions& o) {
  launcher::Manifest manifest;
  std::vector<std::string> deployed;  // the whole deployment, of which this host runs a share
  std::string cell;
  std::string pki_dir;
  try {
    manifest = launcher::LoadManifest(o.manifest);
    const std::vector<std::string> share = HostShare(manifest, o.services);
    for (const auto& s : manifest.services) deployed.push_back(s.name);
    if (share.empty()) throw Error("--services none: nothing to start");
    std::erase_if(manifest.services, [&](const launcher::ServiceSpec& s) {
      return std::find(share.begin(), share.end(), s.name) == share.end();
    });
    for (const auto& s : manifest.services) launcher::ResolveExec(s.exec, BinDir());
    // the cell every service will load: checked here, so a bad cell stops `up` with its error
    const std::string cell_file = o.cell.empty() ? DefaultCellFile() : o.cell;
    if (!std::filesystem::is_regular_file(cell_file)) throw Error(cell_file + ": no such cell file");
    const CellConfig loaded = LoadCell(cell_file);
    cell = std::filesystem::absolute(cell_file).string();
    if (!o.insecure) {
      pki_dir = std::filesystem::absolute(o.pki_dir.empty() ? DefaultPkiDir(loaded.id) : o.pki_dir).string();
      const std::string said = EnsurePki(pki_dir, loaded, deployed, o.consoles);
      if (!said.empty()) std::fprintf(stderr, "groundcell up: %s\n", said.c_str());
    }
    if (!std::filesystem::is_regular_file(o.qos_file)) throw Error(o.qos_file + ": no such QoS profile file");
    const QosLibrary qos = QosLibrary::LoadFastDdsXml(o.qos_file);
    // the transport enforces the cell's budgets only if the topics' profiles carry them
    if (const auto m = BudgetQosMismatches(loaded.budgets, qos); !m.empty()) {
      throw Error(cell_file + ": budgets do not match the QoS profiles of " + o.qos_file + ": " + m.front() +
                  (m.size() > 1 ? " (+" + std::to_string(m.size() - 1) + " more)" : ""));
    }
    // a stopped service must be restarted before its peers drop its participant (lease minus one
    // announcement after it fell silent), or it would come back half-connected
    const auto dropped_after = qos.ParticipantDroppedAfter("groundcell.participant");
    if (dropped_after) {
      const double drop_s = std::chrono::duration<double>(*dropped_after).count();
      const double kill_s = manifest.stall_restart_s + 2.0 * manifest.heartbeat_ms / 1000.0;
      if (kill_s >= drop_s) {
        throw Error(manifest.file + ": stall_restart (" + FormatDuration(std::chrono::nanoseconds(static_cast<int64_t>(manifest.stall_restart_s * 1e9))) +
                    ") plus two heartbeat periods must be shorter than the participant lease minus one announcement (" +
                    FormatDuration(std::chrono::nanoseconds(static_cast<int64_t>(drop_s * 1e9))) + " in " + o.qos_file +
                    "): a service stopped that long comes back half-connected");
      }
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell up: %s\n", e.what());
    return 2;
  }
  if (auto st = launcher::ReadMeshState(o.where.run_dir)) {
    if (launcher::ProcessAlive(st->supervisor_pid)) {
      std::fprintf(stderr, "groundcell up: a mesh is already up on domain %d (supervisor pid %d); run groundcell down\n",
                   st->domain, st->supervisor_pid);
      return 1;
    }
    std::filesystem::remove(launcher::StateFile(o.where.run_dir));
  }
  std::filesystem::create_directories(o.where.run_dir + "/logs");
  launcher::SupervisorOptions so{o.where.domain, std::filesystem::absolute(o.where.run_dir).string(),
                                 std::filesystem::absolute(o.qos_file).string(), cell, BinDir(), {}, deployed,
                                 pki_dir};
  if (o.insecure) {
    std::fprintf(stderr,
                 "groundcell up: WARNING: --insecure: plain DDS on domain %d; any participant on it can read every "
                 "record and act as any gate (for debugging only)\n",
                 o.where.domain);
  }
  for (const std::string& r : o.frame_roots) {
    if (!std::filesystem::is_directory(r)) {
      std::fprintf(stderr, "groundcell up: --frame-root %s: no such directory\n", r.c_str());
      return 2;
    }
    if (r.find(':') != std::string::npos) {
      std::fprintf(stderr, "groundcell up: --frame-root %s: a directory name with ':' is not supported\n", r.c_str());
      return 2;
    }
    so.frame_roots.push_back(std::filesystem::weakly_canonical(std::filesystem::absolute(r)).string());
  }
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    std::perror("groundcell up: fork");
    return 1;
  }
  if (pid == 0) {
    ::setsid();
    const int out = ::open((so.run_dir + "/logs/supervisor.out").c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    const int nul = ::open("/dev/null", O_RDONLY);
    if (out >= 0) {
      ::dup2(out, 1);
      ::dup2(out, 2);
    }
    if (nul >= 0) ::dup2(nul, 0);
    int rc = 1;
    try {
      rc = launcher::Supervisor(manifest, so).Run();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "supervisor: %s\n", e.what());
    }
    std::fflush(nullptr);
    ::_exit(rc);
  }
  // Wait for every service to be running with a heartbeat.
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.timeout_s);
  for (;;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::optional<MeshState> st;
    try {
      st = launcher::ReadMeshState(so.run_dir);
    } catch (const Error&) {
      continue;  // being rewritten
    }
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      std::fprintf(stderr, "groundcell up: the supervisor exited during start-up; see %s/logs/supervisor.out\n",
                   so.run_dir.c_str());
      return 1;
    }
    if (st && st->supervisor_pid == pid && st->phase == "up") {
      PrintTable(*st);
      return 0;
    }
    if ((st && st->supervisor_pid == pid && st->phase == "failed") || std::chrono::steady_clock::now() > end) {
      if (st) PrintTable(*st);
      std::fprintf(stderr, "groundcell up: the mesh did not come up (%s); stopping it. Logs: %s/logs\n",
                   st && st->phase == "failed" ? "a service failed" : "timeout", so.run_dir.c_str());
      ::kill(pid, SIGTERM);
      ::waitpid(pid, &status, 0);
      return 1;
    }
  }
}

int Down(const DownOptions& o) {
  std::optional<MeshState> st;
  try {
    st = launcher::ReadMeshState(o.where.run_dir);
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell down: %s\n", e.what());
    return 1;
  }
  if (!st) {
    std::fprintf(stderr, "groundcell down: no mesh is up on domain %d\n", o.where.domain);
    return 1;
  }
  std::vector<int> pids;
  for (const auto& r : st->services) {
    if (r.pid > 0) pids.push_back(r.pid);
  }
  if (launcher::ProcessAlive(st->supervisor_pid)) {
    ::kill(st->supervisor_pid, SIGTERM);
    if (!WaitGone(st->supervisor_pid, o.timeout_s)) {
      std::fprintf(stderr, "groundcell down: supervisor pid %d did not stop in %.0f s; killing its process group\n",
                   st->supervisor_pid, o.timeout_s);
      ::kill(-st->supervisor_pid, SIGKILL);
      WaitGone(st->supervisor_pid, 2.0);
    }
  }
  int orphans = 0;
  for (int pid : pids) {
    if (launcher::ProcessAlive(pid)) {
      ::kill(pid, SIGKILL);
      ++orphans;
    }
  }
  if (orphans > 0) {
    launcher::CleanSharedMemory();
    std::fprintf(stderr, "groundcell down: killed %d service process(es) left behind\n", orphans);
  }
  std::filesystem::remove(launcher::StateFile(o.where.run_dir));
  std::printf("mesh on domain %d is down (%zu services stopped)\n", st->domain, st->services.size());
  return orphans > 0 ? 1 : 0;
}

int Status(const StatusOptions& o) {
  std::optional<MeshState> st;
  try {
    st = LiveMesh(o.where, "status");
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell status: %s\n", e.what());
    return 1;
  }
  if (!st) return 1;
  if (o.json) {
    const int64_t now = WallNowNs();
    nlohmann::ordered_json j;
    j["domain"] = st->domain;
    j["phase"] = st->phase;
    j["supervisor_pid"] = st->supervisor_pid;
    j["security"] = st->pki_dir.empty() ? nlohmann::ordered_json{{"on", false}, {"mode", "insecure"}}
                                        : nlohmann::ordered_json{{"on", true}, {"pki", st->pki_dir}};
    j["services"] = nlohmann::ordered_json::array();
    for (const auto& r : st->services) {
      nlohmann::ordered_json s;
      s["name"] = r.name;
      s["pid"] = r.pid;
      s["uptime_s"] = r.pid > 0 ? static_cast<double>(now - r.started_wall_ns) / 1e9 : 0.0;
      const bool hb = r.pid > 0 && r.heartbeat_pid == r.pid && r.last_heartbeat_wall_ns > 0;
      s["heartbeat_age_s"] = hb ? nlohmann::ordered_json(static_cast<double>(now - r.last_heartbeat_wall_ns) / 1e9)
                                : nlohmann::ordered_json(nullptr);
      s["heartbeat_stale"] = hb && !launcher::HeartbeatCurrent(r, now);
      s["restarts"] = r.restarts;
      s["state"] = r.state;
      s["last_exit"] = r.last_exit;
      s["stall_kills"] = r.stall_kills;
      s["last_stall"] = r.last_stall;
      j["services"].push_back(s);
    }
    std::printf("%s\n", j.dump().c_str());
  } else {
    PrintTable(*st);
  }
  return st->phase == "up" ? 0 : 1;
}

}  // namespace groundcell::cli
