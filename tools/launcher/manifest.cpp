#include "manifest.hpp"

#include <cmath>
#include <set>

#include "groundcell/yaml_config.hpp"

namespace groundcell::launcher {

const char* ToString(RestartPolicy p) {
  switch (p) {
    case RestartPolicy::kAlways: return "always";
    case RestartPolicy::kOnFailure: return "on-failure";
    case RestartPolicy::kNever: return "never";
  }
  return "?";
}

Manifest LoadManifest(const std::string& path) {
  YamlMap root(LoadYamlFile(path), path, "");
  Manifest m;
  m.file = path;
  m.name = root.String("manifest");
  m.version = static_cast<int>(root.Int("version"));
  if (m.version != 1) root.Fail("version", "only manifest version 1 is known");
  const double hb = root.Quantity("heartbeat_period", Dimension::kTime);
  if (hb < 0.01 || hb > 10.0) root.Fail("heartbeat_period", "must be between 10 ms and 10 s");
  m.heartbeat_ms = static_cast<int>(std::lround(hb * 1000.0));
  if (root.Has("stall_restart")) {
    m.stall_restart_s = root.Quantity("stall_restart", Dimension::kTime);
    if (m.stall_restart_s < 3.0 * hb) root.Fail("stall_restart", "must be at least three heartbeat periods");
  }
  std::set<std::string> names;
  for (YamlMap& s : root.MapList("services")) {
    ServiceSpec spec;
    spec.name = s.String("name");
    if (spec.name.empty() || spec.name.size() > 32 ||
        spec.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos) {
      s.Fail("name", "service names are 1-32 characters of a-z, 0-9 and _");
    }
    if (!names.insert(spec.name).second) s.Fail("name", "service '" + spec.name + "' is listed twice");
    spec.exec = s.String("exec");
    if (spec.exec.empty()) s.Fail("exec", "must name a binary");
    if (s.Has("args")) spec.args = s.StringList("args");
    const std::string restart = s.OptString("restart").value_or("on-failure");
    if (restart == "always") {
      spec.restart = RestartPolicy::kAlways;
    } else if (restart == "on-failure") {
      spec.restart = RestartPolicy::kOnFailure;
    } else if (restart == "never") {
      spec.restart = RestartPolicy::kNever;
    } else {
      s.Fail("restart", "expected always, on-failure or never, found '" + restart + "'");
    }
    spec.max_restarts = static_cast<int>(s.OptInt("max_restarts").value_or(5));
    if (spec.max_restarts < 0 || spec.max_restarts > 1000) s.Fail("max_restarts", "must be 0..1000");
    spec.restart_backoff_s = s.OptQuantity("restart_backoff", Dimension::kTime).value_or(0.2);
    if (spec.restart_backoff_s < 0 || spec.restart_backoff_s > 60) s.Fail("restart_backoff", "must be 0..60 s");
    spec.stop_timeout_s = s.OptQuantity("stop_timeout", Dimension::kTime).value_or(5.0);
    if (spec.stop_timeout_s <= 0 || spec.stop_timeout_s > 60) s.Fail("stop_timeout", "must be above 0 and at most 60 s");
    spec.nice = static_cast<int>(s.OptInt("nice").value_or(0));
    if (spec.nice < -20 || spec.nice > 19) s.Fail("nice", "must be -20..19");
    s.Finish();
    m.services.push_back(std::move(spec));
  }
  if (m.services.empty()) root.Fail("services", "a manifest needs at least one service");
  root.Finish();
  return m;
}

}  // namespace groundcell::launcher
