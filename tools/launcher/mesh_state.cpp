#include "mesh_state.hpp"

#include <signal.h>

#include <cerrno>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "groundcell/error.hpp"

namespace groundcell::launcher {

std::string StateFile(const std::string& run_dir) { return run_dir + "/mesh.json"; }

void WriteMeshState(const MeshState& s) {
  nlohmann::ordered_json j;
  j["supervisor_pid"] = s.supervisor_pid;
  j["domain"] = s.domain;
  j["manifest"] = s.manifest;
  j["cell"] = s.cell;
  j["run_dir"] = s.run_dir;
  j["started_wall_ns"] = s.started_wall_ns;
  j["updated_wall_ns"] = s.updated_wall_ns;
  j["phase"] = s.phase;
  j["message"] = s.message;
  j["services"] = nlohmann::ordered_json::array();
  for (const ServiceRuntime& r : s.services) {
    nlohmann::ordered_json o;
    o["name"] = r.name;
    o["exec"] = r.exec;
    o["pid"] = r.pid;
    o["started_wall_ns"] = r.started_wall_ns;
    o["restarts"] = r.restarts;
    o["state"] = r.state;
    o["last_exit"] = r.last_exit;
    o["last_heartbeat_wall_ns"] = r.last_heartbeat_wall_ns;
    o["heartbeat_pid"] = r.heartbeat_pid;
    j["services"].push_back(o);
  }
  const std::string path = StateFile(s.run_dir);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << j.dump(2) << "\n";
    if (!out) throw Error(tmp + ": cannot write the mesh state");
  }
  std::filesystem::rename(tmp, path);
}

std::optional<MeshState> ReadMeshState(const std::string& run_dir) {
  const std::string path = StateFile(run_dir);
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    MeshState s;
    s.supervisor_pid = j.at("supervisor_pid").get<int>();
    s.domain = j.at("domain").get<int>();
    s.manifest = j.at("manifest").get<std::string>();
    s.cell = j.at("cell").get<std::string>();
    s.run_dir = j.at("run_dir").get<std::string>();
    s.started_wall_ns = j.at("started_wall_ns").get<int64_t>();
    s.updated_wall_ns = j.at("updated_wall_ns").get<int64_t>();
    s.phase = j.at("phase").get<std::string>();
    s.message = j.at("message").get<std::string>();
    for (const auto& o : j.at("services")) {
      ServiceRuntime r;
      r.name = o.at("name").get<std::string>();
      r.exec = o.at("exec").get<std::string>();
      r.pid = o.at("pid").get<int>();
      r.started_wall_ns = o.at("started_wall_ns").get<int64_t>();
      r.restarts = o.at("restarts").get<int>();
      r.state = o.at("state").get<std::string>();
      r.last_exit = o.at("last_exit").get<std::string>();
      r.last_heartbeat_wall_ns = o.at("last_heartbeat_wall_ns").get<int64_t>();
      r.heartbeat_pid = o.at("heartbeat_pid").get<int>();
      s.services.push_back(r);
    }
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw Error(path + ": unreadable mesh state (" + e.what() + ")");
  }
}

bool ProcessAlive(int pid) {
  if (pid <= 0) return false;
  if (::kill(pid, 0) != 0 && errno != EPERM) return false;
  // a zombie is not alive (its parent may never reap it, e.g. when PID 1 does not)
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const auto close = line.rfind(')');
  return close == std::string::npos || close + 2 >= line.size() || line[close + 2] != 'Z';
}

}  // namespace groundcell::launcher
