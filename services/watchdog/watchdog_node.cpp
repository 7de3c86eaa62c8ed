#include "watchdog_node.hpp"

#include <algorithm>

#include "gc_records_fast.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/deadlines.hpp"
#include "groundcell/heartbeats.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/service_cell.hpp"

namespace groundcell::watchdog {

namespace {

/** A service whose oldest input waits longer than every stage's budget (plus a heartbeat or two) is stalled. */
uint32_t StallMs(const CellConfig& cell) {
  double longest = 0;
  for (const auto& [stage, s] : cell.budgets.stage_s) longest = std::max(longest, s);
  return static_cast<uint32_t>(longest * 1000.0) + 250;
}

bool Unavailable(HealthState h) {
  return h == HEALTH_STATE_NONE || h == HEALTH_STATE_LOST || h == HEALTH_STATE_STALLED || h == HEALTH_STATE_STOPPED;
}

/** Turns closed per tick while a record waits for the service mutex. */
constexpr size_t kCloseBatch = 8;

/**
 * How long after a writer matched one of the followed topics its transient-local history may
 * still be arriving: two heartbeat periods of the one-host profile (100 ms, qos/fastdds/
 * groundcell.xml) and the repair. A restarted gate's first verdicts race the match (docs/qos.md,
 * "Writer heartbeat"); closing its turns before they arrive gives a turn two outcomes.
 */
constexpr int64_t kLateHistoryNs = 250'000'000;

/**
 * How long after a gate's service joined the domain (restarted, or back from a stop past its
 * lease) its turns are held: it takes up inputs and writes verdicts before this watchdog has
 * matched its writers (discovery to match took up to 460 ms at 200 instructions/s).
 */
constexpr int64_t kJoinHoldNs = 1'000'000'000;

}  // namespace

Watchdog::Watchdog(ServiceContext& ctx)
    : ctx_(ctx),
      stall_ms_(StallMs(ServiceCell(ctx))),
      core_(stall_ms_),
      state_(ctx.Advertise(topics::kServiceState)),
      verdicts_(ctx.Advertise(topics::kVerdict)) {
  // one reader per deployed service, in its own partition: a heartbeat there naming another
  // service is a forgery (docs/security.md), dropped and logged
  HeartbeatHandlers h;
  h.on_beat = [this](const groundcell::Heartbeat& hb, const SampleInfo& info) {
    Publish(core_.OnHeartbeat(hb, info.instance, WallNowNs()));
  };
  h.on_deadline_missed = [this](uint64_t instance) { Publish(core_.OnDeadlineMissed(instance, WallNowNs())); };
  h.on_forged = [this](const std::string& partition, const groundcell::Heartbeat& hb) {
    ctx_.log().warn("a heartbeat for {} in {}'s partition: dropped (only {} may beat there)", hb.service().to_string(),
                    partition, partition);
  };
  std::vector<std::string> services = ctx.Deployed();
  if (services.empty()) {
    ctx.log().warn("no deployment named (--param deployed=...): heartbeats are read in every partition");
  }
  heartbeats_ = SubscribeHeartbeats(
      [&ctx](std::function<void(const groundcell::Heartbeat&, const SampleInfo&)> on_data,
             std::function<void(uint64_t)> on_deadline, const std::string& partition) {
        return ctx.Subscribe(topics::kHeartbeat, std::move(on_data), std::move(on_deadline), partition);
      },
      services, std::move(h));
  const Stage terminal = FurthestStage(ctx.Deployed());
  if (terminal == STAGE_NONE) {
    ctx.log().warn("no deployment named (--param deployed=...): turns in flight are not followed");
    return;
  }
  inflight_.emplace(terminal);
  Follow(topics::kInstruction);
  Follow(topics::kAnswer);
  Follow(topics::kCandidate);
  Follow(topics::kIntent);
  Follow(topics::kGrounded);
  Follow(topics::kFresh);
  Follow(topics::kProposal);
  Follow(topics::kProjected);
  Follow(topics::kApprovalRequest);
  Follow(topics::kSent);
  Follow(topics::kExecuted);
  Follow(topics::kEvaluation);
  turns_.push_back(ctx.Subscribe(topics::kVerdict, [this](const groundcell::GateVerdict& v, const SampleInfo& info) {
    const int64_t now = WallNowNs();
    NoteLag(info.source_wall_ns, now);
    inflight_->OnVerdict(v.prov(), now);
  }));
  ctx.log().info("following turns up to {} (stalled after {} ms of waiting work)", idl::ToString(terminal),
                 stall_ms_);
}

template <class T>
void Watchdog::Follow(const Topic<T>& topic) {
  turns_.push_back(ctx_.Subscribe(topic, [this, name = topic.spec->name](const T& r, const SampleInfo& info) {
    const int64_t now = WallNowNs();
    NoteLag(info.source_wall_ns, now);
    const int64_t late = info.source_wall_ns > 0 ? now - info.source_wall_ns : 0;
    if constexpr (requires { r.lineage(); }) {
      inflight_->OnRecord(name, r.id(), r.prov(), r.lineage(), now, late);
    } else {
      inflight_->OnRecord(name, r.id(), r.prov(), {}, now, late);
    }
  }));
}

void Watchdog::Tick() {
  if (!inflight_) return;
  const int64_t now = WallNowNs();
  if (now - lag_since_ns_ > 1'000'000'000) lag_ns_ = 0;  // the lag of the last second only
  // A record waiting for the mutex may be the answer to a turn about to be closed: with one
  // waiting, close a few turns and let it in (the next tick, 10 ms on, closes more), so a gate's
  // verdict read late is never followed by a second outcome from the watchdog.
  const size_t batch = ctx_.InputWaiting() ? kCloseBatch : SIZE_MAX;
  int64_t matched = 0;
  for (const Subscription& sub : turns_) matched = std::max(matched, sub->LastWriterMatchWallNs());
  const auto hold_until = [&](Stage stage) {
    const int64_t joined = ctx_.PeerJoinedWallNs(ServiceOfStage(stage));
    return std::max(matched > 0 ? matched + kLateHistoryNs : 0, joined > 0 ? joined + kJoinHoldNs : 0);
  };
  for (const InflightCore::Due& d : inflight_->TakeDue(now, kCloseGraceNs + lag_ns_, batch, hold_until)) {
    const std::string service = ServiceOfStage(d.waiting_on);
    const HealthState health = core_.HealthOf(service);
    // unavailable now, or at some time while the record waited for it (lost and restarted since)
    const bool interrupted = !Unavailable(health) && core_.AvailableSince(service) > d.prov.published_wall_ns();
    const bool unavailable = Unavailable(health) || interrupted;
    std::string state = " did not answer";
    if (health == HEALTH_STATE_NONE) state = " is not running";
    if (Unavailable(health) && health != HEALTH_STATE_NONE) state = " is " + std::string(idl::ToString(health));
    if (interrupted) state = " was lost or restarted while the record waited for it";
    const std::string why = service + state + ": " + d.topic + " record " + HexU64(d.record) + " " +
                            ExpiredDetail(d.prov, now);
    ctx_.log().warn("closing turn {}: {}", HexU64(d.prov.turn_id()), why);
    groundcell::GateVerdict v = MakeDeadlineVerdict(ctx_.name(), STAGE_WATCHDOG, d.record, d.prov, d.lineage,
                                                    unavailable ? REASON_GATE_UNAVAILABLE : REASON_DEADLINE_MISSED,
                                                    why, now);
    ctx_.lineage().SignAsPublisher(v);
    verdicts_.Write(v);
  }
  ctx_.progress().SetPending(inflight_->in_flight(), 0);
}

void Watchdog::NoteLag(int64_t source_wall_ns, int64_t now_wall_ns) {
  if (source_wall_ns <= 0) return;
  // at most 1 s: a watchdog that far behind still closes turns, late
  const int64_t lag = std::clamp<int64_t>(now_wall_ns - source_wall_ns, 0, 1'000'000'000);
  if (lag >= lag_ns_ || now_wall_ns - lag_since_ns_ > 1'000'000'000) {
    lag_ns_ = lag;
    lag_since_ns_ = now_wall_ns;
  }
}

void Watchdog::Publish(const std::optional<groundcell::ServiceState>& change) {
  if (!change) return;
  ctx_.log().info("{} {} -> {}: {}", change->service(), idl::ToString(change->previous()),
                  idl::ToString(change->health()), change->detail());
  state_.Write(*change);
}

}  // namespace groundcell::watchdog
