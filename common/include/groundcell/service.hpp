// One service runner for every groundcell process. A service is a class constructed from a
// ServiceContext; its main() is one line:
//
//   int main(int argc, char** argv) { return groundcell::RunService<Watchdog>(argc, argv); }
//
// The runner parses the common command line, sets up JSON-lines logging, creates the bus
// (Fast DDS participant with profiles from the QoS file), publishes heartbeats, calls Tick(),
// handles SIGTERM/SIGINT and shuts down gracefully (a final STOPPING heartbeat).
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "groundcell/answered_journal.hpp"
#include "groundcell/bus.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/delay_line.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/logging.hpp"
#include "groundcell/seen_ids.hpp"
#include "groundcell/signed_lineage.hpp"
#include "groundcell/spans.hpp"

namespace groundcell {

/** The command line every service accepts. */
struct ServiceOptions {
  std::string name;
  int domain = 0;
  std::string qos_file;
  std::string log_dir;
  std::string run_dir;
  std::string cell;
  int heartbeat_ms = 100;
  std::string pki_dir;  // DDS Security: the cell's PKI, the identity is `name` (docs/security.md); empty: plain
  std::map<std::string, std::string> params;  // --param key=value, service-specific
};

/**
 * What a service reports of its work in every heartbeat: health is progress, not a beat. Written
 * by the service (under its mutex), read by the runner's heartbeat.
 */
class Progress {
 public:
  /** One input finished (judged, refused or published). */
  void Processed() { processed_.fetch_add(1, std::memory_order_relaxed); }
  /** One input refused because it had expired. */
  void Expired() { expired_.fetch_add(1, std::memory_order_relaxed); }
  /** The inputs the service holds waiting, and since when (monotonic ns) the oldest has waited; 0: none. */
  void SetPending(size_t n, int64_t oldest_since_ns) {
    pending_.store(static_cast<uint32_t>(n), std::memory_order_relaxed);
    oldest_since_ns_.store(n == 0 ? 0 : oldest_since_ns, std::memory_order_relaxed);
  }
  /** A callback started (monotonic ns) or, with 0, ended. */
  void SetBusySince(int64_t since_ns) { busy_since_ns_.store(since_ns, std::memory_order_relaxed); }

  uint64_t processed() const { return processed_.load(std::memory_order_relaxed); }
  uint64_t expired() const { return expired_.load(std::memory_order_relaxed); }
  /** Inputs waiting, counting one being worked on. */
  uint32_t pending() const {
    return pending_.load(std::memory_order_relaxed) + (busy_since_ns_.load(std::memory_order_relaxed) != 0 ? 1 : 0);
  }
  /** Age at monotonic `now_ns` of the oldest input waiting or being worked on; 0 when there is none. */
  uint32_t OldestPendingMs(int64_t now_ns) const {
    int64_t oldest = 0;
    for (const int64_t since :
         {oldest_since_ns_.load(std::memory_order_relaxed), busy_since_ns_.load(std::memory_order_relaxed)}) {
      if (since != 0) oldest = std::max<int64_t>(oldest, now_ns - since);
    }
    return static_cast<uint32_t>(std::min<int64_t>(oldest / 1000000, UINT32_MAX));
  }

 private:
  std::atomic<uint64_t> processed_{0};
  std::atomic<uint64_t> expired_{0};
  std::atomic<uint32_t> pending_{0};
  std::atomic<int64_t> oldest_since_ns_{0};
  std::atomic<int64_t> busy_since_ns_{0};
};

template <class T>
class AnswerWriter;

/**
 * When each named participant (a service) last joined the domain, as this process's discovery saw
 * it. A service that just joined (restarted, or back from a stop past its lease) has written
 * records before this process matched its writers; they arrive a little later.
 */
class PeerJoins {
 public:
  void Joined(const std::string& name, int64_t wall_ns) {
    std::lock_guard<std::mutex> lock(mu_);
    joined_[name] = wall_ns;
  }
  /** Wall ns; 0 when `name` was not seen joining. */
  int64_t LastJoinedWallNs(const std::string& name) const {
    std::lock_guard<std::mutex> lock(mu_);
    const auto it = joined_.find(name);
    return it == joined_.end() ? 0 : it->second;
  }

 private:
  mutable std::mutex mu_;
  std::map<std::string, int64_t> joined_;
};

/** What a service gets: its options, the bus, a logger, and one mutex serialising its callbacks. */
class ServiceContext {
 public:
  ServiceContext(ServiceOptions options, Bus& bus, std::shared_ptr<spdlog::logger> log);

  const ServiceOptions& options() const { return options_; }
  const std::string& name() const { return options_.name; }
  Bus& bus() { return bus_; }
  spdlog::logger& log() { return *log_; }
  /** Signs this service's gate passes and checks its inputs' lineage (plain without --pki). */
  const LineageAuthority& lineage() const { return lineage_; }
  /** A service-specific parameter, or `fallback` when absent. */
  std::string Param(const std::string& key, const std::string& fallback) const;

  /** Subscribes with the handler run under the service mutex (one callback at a time); in `partition` ("" the default). */
  template <class T>
  Subscription Subscribe(const Topic<T>& topic,
                         std::type_identity_t<std::function<void(const T&, const SampleInfo&)>> on_data,
                         std::function<void(uint64_t)> on_deadline_missed = {}, const std::string& partition = "") {
    using Handler = std::function<void(const T&, const SampleInfo&)>;
    auto names = std::make_shared<const std::pair<std::string, std::string>>(
        std::string(topic.spec->name) + " service_mutex", std::string(topic.spec->name) + " handler");
    auto deliver = [this, names](const Handler& f, const T& s, const SampleInfo& i) {
      const int64_t arrived = spans::Enabled() ? spans::NowNs() : 0;
      inputs_waiting_.fetch_add(1, std::memory_order_relaxed);
      std::lock_guard<std::recursive_mutex> lock(mu_);
      inputs_waiting_.fetch_sub(1, std::memory_order_relaxed);
      if (stopping_) return;
      const int64_t entered = arrived != 0 ? spans::NowNs() : 0;
      if (arrived != 0) spans::Record(names->first, entered - arrived);
      if constexpr (std::is_same_v<T, groundcell::GateVerdict>) {
        // a verdict acts only when its stage's gate signed it (docs/security.md, "Signed lineage")
        if (const std::string bad = lineage_.CheckVerdict(s); !bad.empty()) {
          log_->warn("verdict {} dropped: {}", HexU64(s.id()), bad);
          return;
        }
      }
      {
        Busy busy(progress_);
        f(s, i);
      }
      if (entered != 0) spans::Record(names->second, spans::NowNs() - entered);
      RunDeferredTick();
    };
    auto guarded = [this, deliver, f = std::make_shared<Handler>(std::move(on_data))](const T& s, const SampleInfo& i) {
      // an injected input delay (docs/faults.md): the record is handed over that much later
      const int64_t delay = input_delay_ns_.load(std::memory_order_relaxed);
      if (delay > 0) {
        delay_line_.Post(MonotonicNowNs() + delay, [deliver, f, s, i] { deliver(*f, s, i); });
        return;
      }
      deliver(*f, s, i);
    };
    std::function<void(uint64_t)> guarded_deadline;
    if (on_deadline_missed) {
      guarded_deadline = [this, f = std::move(on_deadline_missed)](uint64_t inst) {
        std::lock_guard<std::recursive_mutex> lock(mu_);
        if (!stopping_) f(inst);
      };
    }
    return bus_.Subscribe(topic, std::move(guarded), std::move(guarded_deadline), partition);
  }
  /**
   * Type-erased subscription (tools and the ledger, which handle every record type); with
   * `want_cdr`, each sample's received bytes too (SampleInfo::cdr).
   */
  Subscription SubscribeRaw(const TopicSpec& topic, const idl::RecordTypeInfo& type,
                            std::function<void(const void*, const SampleInfo&)> on_data,
                            const std::string& partition = "", bool want_cdr = false) {
    RawHandlers h;
    h.partition = partition;
    h.want_cdr = want_cdr;
    h.on_data = [this, f = std::move(on_data)](const void* s, const SampleInfo& i) {
      std::lock_guard<std::recursive_mutex> lock(mu_);
      if (stopping_) return;
      {
        Busy busy(progress_);
        f(s, i);
      }
      RunDeferredTick();
    };
    return bus_.CreateReader(topic, type, std::move(h));
  }
  template <class T>
  Writer<T> Advertise(const Topic<T>& topic) {
    return bus_.Advertise(topic);
  }
  /** A writer of answers to inputs (see AnswerWriter). */
  template <class T>
  AnswerWriter<T> AdvertiseAnswers(const Topic<T>& topic);
  std::recursive_mutex& mutex() { return mu_; }
  /**
   * Whether a record has arrived and its callback waits for the service mutex: a tick doing
   * long work under the mutex (the watchdog closing turns) should let it in first.
   */
  bool InputWaiting() const { return inputs_waiting_.load(std::memory_order_relaxed) > 0; }
  Progress& progress() { return progress_; }
  /**
   * Whether input `id` is met for the first time: not delivered before in this run (a
   * transient-local repeat), and not answered by an earlier run of this service in this mesh
   * (docs/architecture.md, "Restarts"). Call it once per input, under the service mutex.
   */
  bool FirstSight(uint64_t id);
  /**
   * FirstSight, and the input was published (`published_wall_ns`, 0: unknown) after this process
   * started. An input published before waited on an earlier run that was lost (or on a service
   * not yet up): this run does not take it up, and the watchdog, which saw the service lost or
   * restarted while the input waited, ends its turn with gate_unavailable. So an instruction in
   * flight when its gate dies always ends the same way, whatever the restart takes.
   */
  bool FirstSight(uint64_t id, int64_t published_wall_ns);
  /** Inputs FirstSight left because they were published before this process started. */
  uint64_t earlier_inputs_left() const { return earlier_inputs_left_; }
  /** Journals input `id` as answered; AnswerWriter calls it just before publishing the answer. */
  void Answered(uint64_t id);
  /**
   * Runs the service's tick under the service mutex: now if the mutex is free, else by the
   * callback holding it, as soon as that callback ends. A service flooded with records thus still
   * ticks (its timeouts, the watchdog's closing of turns), and the runner's heartbeats never wait
   * for the mutex. `tick` is set once by the runner.
   */
  void Tick();
  void SetTick(std::function<void()> tick) { tick_ = std::move(tick); }
  /**
   * When this process's service began (wall ns). An input published before it waited, at least in
   * part, on an earlier run that is gone: if it expires, the turn is the watchdog's to close (it
   * knows the service was lost meanwhile: gate_unavailable), not this run's.
   */
  int64_t started_wall_ns() const { return started_wall_ns_; }
  /** Whether a record published at `published_wall_ns` (0: unknown, never) was published before this process started.
   */
  bool PublishedBeforeThisRun(int64_t published_wall_ns) const {
    return published_wall_ns > 0 && published_wall_ns < started_wall_ns_;
  }
  /** Inputs refused by FirstSight because an earlier run had answered them. */
  uint64_t replays_skipped() const { return replays_skipped_; }
  /** Set once by the runner, before the service is made: the discovery of this process's participant. */
  void SetPeerJoins(const PeerJoins* joins) { peer_joins_ = joins; }
  /** When the service `name` last joined the domain (wall ns); 0 when not seen, or on a bus without discovery. */
  int64_t PeerJoinedWallNs(const std::string& name) const {
    return peer_joins_ == nullptr ? 0 : peer_joins_->LastJoinedWallNs(name);
  }
  /** The services of the deployment (--param deployed=a,b,...), empty when not told. */
  std::vector<std::string> Deployed() const;
  /**
   * An injected fault (docs/faults.md): every record of a typed subscription is handed to the
   * service `delay_ms` after it arrived, as over a slow link; 0 ends the delay. Records already
   * held keep their delay.
   */
  void SetInputDelay(int64_t delay_ms) { input_delay_ns_.store(delay_ms * 1'000'000, std::memory_order_relaxed); }
  int64_t input_delay_ms() const { return input_delay_ns_.load(std::memory_order_relaxed) / 1'000'000; }
  /** After this, callbacks return at once; waits for a running one to finish. */
  void BeginStop() {
    {
      std::lock_guard<std::recursive_mutex> lock(mu_);
      stopping_ = true;
    }
    delay_line_.Stop();
  }

 private:
  ServiceOptions options_;
  LineageAuthority lineage_;
  Bus& bus_;
  const PeerJoins* peer_joins_ = nullptr;
  /** Marks a callback as running for the heartbeat's oldest-pending age. */
  struct Busy {
    explicit Busy(Progress& p) : p_(p) { p_.SetBusySince(MonotonicNowNs()); }
    ~Busy() { p_.SetBusySince(0); }
    Progress& p_;
  };

  std::shared_ptr<spdlog::logger> log_;
  std::recursive_mutex mu_;
  bool stopping_ = false;
  Progress progress_;
  SeenIds seen_;
  /** Called with the mutex held, after a callback: the tick the runner could not run. */
  void RunDeferredTick() {
    if (tick_due_.exchange(false, std::memory_order_acq_rel) && tick_ && !stopping_) tick_();
  }
  std::function<void()> tick_;
  std::atomic<bool> tick_due_{false};
  std::unique_ptr<AnsweredJournal> journal_;  // in memory only when there is no run directory
  uint64_t replays_skipped_ = 0;
  uint64_t earlier_inputs_left_ = 0;
  bool journal_problem_logged_ = false;
  int64_t started_wall_ns_ = 0;
  std::atomic<int64_t> input_delay_ns_{0};
  std::atomic<int> inputs_waiting_{0};  // typed callbacks waiting for mu_
  DelayLine delay_line_;
};

/**
 * A service's output that answers one input, its parent_id (a candidate, an intent, a verdict, a
 * security event): the input is journaled as answered before the record is published, so a
 * restarted service never answers it again.
 */
template <class T>
class AnswerWriter {
 public:
  AnswerWriter(ServiceContext& ctx, Writer<T> writer) : ctx_(&ctx), writer_(std::move(writer)) {}
  bool Write(const T& record) {
    {
      spans::Scope span("answer journal");
      ctx_->Answered(record.parent_id());
    }
    if constexpr (std::is_same_v<T, groundcell::GateVerdict>) {
      // a verdict speaks for this service's stage: signed as it (docs/security.md)
      T signed_record = record;
      ctx_->lineage().SignAsPublisher(signed_record);
      return writer_.Write(signed_record);
    } else {
      return writer_.Write(record);
    }
  }
  int MatchedReaders() const { return writer_.MatchedReaders(); }

 private:
  ServiceContext* ctx_;
  Writer<T> writer_;
};

template <class T>
AnswerWriter<T> ServiceContext::AdvertiseAnswers(const Topic<T>& topic) {
  return AnswerWriter<T>(*this, bus_.Advertise(topic));
}

/** Base of every service. Subscriptions are made in the constructor. */
class Service {
 public:
  virtual ~Service() = default;
  /** Called every TickPeriod() under the service mutex; 0 = never. */
  virtual std::chrono::milliseconds TickPeriod() const { return std::chrono::milliseconds(0); }
  virtual void Tick() {}
};

using ServiceFactory = std::function<std::unique_ptr<Service>(ServiceContext&)>;

/** Parses argv into options; throws Error on bad arguments. Exposed for tests. */
ServiceOptions ParseServiceOptions(int argc, char** argv, std::string_view default_name);

/** The runner itself. Returns the process exit code: 0 clean stop, 2 bad arguments, 1 failure. */
/** `observer`: the service accounts for turns and keeps records past their lifespan (FastDdsBusOptions). */
int RunServiceMain(int argc, char** argv, std::string_view default_name, Stage stage, const ServiceFactory& make,
                   bool observer = false);

/** A service class says it is an observer with `static constexpr bool kObserver = true;`. */
template <class S>
constexpr bool IsObserver() {
  if constexpr (requires { S::kObserver; }) {
    return S::kObserver;
  } else {
    return false;
  }
}

template <class S>
int RunService(int argc, char** argv) {
  return RunServiceMain(
      argc, argv, S::kName, S::kStage, [](ServiceContext& ctx) { return std::make_unique<S>(ctx); }, IsObserver<S>());
}

/** Heartbeat record of a running service (shared by the runner and tests); `progress` may be null. */
groundcell::Heartbeat MakeHeartbeat(const std::string& service, Stage stage, uint64_t seq, HealthState health,
                                    int64_t started_wall_ns, uint32_t period_ms, const Progress* progress = nullptr);

}  // namespace groundcell
