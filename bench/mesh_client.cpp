#include "mesh_client.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "gcidl_fast/opsPubSubTypes.h"
#include "groundcell/clock.hpp"

namespace fs = std::filesystem;

namespace groundcell::bench {

ServiceProcesses::ServiceProcesses(const std::vector<std::string>& names, int domain, const std::string& run_dir,
                                   const std::vector<std::string>& extra_args)
    : run_dir_(run_dir) {
  const fs::path bin = fs::read_symlink("/proc/self/exe").parent_path();
  for (const std::string& name : names) {
    const std::string exe = (bin / ("gc-" + name)).string();
    if (!fs::exists(exe)) throw std::runtime_error(exe + " not found (build gc-" + name + ")");
  }
  fs::create_directories(run_dir);
  // the deployment is what runs here, as `groundcell up` tells its services: the schema gate
  // ends a turn at the furthest stage deployed (admission control), not at its deadline
  std::string deployed;
  for (const std::string& name : names) deployed += (deployed.empty() ? "" : ",") + name;
  for (const std::string& name : names) {
    const std::string exe = (bin / ("gc-" + name)).string();
    const std::string out = run_dir + "/" + name + ".out";
    std::vector<std::string> args = {exe, "--domain", std::to_string(domain), "--run-dir", run_dir,
                                     "--param", "deployed=" + deployed};
    args.insert(args.end(), extra_args.begin(), extra_args.end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGTERM);
      const int fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        ::dup2(fd, 1);
        ::dup2(fd, 2);
        ::close(fd);
      }
      ::execv(exe.c_str(), argv.data());
      ::_exit(127);
    }
    children_.emplace_back(name, pid);
  }
}

ServiceProcesses::~ServiceProcesses() {
  for (auto& [name, pid] : children_) {
    if (pid > 0) ::kill(pid, SIGTERM);
  }
  for (auto& [name, pid] : children_) {
    int status = 0;
    if (pid > 0) ::waitpid(pid, &status, 0);
  }
  std::error_code ec;
  // GROUNDCELL_BENCH_KEEP=1 keeps the services' logs and state for a look afterwards
  const char* keep = std::getenv("GROUNDCELL_BENCH_KEEP");
  if (keep == nullptr || std::string(keep) != "1") fs::remove_all(run_dir_, ec);
}

std::optional<std::string> ServiceProcesses::Dead() {
  for (auto& [name, pid] : children_) {
    int status = 0;
    if (pid > 0 && ::waitpid(pid, &status, WNOHANG) == pid) {
      pid = -1;
      return name + " (status " + std::to_string(status) + ", see " + run_dir_ + "/" + name + ".out)";
    }
  }
  return std::nullopt;
}

void ServiceProcesses::PrintOutput(std::FILE* to, size_t lines) const {
  for (const auto& [name, pid] : children_) {
    for (const std::string& file : {run_dir_ + "/" + name + ".out", run_dir_ + "/logs/" + name + ".log"}) {
      std::ifstream in(file);
      std::deque<std::string> tail;
      for (std::string line; std::getline(in, line);) {
        tail.push_back(line);
        if (tail.size() > lines) tail.pop_front();
      }
      if (tail.empty()) continue;
      std::fprintf(to, "--- %s (last %zu lines)\n", file.c_str(), tail.size());
      for (const std::string& line : tail) std::fprintf(to, "%s\n", line.c_str());
    }
  }
}

PacedRun SendPaced(int rate, int seconds, const std::function<groundcell::Instruction(long)>& make,
                   const std::function<void(long, const groundcell::Instruction&)>& send) {
  PacedRun run;
  const long total = static_cast<long>(rate) * seconds;
  run.instructions.reserve(static_cast<size_t>(total));
  for (long i = 0; i < total; ++i) run.instructions.push_back(make(i));
  const int64_t period = 1'000'000'000LL / rate;
  const auto start = std::chrono::steady_clock::now();
  run.start_ns = groundcell::MonotonicNowNs();
  for (long i = 0; i < total; ++i) {
    std::this_thread::sleep_until(start + std::chrono::nanoseconds(period * i));
    // published when sent, as `say` stamps it: made ahead, the later ones would start their turn
    // already past the end-to-end budget (the turn's deadline counts from the publication)
    groundcell::Instruction& in = run.instructions[static_cast<size_t>(i)];
    in.prov().published_wall_ns(groundcell::WallNowNs());
    send(i, in);
  }
  run.end_ns = groundcell::MonotonicNowNs();
  return run;
}

size_t PayloadFor(size_t bytes) {
  groundcell::BenchRecord r;
  r.channel(1);
  const size_t empty = SerializedBytes<groundcell::BenchRecordPubSubType>(r);
  return bytes > empty ? bytes - empty : 0;
}

}  // namespace groundcell::bench
