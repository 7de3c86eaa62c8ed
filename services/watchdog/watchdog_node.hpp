// The watchdog process. It subscribes to every heartbeat with the heartbeat profile's DEADLINE
// QoS and publishes a ServiceState whenever a service appears, is lost, stalls, stops or comes
// back. It also follows every turn in flight (instruction and pipeline topics, verdicts) and
// closes a turn whose stage did not answer by its record's expiry: reject(gate_unavailable)
// when that stage's service is lost, stalled or not running, else reject(deadline_missed). The
// watchdog is itself watched: the supervisor restarts it when it dies or falls silent, and it
// rebuilds the turns in flight from the topics' transient-local history.
#pragma once

#include <optional>

#include "groundcell/service.hpp"
#include "inflight_core.hpp"
#include "watchdog_core.hpp"

namespace groundcell::watchdog {

class Watchdog : public Service {
 public:
  static constexpr const char* kName = "watchdog";
  static constexpr Stage kStage = STAGE_WATCHDOG;
  /** It closes every turn, also one whose records reach it past their lifespan. */
  static constexpr bool kObserver = true;

  explicit Watchdog(ServiceContext& ctx);
  std::chrono::milliseconds TickPeriod() const override { return std::chrono::milliseconds(10); }
  void Tick() override;

 private:
  void Publish(const std::optional<groundcell::ServiceState>& change);
  template <class T>
  void Follow(const Topic<T>& topic);

  ServiceContext& ctx_;
  uint32_t stall_ms_;
  WatchdogCore core_;
  std::optional<InflightCore> inflight_;  // absent when the deployment was not named (--param deployed=)
  Writer<groundcell::ServiceState> state_;
  Writer<groundcell::GateVerdict> verdicts_;
  std::vector<Subscription> heartbeats_;  // one per deployed service (groundcell/heartbeats.hpp)
  std::vector<Subscription> turns_;
  /**
   * How late this watchdog has been reading the records it follows (their publication to its
   * callback, the largest in the last second): a turn is closed only after its expiry plus the
   * grace plus this lag, so a record published in time but read late still ends the turn, and a
   * turn never gets the watchdog's close as a second outcome.
   */
  void NoteLag(int64_t source_wall_ns, int64_t now_wall_ns);
  int64_t lag_ns_ = 0;
  int64_t lag_since_ns_ = 0;
};

}  // namespace groundcell::watchdog
