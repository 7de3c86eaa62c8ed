#include "groundcell/heartbeats.hpp"

#include <memory>
#include <utility>

namespace groundcell {

std::vector<Subscription> SubscribeHeartbeats(const HeartbeatSubscribe& subscribe, const std::vector<std::string>& services,
                                              HeartbeatHandlers handlers) {
  auto h = std::make_shared<HeartbeatHandlers>(std::move(handlers));
  std::function<void(uint64_t)> on_deadline;
  if (h->on_deadline_missed) on_deadline = [h](uint64_t instance) { h->on_deadline_missed(instance); };
  // (service, partition): no service named, one reader in every partition that checks nothing
  std::vector<std::pair<std::string, std::string>> readers;
  for (const std::string& s : services) readers.emplace_back(s, HeartbeatPartition(s));
  if (readers.empty()) readers.emplace_back("", "*");
  std::vector<Subscription> out;
  for (const auto& [service, partition] : readers) {
    auto on_data = [h, service, partition](const groundcell::Heartbeat& hb, const SampleInfo& info) {
      if (!service.empty() && hb.service() != service) {
        if (h->on_forged) h->on_forged(partition, hb);
        return;
      }
      if (h->on_beat) h->on_beat(hb, info);
    };
    out.push_back(subscribe(std::move(on_data), on_deadline, partition));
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
