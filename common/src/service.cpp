#include "groundcell/service.hpp"
#include "groundcell/spans.hpp"

#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <mutex>
#include <thread>

#include "groundcell/clock.hpp"
#include "groundcell/fastdds_bus.hpp"
#include "groundcell/heartbeats.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/error.hpp"
#include "groundcell/injected_faults.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/run_paths.hpp"

namespace groundcell {

namespace {

struct HelpShown {};

/** Exit code of a service that was stopped past its participant lease and must be restarted. */
constexpr int kExitRejoin = 75;

/** Logs which participants this one finds and loses, so a log shows what its discovery saw. */
class DiscoveryLog : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  DiscoveryLog(std::shared_ptr<spdlog::logger> log, PeerJoins& joins) : log_(std::move(log)), joins_(joins) {}
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using S = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    const char* what = info.status == S::DISCOVERED_PARTICIPANT ? "discovered"
                       : info.status == S::REMOVED_PARTICIPANT  ? "removed (it left)"
                       : info.status == S::DROPPED_PARTICIPANT  ? "dropped (its lease expired)"
                                                                : "changed";
    if (info.status == S::CHANGED_QOS_PARTICIPANT) return;
    if (info.status == S::DISCOVERED_PARTICIPANT) joins_.Joined(info.info.m_participantName.to_string(), WallNowNs());
    log_->info("participant {} {} ({})", info.info.m_participantName.to_string(), what,
               ParticipantTag(info.info.m_guid.guidPrefix.value));
  }

 private:
  std::shared_ptr<spdlog::logger> log_;
  PeerJoins& joins_;
};

/**
 * The UDP ports this process has bound (its DDS locators), from /proc: logged at start, so that a
 * restarted service that took over a dead one's ports can be told from one that did not.
 */
std::string OwnUdpPorts() {
  std::set<std::string> inodes;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/proc/self/fd", ec)) {
    const std::string target = std::filesystem::read_symlink(e.path(), ec).string();
    if (target.rfind("socket:[", 0) == 0) inodes.insert(target.substr(8, target.size() - 9));
  }
  std::set<unsigned> ports;
  std::ifstream udp("/proc/self/net/udp");
  std::string line;
  std::getline(udp, line);  // header
  while (std::getline(udp, line)) {
    std::istringstream in(line);
    std::string slot, local, remote, state, queues, timer, retr, uid, timeout, inode;
    in >> slot >> local >> remote >> state >> queues >> timer >> retr >> uid >> timeout >> inode;
    const size_t colon = local.find(':');
    if (colon == std::string::npos || inodes.count(inode) == 0) continue;
    ports.insert(static_cast<unsigned>(std::stoul(local.substr(colon + 1), nullptr, 16)));
  }
  std::string out;
  for (unsigned p : ports) out += (out.empty() ? "" : " ") + std::to_string(p);
  return out.empty() ? "none" : out;
}

/** Reads the service's injected faults (docs/faults.md) and applies them; a bad file changes nothing. */
void ApplyInjectedFaults(ServiceContext& ctx) {
  if (ctx.options().run_dir.empty()) return;
  try {
    const InjectedFaults f = ReadInjectedFaults(InjectedFaultsFile(ctx.options().run_dir, ctx.name()));
    if (f.input_delay_ms == ctx.input_delay_ms()) return;
    ctx.SetInputDelay(f.input_delay_ms);
    if (f.input_delay_ms > 0) {
      ctx.log().warn("fault injected: every input is handed over {} ms after it arrives", f.input_delay_ms);
    } else {
      ctx.log().warn("fault cleared: inputs are handed over as they arrive");
    }
  } catch (const Error& e) {
    ctx.log().error("injected faults not applied: {}", e.what());
  }
}

}  // namespace

namespace {

/** How long an answer is remembered across restarts: longer than any input's lifespan (verdicts: 30 s). */
constexpr int64_t kAnsweredHorizonNs = 60'000'000'000;

}  // namespace

ServiceContext::ServiceContext(ServiceOptions options, Bus& bus, std::shared_ptr<spdlog::logger> log)
    : options_(std::move(options)),
      lineage_(options_.pki_dir.empty() ? LineageAuthority() : LineageAuthority(options_.pki_dir, options_.name)),
      bus_(bus),
      log_(std::move(log)),
      started_wall_ns_(WallNowNs()) {
  if (options_.run_dir.empty() || options_.name.empty()) {
    journal_ = std::make_unique<AnsweredJournal>(kAnsweredHorizonNs);
    return;
  }
  journal_ = std::make_unique<AnsweredJournal>(AnsweredJournalFile(options_.run_dir, options_.name),
                                               kAnsweredHorizonNs, WallNowNs());
  const AnsweredJournal::Loaded& l = journal_->loaded();
  if (!l.problem.empty()) log_->error("answered-inputs journal {}: {}", journal_->path(), l.problem);
  if (l.entries > 0) {
    log_->info("restarted: {} inputs answered by an earlier run will not be judged again ({})", l.entries,
               journal_->path());
  }
}

void ServiceContext::Tick() {
  std::unique_lock<std::recursive_mutex> lock(mu_, std::try_to_lock);
  if (!lock.owns_lock()) {
    tick_due_.store(true, std::memory_order_release);  // the callback holding the mutex runs it
    // the callback may have ended between the try and the store: take the mutex then
    if (!mu_.try_lock()) return;
    lock = std::unique_lock<std::recursive_mutex>(mu_, std::adopt_lock);
    if (!tick_due_.exchange(false, std::memory_order_acq_rel)) return;
  }
  if (tick_ && !stopping_) tick_();
}

bool ServiceContext::FirstSight(uint64_t id) {
  if (!seen_.Insert(id)) return false;
  if (!journal_->Answered(id)) return true;
  ++replays_skipped_;
  log_->info("input {} was answered before this restart: not judged again", HexU64(id));
  return false;
}

bool ServiceContext::FirstSight(uint64_t id, int64_t published_wall_ns) {
  if (!FirstSight(id)) return false;
  if (!PublishedBeforeThisRun(published_wall_ns)) return true;
  ++earlier_inputs_left_;
  log_->info("input {} was published {:.0f} ms before this process started: left to the watchdog", HexU64(id),
             static_cast<double>(started_wall_ns_ - published_wall_ns) / 1e6);
  return false;
}

void ServiceContext::Answered(uint64_t id) {
  journal_->Record(id, WallNowNs());
  if (!journal_->write_problem().empty() && !journal_problem_logged_) {
    journal_problem_logged_ = true;
    log_->error("answered-inputs journal: {}; answers are remembered in memory only from now on",
                journal_->write_problem());
  }
}

std::vector<std::string> ServiceContext::Deployed() const {
  std::vector<std::string> out;
  const std::string list = Param("deployed", "");
  size_t start = 0;
  while (start < list.size()) {
    const size_t comma = list.find(',', start);
    const std::string name = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!name.empty()) out.push_back(name);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string ServiceContext::Param(const std::string& key, const std::string& fallback) const {
  auto it = options_.params.find(key);
  return it == options_.params.end() ? fallback : it->second;
}

ServiceOptions ParseServiceOptions(int argc, char** argv, std::string_view default_name) {
  ServiceOptions o;
  o.name = std::string(default_name);
  o.domain = DefaultDomain();
  std::vector<std::string> params;
  CLI::App app{"groundcell service " + o.name};
  app.add_option("--name", o.name, "service name (heartbeat key, log file name)");
  app.add_option("--domain", o.domain, "DDS domain ID")->check(CLI::Range(0, 232));
  app.add_option("--qos", o.qos_file, "Fast DDS QoS profile file")->check(CLI::ExistingFile);
  app.add_option("--run-dir", o.run_dir, "run directory of the mesh");
  app.add_option("--log-dir", o.log_dir, "directory of the JSON-lines log file");
  app.add_option("--cell", o.cell, "cell file")->check(CLI::ExistingFile);
  app.add_option("--heartbeat-ms", o.heartbeat_ms, "heartbeat period")->check(CLI::Range(10, 10000));
  app.add_option("--pki", o.pki_dir, "DDS Security: the cell's PKI directory (identity: --name); none: plain DDS")
      ->check(CLI::ExistingDirectory);
  app.add_option("--param", params, "service parameter key=value (repeatable)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    throw HelpShown{};
  } catch (const CLI::ParseError& e) {
    throw Error(std::string(e.what()));
  }
  for (const std::string& p : params) {
    const auto eq = p.find('=');
    if (eq == std::string::npos || eq == 0) throw Error("--param expects key=value, got '" + p + "'");
    o.params[p.substr(0, eq)] = p.substr(eq + 1);
  }
  if (o.name.empty() || o.name.size() > 32) throw Error("--name must be 1 to 32 characters");
  if (o.qos_file.empty()) o.qos_file = DefaultQosFile();
  if (o.run_dir.empty()) o.run_dir = DefaultRunDir(o.domain);
  if (o.log_dir.empty()) o.log_dir = o.run_dir + "/logs";
  return o;
}

namespace {

/** Resident set size of this process in KiB (/proc/self/statm), 0 if unreadable. */
uint32_t RssKb() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (f == nullptr) return 0;
  unsigned long size = 0, resident = 0;
  const int n = std::fscanf(f, "%lu %lu", &size, &resident);
  std::fclose(f);
  return n == 2 ? static_cast<uint32_t>(resident * static_cast<unsigned long>(::sysconf(_SC_PAGESIZE)) / 1024) : 0;
}

}  // namespace

groundcell::Heartbeat MakeHeartbeat(const std::string& service, Stage stage, uint64_t seq, HealthState health,
                                    int64_t started_wall_ns, uint32_t period_ms, const Progress* progress) {
  groundcell::Heartbeat hb;
  hb.service_key(ServiceKeyOf(service).value());
  hb.service(service);
  hb.stage(stage);
  hb.pid(static_cast<uint32_t>(::getpid()));
  hb.seq(seq);
  hb.health(health);
  hb.started_wall_ns(started_wall_ns);
  hb.sent_wall_ns(WallNowNs());
  hb.period_ms(period_ms);
  hb.rss_kb(RssKb());
  if (progress != nullptr) {
    hb.processed(progress->processed());
    hb.pending(progress->pending());
    hb.oldest_pending_ms(progress->OldestPendingMs(MonotonicNowNs()));
    hb.expired(progress->expired());
  }
  return hb;
}

int RunServiceMain(int argc, char** argv, std::string_view default_name, Stage stage, const ServiceFactory& make,
                   bool observer) {
  ServiceOptions o;
  try {
    o = ParseServiceOptions(argc, argv, default_name);
  } catch (const HelpShown&) {
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "%.*s: %s\n", static_cast<int>(default_name.size()), default_name.data(), e.what());
    return 2;
  }
  // Block the stop signals before any DDS thread exists, so only sigtimedwait below sees them.
  sigset_t stop_set;
  sigemptyset(&stop_set);
  sigaddset(&stop_set, SIGTERM);
  sigaddset(&stop_set, SIGINT);
  sigaddset(&stop_set, SIGHUP);
  sigaddset(&stop_set, SIGUSR1);  // not a stop: re-read the injected faults
  pthread_sigmask(SIG_BLOCK, &stop_set, nullptr);

  std::shared_ptr<spdlog::logger> log;
  try {
    log = MakeJsonLogger(o.name, o.log_dir + "/" + o.name + ".log");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: cannot open log in %s: %s\n", o.name.c_str(), o.log_dir.c_str(), e.what());
    return 1;
  }
  try {
    // Stopped (SIGSTOP) for longer than the participant lease minus one announcement, this
    // process's peers have dropped its participant; it still knows them, so they would never be
    // told its readers and writers again (half-connected). It exits to be restarted instead.
    const auto dropped_after =
        QosLibrary::LoadFastDdsXml(o.qos_file).ParticipantDroppedAfter("groundcell.participant");
    const int64_t rejoin_gap_ns = dropped_after ? dropped_after->count() : INT64_MAX;
    PeerJoins joins;
    DiscoveryLog discovery(log, joins);
    FastDdsBusOptions bus_options{o.domain, o.qos_file, "groundcell.participant", o.name};
    bus_options.discovery_listener = &discovery;
    bus_options.observer = observer;
    bus_options.security = {o.pki_dir, o.name};
    bus_options.match_log = [log](const std::string& line) { log->info("{}", line); };
    FastDdsBus bus(bus_options);
    ServiceContext ctx(o, bus, log);
    ctx.SetPeerJoins(&joins);
    Writer<groundcell::Heartbeat> heartbeat = AdvertiseHeartbeats(bus, o.name);
    const int64_t started = WallNowNs();
    std::unique_ptr<Service> service = make(ctx);
    ctx.SetTick([&service] { service->Tick(); });
    ApplyInjectedFaults(ctx);
    log->info("started pid={} domain={} qos={} heartbeat_ms={} udp_ports={}", ::getpid(), o.domain, o.qos_file,
              o.heartbeat_ms, OwnUdpPorts());

    const int64_t hb_period = static_cast<int64_t>(o.heartbeat_ms) * 1000000;
    const int64_t tick_period = std::chrono::nanoseconds(service->TickPeriod()).count();
    // Heartbeats have their own thread: a service flooded with records, or blocked in a write,
    // still beats (its progress says whether it moves); only a stopped or hung process falls
    // silent. The same thread sees a stop past the lease (its own sleep overran) and asks the
    // main loop to exit for a restart.
    uint64_t seq = 0;
    std::atomic<bool> rejoin{false};
    std::mutex beat_mu;
    std::condition_variable beat_cv;
    bool beating = true;
    std::thread beats([&] {
      std::unique_lock<std::mutex> lock(beat_mu);
      int64_t next = MonotonicNowNs();
      while (beating) {
        const int64_t now = MonotonicNowNs();
        if (now >= next) {
          heartbeat.Write(MakeHeartbeat(o.name, stage, ++seq, HEALTH_STATE_RUNNING, started,
                                        static_cast<uint32_t>(o.heartbeat_ms), &ctx.progress()));
          next += hb_period;
          if (next < now) next = now + hb_period;  // after a stall (SIGSTOP), do not burst
        }
        // a sleep of at most one period that lasted past the lease: the process was stopped (a
        // write that waited long under load is not counted)
        const int64_t asleep = MonotonicNowNs();
        beat_cv.wait_for(lock, std::chrono::nanoseconds(std::max<int64_t>(0, next - asleep)));
        const int64_t slept = MonotonicNowNs() - asleep;
        if (beating && slept >= rejoin_gap_ns) {
          log->error("stalled for {:.1f} s, past the participant lease: peers have dropped this participant; "
                     "exiting to be restarted (code {})",
                     static_cast<double>(slept) / 1e9, kExitRejoin);
          rejoin = true;
          ::kill(::getpid(), SIGTERM);
          return;
        }
      }
    });
    auto stop_beats = [&] {
      {
        std::lock_guard<std::mutex> lock(beat_mu);
        beating = false;
      }
      beat_cv.notify_all();
      beats.join();
    };
    int64_t next_tick = tick_period > 0 ? MonotonicNowNs() + tick_period : INT64_MAX;
    int stop_signal = 0;
    while (stop_signal == 0) {
      const int64_t now = MonotonicNowNs();
      if (now >= next_tick) {
        ctx.Tick();
        next_tick += tick_period;
        if (next_tick < now) next_tick = now + tick_period;
      }
      const int64_t wait = std::clamp<int64_t>(next_tick - MonotonicNowNs(), 0, 1'000'000'000);
      timespec ts{static_cast<time_t>(wait / 1000000000), static_cast<long>(wait % 1000000000)};
      const int sig = sigtimedwait(&stop_set, nullptr, &ts);
      if (sig == SIGUSR1) {
        ApplyInjectedFaults(ctx);
      } else if (sig > 0) {
        stop_signal = sig;
      }
    }
    stop_beats();
    if (rejoin) {
      ctx.BeginStop();
      service.reset();
      return kExitRejoin;
    }
    log->info("stopping on signal {}", stop_signal);
    heartbeat.Write(MakeHeartbeat(o.name, stage, ++seq, HEALTH_STATE_STOPPING, started,
                                  static_cast<uint32_t>(o.heartbeat_ms), &ctx.progress()));
    heartbeat.WaitForAcks(std::chrono::milliseconds(300));
    ctx.BeginStop();
    service.reset();
    if (const std::string bad = spans::Dump(o.name); !bad.empty()) log->error("spans: {}", bad);
    log->info("stopped");
    return 0;
  } catch (const std::exception& e) {
    log->error("fatal: {}", e.what());
    return 1;
  }
}

}  // namespace groundcell
