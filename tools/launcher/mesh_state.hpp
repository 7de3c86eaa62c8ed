// The supervisor's view of a running mesh, shared with `groundcell status` and `down` through
// <run_dir>/mesh.json (written atomically).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace groundcell::launcher {

struct ServiceRuntime {
  std::string name;
  std::string exec;
  int pid = 0;                       // 0 while not running
  int64_t started_wall_ns = 0;
  int restarts = 0;
  std::string state = "starting";    // starting | running | restarting | failed | stopped
  std::string last_exit;             // "exit 1", "signal 9", ""
  int64_t last_heartbeat_wall_ns = 0;
  int heartbeat_pid = 0;             // pid in the last heartbeat
  int stall_kills = 0;               // times the supervisor killed it for silence (stopped or hung)
  std::string last_stall;            // why, the last time
};

struct MeshState {
  int supervisor_pid = 0;
  int domain = 0;
  std::string manifest;
  std::string cell;
  std::string run_dir;
  /** DDS Security: the PKI every participant of the mesh authenticates with; empty: plain DDS (`up --insecure`). */
  std::string pki_dir;
  int64_t started_wall_ns = 0;
  int64_t updated_wall_ns = 0;
  std::string phase = "starting";    // starting | up | failed | stopping | stopped
  std::string message;
  std::vector<ServiceRuntime> services;
};

/** A heartbeat older than this (several periods and the supervisor's 200 ms state writes) is stale. */
inline constexpr int64_t kStaleHeartbeatNs = 1'000'000'000;

/** Whether `r` runs and its own heartbeat (from its current pid) is younger than kStaleHeartbeatNs at `now_wall_ns`. */
inline bool HeartbeatCurrent(const ServiceRuntime& r, int64_t now_wall_ns) {
  return r.pid > 0 && r.heartbeat_pid == r.pid && r.last_heartbeat_wall_ns > 0 &&
         now_wall_ns - r.last_heartbeat_wall_ns <= kStaleHeartbeatNs;
}

std::string StateFile(const std::string& run_dir);
void WriteMeshState(const MeshState& s);
/** nullopt when there is no state file; throws Error when it is unreadable. */
std::optional<MeshState> ReadMeshState(const std::string& run_dir);
bool ProcessAlive(int pid);
/** Whether `pid` is stopped (SIGSTOP, or stopped by a debugger): it runs no thread at all. */
bool ProcessStopped(int pid);

}  // namespace groundcell::launcher
