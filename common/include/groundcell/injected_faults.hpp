// Faults injected into a running service from outside (`groundcell fault`, `groundcell run`):
// a small JSON file per service, <run_dir>/state/<service>.faults, read by the service when it
// starts and whenever it gets SIGUSR1. Only who may signal the process (its user, root) can
// inject a fault, the same authority as kill -9; nothing on the DDS domain can.
#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace groundcell {

struct InjectedFaults {
  int64_t input_delay_ms = 0;  // every input handed over this much later (0..60000)
  bool operator==(const InjectedFaults&) const = default;
};

/**
 * An execution fault of one dialogue (a suite case's `faults: {exec_fail: K}` or
 * `{exec_overrun: K}`): the controller stub's step K fails, or overruns its deadline. `groundcell
 * run` writes every case's into <run_dir>/state/execution.faults before the cases; the stub reads
 * the file each time it accepts a Sent.
 */
struct ExecutionFault {
  uint32_t fail_step = 0;     // 0: none
  uint32_t overrun_step = 0;  // 0: none
  bool operator==(const ExecutionFault&) const = default;
};

/** <run_dir>/state/execution.faults */
std::string ExecutionFaultsFile(const std::string& run_dir);
/** The execution faults by dialogue in `path`; none when it does not exist. Throws Error naming the file and what is wrong. */
std::map<std::string, ExecutionFault> ReadExecutionFaults(const std::string& path);
/** Writes `faults` to `path` atomically (creating its directory). */
void WriteExecutionFaults(const std::string& path, const std::map<std::string, ExecutionFault>& faults);

/** <run_dir>/state/<service>.faults */
std::string InjectedFaultsFile(const std::string& run_dir, const std::string& service);
/** The faults in `path`; none when the file does not exist. Throws Error naming the file and what is wrong. */
InjectedFaults ReadInjectedFaults(const std::string& path);
/** Writes `f` to `path` atomically (creating its directory). */
void WriteInjectedFaults(const std::string& path, const InjectedFaults& f);

}  // namespace groundcell
