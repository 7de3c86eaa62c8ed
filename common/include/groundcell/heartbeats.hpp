// Heartbeats a service cannot send for another (docs/security.md). Each service writes its
// heartbeats in the DDS partition of its own name, and the cell's permissions grant that
// partition of gc/heartbeat to that service's identity alone; a reader listens in each service's
// partition and drops a heartbeat there that names another service. A participant holding one
// service's key can so beat only for that service, and cannot hide another's silence or make
// the watchdog's view of it flap.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "gc_records_fast.hpp"
#include "groundcell/bus.hpp"

namespace groundcell {

/** The partition of gc/heartbeat that service `service` writes in. */
inline std::string HeartbeatPartition(const std::string& service) { return service; }

/** The partition an observer of every record of `topic` reads in: every one for gc/heartbeat, else the default. */
inline std::string ObserverPartition(const TopicSpec& topic) {
  return topic.name == topics::kHeartbeatSpec.name ? "*" : "";
}

/** Service `service`'s heartbeat writer, in its own partition. */
inline Writer<groundcell::Heartbeat> AdvertiseHeartbeats(Bus& bus, const std::string& service) {
  return bus.Advertise(topics::kHeartbeat, HeartbeatPartition(service));
}

struct HeartbeatHandlers {
  std::function<void(const groundcell::Heartbeat&, const SampleInfo&)> on_beat;
  std::function<void(uint64_t instance)> on_deadline_missed;  // optional
  /** Told of a heartbeat in `partition` that names another service (dropped); optional. */
  std::function<void(const std::string& partition, const groundcell::Heartbeat&)> on_forged;
};

/**
 * One reader per service of `services`, each in that service's partition; a heartbeat naming
 * another service than its partition's goes to on_forged, never to on_beat. `subscribe` makes
 * one reader (a ServiceContext's or a bus's Subscribe with the partition). No `services` (a
 * watchdog not told its deployment, a unit test): one reader in every partition, unchecked.
 */
using HeartbeatSubscribe = std::function<Subscription(
    std::function<void(const groundcell::Heartbeat&, const SampleInfo&)>, std::function<void(uint64_t)>,
    const std::string& partition)>;
std::vector<Subscription> SubscribeHeartbeats(const HeartbeatSubscribe& subscribe, const std::vector<std::string>& services,
                                              HeartbeatHandlers handlers);

/** The same on a bus directly (the supervisor, the command line). */
std::vector<Subscription> SubscribeHeartbeats(Bus& bus, const std::vector<std::string>& services,
                                              HeartbeatHandlers handlers);

}  // namespace groundcell
