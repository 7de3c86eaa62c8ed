#include "ledger_node.hpp"

#include "groundcell/clock.hpp"
#include "groundcell/heartbeats.hpp"

namespace groundcell::ledger {

Ledger::Ledger(ServiceContext& ctx) : ctx_(ctx), core_(ctx.Param("path", ctx.options().run_dir + "/ledger.mcap")) {
  const bool heartbeats = ctx.Param("heartbeats", "false") == "true";
  for (const TopicSpec* t : AllTopics()) {
    if (t->profile == "bench") continue;
    if (t == &topics::kHeartbeatSpec && !heartbeats) continue;
    const idl::RecordTypeInfo* type = idl::FindRecordType(t->type);
    core_.AddTopic(*t, *type);
    subs_.push_back(ctx.SubscribeRaw(
        *t, *type,
        [this, t, type](const void* sample, const SampleInfo& info) {
          core_.Record(t->name, *type, sample, WallNowNs(), info.source_wall_ns, info.cdr);
        },
        ObserverPartition(*t), /*want_cdr=*/true));
  }
  ctx_.log().info("recording into {}", core_.path());
}

void Ledger::Tick() { core_.FlushIfOlder(WallNowNs(), kFlushAgeNs); }

Ledger::~Ledger() {
  subs_.clear();
  try {
    core_.Close();
    ctx_.log().info("recorded {} records into {}, replay hash {}", core_.count(), core_.path(), core_.replay_hash());
  } catch (const Error& e) {
    ctx_.log().error("{}", e.what());
  }
}

}  // namespace groundcell::ledger
