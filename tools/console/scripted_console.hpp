// The scripted approval console of `groundcell run` (issue "Approval, simulated execution and
// independent evaluation", item 2): its own DDS participant, on the same interface as the web
// console (gc/approval_request in, gc/approval_decision out). It decides only the requests of
// dialogues it was told about (a suite case's `approve:`), each as scripted: approve, deny, never
// (timeout), approve another hash (wrong_hash) or approve after the timeout (late), after a review
// time and, optionally, after the scene was observed again. Any other request is left alone.
#pragma once

#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "console_core.hpp"
#include "groundcell/fastdds_bus.hpp"
#include "groundcell/signed_lineage.hpp"

namespace groundcell::console {

class ScriptedConsole {
 public:
  /** Called (from the console's thread) to observe scene directory `scene` again for dialogue `dialogue`. */
  using ObserveAgain = std::function<void(const std::string& dialogue, const std::string& scene)>;

  /** `pki_dir`: DDS Security, as identity console-<approver> of that PKI; "": plain DDS. */
  ScriptedConsole(int domain, const std::string& qos_file, std::string approver, ObserveAgain observe_again,
                  const std::string& pki_dir = "");
  ~ScriptedConsole();
  ScriptedConsole(const ScriptedConsole&) = delete;
  ScriptedConsole& operator=(const ScriptedConsole&) = delete;

  /** Decide the requests of `dialogue` as `a` says, from now on. */
  void Expect(const std::string& dialogue, const ScriptedApproval& a);
  /** Waits until the approval gate's request writer and decision reader are matched. */
  bool WaitReady(double timeout_s);

  /** What the console did with one request. */
  struct Acted {
    uint64_t request = 0;
    uint64_t decision = 0;   // 0: it did not decide (timeout)
    std::string scripted;    // approve | deny | timeout | wrong_hash | late
    int64_t received_wall_ns = 0;
    int64_t decided_wall_ns = 0;
  };
  std::vector<Acted> ActedOn(const std::string& dialogue);
  /**
   * Waits (at most `timeout_s`) until every request of `dialogue` received so far has been acted
   * on: a late decision is made after its request ended, and belongs to its case all the same.
   */
  bool Settle(const std::string& dialogue, double timeout_s);

  static constexpr const char* kConsoleName = "scripted";

 private:
  struct Job {
    groundcell::ApprovalRequest request;
    ScriptedApproval script;
    std::optional<int64_t> at;  // when to decide
    int64_t received_wall_ns = 0;
    bool deciding = false;  // being decided, outside the lock
    bool done = false;
  };
  void OnRequest(const groundcell::ApprovalRequest& r);
  void Work();
  void Decide(Job& job);

  std::string approver_;
  ObserveAgain observe_again_;
  LineageAuthority signer_;  // signs its decisions as console-APPROVER (plain: unsigned)
  std::unique_ptr<FastDdsBus> bus_;
  Writer<groundcell::ApprovalDecision> decisions_;
  Subscription requests_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::map<std::string, ScriptedApproval> scripts_;      // by dialogue
  std::map<uint64_t, Job> jobs_;                         // by request ID
  std::map<std::string, std::vector<Acted>> acted_;      // by dialogue
  bool stop_ = false;
  std::thread worker_;
};

}  // namespace groundcell::console
