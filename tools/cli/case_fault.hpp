// One suite case's fault, run around the case's turns by `groundcell run` (docs/faults.md):
// injected before the instruction, at a time after it, or when the case's first record on a
// topic is seen; ended (a stop continued, a delay cleared); then the service is waited for until
// it is back in full service, and the recovery time is measured.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <thread>

#include "fault_injection.hpp"
#include "link_loss.hpp"
#include "pipeline_client.hpp"
#include "run_case.hpp"

namespace groundcell::cli {

class CaseFaultRun {
 public:
  /** `spans_hosts`: some services of the mesh run on other hosts (a drop has links to act on). */
  CaseFaultRun(const CaseFault& fault, FaultInjector& inject, PipelineClient& client, double timeout_s,
               bool spans_hosts);
  ~CaseFaultRun();
  CaseFaultRun(const CaseFaultRun&) = delete;
  CaseFaultRun& operator=(const CaseFaultRun&) = delete;

  /** Injects a fault timed before the instruction, then waits until the instruction is due. */
  void BeforeInstruction();
  /** Arms a fault timed after the instruction `root`, published at `said_wall_ns`, or on one of its records. */
  void AfterInstruction(uint64_t root, int64_t said_wall_ns);
  /** After the case's turns: ends the fault and waits until the service is back; what happened. */
  FaultRecord Finish();

 private:
  void Inject();
  int Restarts() const;

  FaultRecord record_;
  FaultInjector& inject_;
  PipelineClient& client_;
  double timeout_s_;
  bool spans_hosts_;
  LinkLoss loss_;
  int restarts_before_ = 0;
  int64_t said_wall_ns_ = 0;
  std::mutex mu_;
  InjectedFault injected_;
  std::atomic<bool> turns_done_{false};
  std::thread armed_;
};

}  // namespace groundcell::cli
