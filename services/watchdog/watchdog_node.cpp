#include "watchdog_node.hpp"

#include "gc_records_fast.hpp"
#include "groundcell/clock.hpp"

namespace groundcell::watchdog {

Watchdog::Watchdog(ServiceContext& ctx) : ctx_(ctx), state_(ctx.Advertise(topics::kServiceState)) {
  heartbeats_ = ctx.Subscribe(
      topics::kHeartbeat,
      [this](const groundcell::Heartbeat& hb, const SampleInfo& info) {
        Publish(core_.OnHeartbeat(hb, info.instance, WallNowNs()));
      },
      [this](uint64_t instance) { Publish(core_.OnDeadlineMissed(instance, WallNowNs())); });
}

void Watchdog::Publish(const std::optional<groundcell::ServiceState>& change) {
  if (!change) return;
  ctx_.log().info("{} {} -> {}: {}", change->service(), idl::ToString(change->previous()),
                  idl::ToString(change->health()), change->detail());
  state_.Write(*change);
}

}  // namespace groundcell::watchdog
