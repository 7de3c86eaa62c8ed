// Watchdog logic without DDS: heartbeats and deadline misses in, service-state changes out.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gcidl_fast/ops.h"

namespace groundcell::watchdog {

class WatchdogCore {
 public:
  /** `stall_ms`: a service whose oldest pending input is older than this is stalled, whatever its heartbeats. */
  explicit WatchdogCore(uint32_t stall_ms = 1000) : stall_ms_(stall_ms) {}

  /** A heartbeat arrived on `instance`; returns the state change it causes, if any. */
  std::optional<groundcell::ServiceState> OnHeartbeat(const groundcell::Heartbeat& hb, uint64_t instance,
                                                      int64_t now_wall_ns);
  /** The heartbeat deadline of `instance` passed; an alive service becomes LOST. */
  std::optional<groundcell::ServiceState> OnDeadlineMissed(uint64_t instance, int64_t now_wall_ns);
  /** Current state of every service seen so far, by name. */
  std::vector<groundcell::ServiceState> States() const;
  /** The health of the service named `service`; HEALTH_STATE_NONE if never seen. */
  groundcell::HealthState HealthOf(const std::string& service) const;
  /**
   * Since when (wall ns) `service` has been available without a break: alive, one process. 0
   * when it is unavailable now or was never seen. A turn that waited on a service from before
   * that time waited on a service that was lost, stopped or restarting meanwhile.
   */
  int64_t AvailableSince(const std::string& service) const;

 private:
  struct Entry {
    std::string service;
    uint64_t key = 0;
    groundcell::HealthState health = groundcell::HEALTH_STATE_NONE;
    uint32_t pid = 0;
    uint64_t last_seq = 0;
    int64_t last_heartbeat_wall_ns = 0;
    uint64_t processed = 0;
    uint32_t pending = 0;
    uint32_t oldest_pending_ms = 0;
    int64_t available_since_wall_ns = 0;  // 0 while unavailable
  };
  groundcell::ServiceState Change(Entry& e, groundcell::HealthState to, int64_t now_wall_ns, const std::string& detail);

  uint32_t stall_ms_;
  std::map<uint64_t, Entry> by_key_;
  std::map<uint64_t, uint64_t> key_of_instance_;
};

}  // namespace groundcell::watchdog
