#include "groundcell/heartbeats.hpp"

#include <memory>

namespace groundcell {

std::vector<Subscription> SubscribeHeartbeats(const HeartbeatSubscribe& subscribe, const std::vector<std::string>& services,
                                              HeartbeatHandlers handlers) {
  auto h = std::make_shared<HeartbeatHandlers>(std::move(handlers));
  std::vector<Subscription> out;
  if (services.empty()) {
    std::function<void(uint64_t)> on_deadline;
    if (h->on_deadline_missed) on_deadline = [h](uint64_t instance) { h->on_deadline_missed(instance); };
    out.push_back(subscribe([h](const groundcell::Heartbeat& hb, const SampleInfo& info) { if (h->on_beat) h->on_beat(hb, info); },
                            std::move(on_deadline), "*"));
    return out;
  }
  for (const std::string& service : services) {
    const std::string partition = HeartbeatPartition(service);
    auto on_data = [h, service, partition](const groundcell::Heartbeat& hb, const SampleInfo& info) {
      if (hb.service() != service) {
        if (h->on_forged) h->on_forged(partition, hb);
        return;
      }
      if (h->on_beat) h->on_beat(hb, info);
    };
    std::function<void(uint64_t)> on_deadline;
    if (h->on_deadline_missed) on_deadline = [h](uint64_t instance) { h->on_deadline_missed(instance); };
    out.push_back(subscribe(std::move(on_data), std::move(on_deadline), partition));
  }
  return out;
}

std::vector<Subscription> SubscribeHeartbeats(Bus& bus, const std::vector<std::string>& services,
                                              HeartbeatHandlers handlers) {
  return SubscribeHeartbeats(
      [&bus](std::function<void(const groundcell::Heartbeat&, const SampleInfo&)> on_data,
             std::function<void(uint64_t)> on_deadline, const std::string& partition) {
        return bus.Subscribe(topics::kHeartbeat, std::move(on_data), std::move(on_deadline), partition);
      },
      services, std::move(handlers));
}

}  // namespace groundcell
