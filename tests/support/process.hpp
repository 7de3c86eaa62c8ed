// Helpers for cross-process tests: run a command and capture its output, or start one in the
// background and read its output as it comes.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace groundcell::testing {

struct CommandResult {
  int exit_code = -1;  // -1 when killed by the timeout or a signal
  std::string out;
  std::string err;
};

/** Path of a binary built by this tree (build/bin). */
std::string Bin(const std::string& name);

/** Runs argv with extra environment variables; kills it after `timeout`. */
CommandResult Run(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env = {},
                  std::chrono::milliseconds timeout = std::chrono::seconds(60));

/** A process started in the background with its stdout on a pipe. */
class Background {
 public:
  Background(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env = {});
  ~Background();
  Background(const Background&) = delete;
  Background& operator=(const Background&) = delete;

  pid_t pid() const { return pid_; }
  /** Next full line of stdout, or false at EOF or after `timeout`. */
  bool ReadLine(std::string& line, std::chrono::milliseconds timeout);
  /** Waits for exit; returns the exit code or -1 (signal, timeout). */
  int Wait(std::chrono::milliseconds timeout);

 private:
  pid_t pid_ = -1;
  int out_fd_ = -1;
  std::string buffer_;
  bool exited_ = false;
  int code_ = -1;
};

/**
 * The last `lines` lines of every service log (*.log) under `run_dir`/logs, each headed by its
 * file name: printed when a cross-process test fails, so that a failure on CI can be read.
 */
std::string LogTails(const std::string& run_dir, size_t lines = 40);

/**
 * Every service's log lines of `run_dir` merged in time order, the discovery chatter
 * ("participant ... discovered/dropped", readers and writers matched) left out: what the mesh did, in the order it did it.
 * The last `lines` of them.
 */
std::string LogTimeline(const std::string& run_dir, size_t lines = 150);

/** Entries of /dev/shm. */
std::vector<std::string> ShmEntries();
/** Target of /proc/<pid>/exe, or "" when the process is gone. */
std::string ExeOf(pid_t pid);

}  // namespace groundcell::testing
