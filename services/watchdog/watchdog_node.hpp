// The watchdog process: subscribes to every heartbeat with the heartbeat profile's DEADLINE QoS
// and publishes a ServiceState whenever a service appears, is lost, stops or comes back.
#pragma once

#include "groundcell/service.hpp"
#include "watchdog_core.hpp"

namespace groundcell::watchdog {

class Watchdog : public Service {
 public:
  static constexpr const char* kName = "watchdog";
  static constexpr Stage kStage = STAGE_WATCHDOG;

  explicit Watchdog(ServiceContext& ctx);

 private:
  void Publish(const std::optional<groundcell::ServiceState>& change);

  ServiceContext& ctx_;
  WatchdogCore core_;
  Writer<groundcell::ServiceState> state_;
  Subscription heartbeats_;
};

}  // namespace groundcell::watchdog
