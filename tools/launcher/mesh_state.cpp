#include "mesh_state.hpp"

#include <signal.h>

#include <cerrno>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "groundcell/error.hpp"

namespace groundcell::launcher {

std::string StateFile(const std::string& run_dir) { return run_dir + "/mesh.json"; }

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ServiceRuntime, name, exec, pid, started_wall_ns, restarts, state, last_exit,
                                   last_heartbeat_wall_ns, heartbeat_pid, stall_kills, last_stall)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(MeshState, supervisor_pid, domain, manifest, cell, run_dir, pki_dir, started_wall_ns,
                                   updated_wall_ns, phase, message, services)

void WriteMeshState(const MeshState& s) {
  const std::string path = StateFile(s.run_dir);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << nlohmann::json(s).dump(2) << "\n";
    if (!out) throw Error(tmp + ": cannot write the mesh state");
  }
  std::filesystem::rename(tmp, path);
}

std::optional<MeshState> ReadMeshState(const std::string& run_dir) {
  const std::string path = StateFile(run_dir);
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    return nlohmann::json::parse(in).get<MeshState>();
  } catch (const nlohmann::json::exception& e) {
    throw Error(path + ": unreadable mesh state (" + e.what() + ")");
  }
}

namespace {

/** The state letter of /proc/<pid>/stat (R, S, D, T, t, Z...), or 0 when it cannot be read. */
char ProcState(int pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return 0;
  const auto close = line.rfind(')');
  return close == std::string::npos || close + 2 >= line.size() ? 0 : line[close + 2];
}

}  // namespace

bool ProcessAlive(int pid) {
  if (pid <= 0) return false;
  if (::kill(pid, 0) != 0 && errno != EPERM) return false;
  // a zombie is not alive (its parent may never reap it, e.g. when PID 1 does not)
  const char state = ProcState(pid);
  return state != 0 && state != 'Z';
}

bool ProcessStopped(int pid) {
  const char state = pid > 0 ? ProcState(pid) : 0;
  return state == 'T' || state == 't';
}

}  // namespace groundcell::launcher
