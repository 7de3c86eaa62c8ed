// The deployment manifest (deploy/cell.yaml): which services make up the mesh, how each is
// started and restarted. Loaded strictly (see docs/formats/manifest.md).
#pragma once

#include <string>
#include <vector>

namespace groundcell::launcher {

enum class RestartPolicy { kAlways, kOnFailure, kNever };

struct ServiceSpec {
  std::string name;
  std::string exec;               // binary name beside the groundcell CLI, or an absolute path
  std::vector<std::string> args;  // extra arguments after the common ones
  RestartPolicy restart = RestartPolicy::kOnFailure;
  int max_restarts = 5;
  double restart_backoff_s = 0.2;
  double stop_timeout_s = 5.0;
  /** Scheduling niceness, -20 (first) to 19; below 0 needs root (else the service runs at 0, said in its log). */
  int nice = 0;
};

struct Manifest {
  std::string file;
  std::string name;
  int version = 1;
  int heartbeat_ms = 100;
  /**
   * A running service silent (no heartbeat) or stalled (work waiting, nothing moving) for this
   * long is killed and restarted. It must be shorter than the participant lease: a process
   * stopped past the lease comes back half-connected (docs/architecture.md, "Stalls").
   */
  double stall_restart_s = 2.0;
  std::vector<ServiceSpec> services;
};

/** Loads and validates a manifest; throws ConfigError (file, line, key) on any problem. */
Manifest LoadManifest(const std::string& path);

const char* ToString(RestartPolicy p);

}  // namespace groundcell::launcher
