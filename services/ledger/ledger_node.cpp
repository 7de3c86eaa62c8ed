#include "ledger_node.hpp"

#include "groundcell/clock.hpp"
#include "groundcell/heartbeats.hpp"

namespace groundcell::ledger {

Ledger::Ledger(ServiceContext& ctx) : ctx_(ctx), core_(ctx.Param("path", ctx.options().run_dir + "/ledger.jsonl")) {
  const bool heartbeats = ctx.Param("heartbeats", "false") == "true";
  for (const TopicSpec* t : AllTopics()) {
    if (t->profile == "bench") continue;
    if (t == &topics::kHeartbeatSpec && !heartbeats) continue;
    const idl::RecordTypeInfo* type = idl::FindRecordType(t->type);
    subs_.push_back(ctx.SubscribeRaw(*t, *type, [this, t, type](const void* sample, const SampleInfo&) {
      core_.Record(t->name, *type, sample, WallNowNs());
    }, ObserverPartition(*t)));
  }
}

Ledger::~Ledger() {
  subs_.clear();
  ctx_.log().info("recorded {} records, replay hash {}", core_.count(), core_.replay_hash());
}

}  // namespace groundcell::ledger
