// The supervisor: the daemon behind `groundcell up`. It starts one OS process per service of the
// manifest, restarts them by policy, watches their heartbeats, keeps <run_dir>/mesh.json current
// and, on SIGTERM, stops them all and cleans up (no orphans, no shared-memory leftovers).
#pragma once

#include <string>
#include <vector>

#include "manifest.hpp"
#include "mesh_state.hpp"

namespace groundcell::launcher {

struct SupervisorOptions {
  int domain = 0;
  std::string run_dir;
  std::string qos_file;
  std::string cell;
  std::string bin_dir;  // where service binaries live
  std::vector<std::string> frame_roots;  // more directories perception may read recordings from
  /** The whole deployment when this supervisor runs one host's share of it; empty: its manifest's services. */
  std::vector<std::string> deployed;
  /** DDS Security: the cell's PKI, each service's identity its name, the supervisor's `supervisor`; empty: plain DDS (--insecure). */
  std::string pki_dir;
};

/** Absolute path of a manifest `exec` entry, or Error when it is not an executable file. */
std::string ResolveExec(const std::string& exec, const std::string& bin_dir);

class Supervisor {
 public:
  Supervisor(Manifest manifest, SupervisorOptions options);
  /** Runs until SIGTERM/SIGINT; returns the exit code. Call in the daemon process only. */
  int Run();

 private:
  struct Impl;
  Manifest manifest_;
  SupervisorOptions options_;
};

/**
 * Removes Fast DDS shared-memory segments and ports that no live process holds (what
 * `fastdds shm clean` does, plus port files whose lock file is already gone). Returns the
 * number of files removed.
 */
int CleanSharedMemory(const std::string& shm_dir = "/dev/shm");

}  // namespace groundcell::launcher
