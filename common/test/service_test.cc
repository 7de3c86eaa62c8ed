#include "groundcell/service.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/gate_inbox.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "groundcell/clock.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/memory_bus.hpp"
#include "groundcell/qos.hpp"

namespace groundcell {
namespace {

constexpr int64_t kMs = 1000000;

/** argv for ParseServiceOptions; argv[0] is the program name. */
class Args {
 public:
  Args(std::initializer_list<std::string> args) : strings_(args) {
    strings_.insert(strings_.begin(), "gc-test");
    for (std::string& s : strings_) ptrs_.push_back(s.data());
    ptrs_.push_back(nullptr);
  }
  int argc() const { return static_cast<int>(strings_.size()); }
  char** argv() { return ptrs_.data(); }

 private:
  std::vector<std::string> strings_;
  std::vector<char*> ptrs_;
};

ServiceOptions Parse(std::initializer_list<std::string> args, const char* name = "watchdog") {
  Args a(args);
  return ParseServiceOptions(a.argc(), a.argv(), name);
}

class ServiceOptionsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* v : {"GROUNDCELL_QOS_FILE", "GROUNDCELL_HOME", "GROUNDCELL_DOMAIN", "GROUNDCELL_RUN_DIR"}) {
      ::unsetenv(v);
    }
  }
};

TEST_F(ServiceOptionsTest, Defaults) {
  const ServiceOptions o = Parse({});
  EXPECT_EQ(o.name, "watchdog");
  EXPECT_EQ(o.domain, 0);
  EXPECT_EQ(o.heartbeat_ms, 100);
  EXPECT_EQ(o.qos_file, std::string(GC_SOURCE_DIR) + "/qos/fastdds/groundcell.xml");
  EXPECT_EQ(o.qos_file, DefaultQosFile());
  EXPECT_EQ(o.run_dir, "/tmp/groundcell-" + std::to_string(::getuid()) + "/domain-0");
  EXPECT_EQ(o.log_dir, o.run_dir + "/logs");
  EXPECT_TRUE(o.cell.empty());
  EXPECT_TRUE(o.params.empty());
}

TEST_F(ServiceOptionsTest, ExplicitOptions) {
  const ServiceOptions o = Parse({"--name", "ledger2", "--domain", "7", "--heartbeat-ms", "250", "--run-dir", "/tmp/x"});
  EXPECT_EQ(o.name, "ledger2");
  EXPECT_EQ(o.domain, 7);
  EXPECT_EQ(o.heartbeat_ms, 250);
  EXPECT_EQ(o.run_dir, "/tmp/x");
  EXPECT_EQ(o.log_dir, "/tmp/x/logs");
}

TEST_F(ServiceOptionsTest, RunDirFollowsDomain) {
  const ServiceOptions o = Parse({"--domain", "12"});
  EXPECT_EQ(o.run_dir, "/tmp/groundcell-" + std::to_string(::getuid()) + "/domain-12");
}

TEST_F(ServiceOptionsTest, Params) {
  const ServiceOptions o = Parse({"--param", "path=/tmp/l.jsonl", "--param", "heartbeats=true", "--param", "expr=a=b",
                                  "--param", "empty="});
  ASSERT_EQ(o.params.size(), 4u);
  EXPECT_EQ(o.params.at("path"), "/tmp/l.jsonl");
  EXPECT_EQ(o.params.at("heartbeats"), "true");
  EXPECT_EQ(o.params.at("expr"), "a=b");
  EXPECT_EQ(o.params.at("empty"), "");
}

TEST_F(ServiceOptionsTest, BadParam) {
  EXPECT_THROW(Parse({"--param", "novalue"}), Error);
  EXPECT_THROW(Parse({"--param", "=value"}), Error);
  try {
    Parse({"--param", "novalue"});
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'novalue'"), std::string::npos) << e.what();
  }
}

TEST_F(ServiceOptionsTest, RejectedOptions) {
  EXPECT_THROW(Parse({"--heartbeat-ms", "5"}), Error);
  EXPECT_THROW(Parse({"--heartbeat-ms", "20000"}), Error);
  EXPECT_THROW(Parse({"--bogus"}), Error);
  EXPECT_THROW(Parse({"--domain", "233"}), Error);
  EXPECT_THROW(Parse({"--qos", "/nonexistent/qos.xml"}), Error);
  EXPECT_THROW(Parse({"--name", std::string(33, 'a')}), Error);
  EXPECT_THROW(Parse({"--name", ""}), Error);
  EXPECT_THROW(Parse({"stray"}), Error);
}

TEST_F(ServiceOptionsTest, BadDomainEnvironment) {
  ::setenv("GROUNDCELL_DOMAIN", "abc", 1);
  EXPECT_THROW(Parse({}), Error);
  ::setenv("GROUNDCELL_DOMAIN", "5", 1);
  EXPECT_EQ(Parse({}).domain, 5);
  ::unsetenv("GROUNDCELL_DOMAIN");
}

TEST(MakeHeartbeat, Fields) {
  const int64_t before = WallNowNs();
  const groundcell::Heartbeat hb = MakeHeartbeat("ledger", STAGE_NONE, 42, HEALTH_STATE_STOPPING, 1234, 250);
  const int64_t after = WallNowNs();
  EXPECT_EQ(hb.service_key(), ServiceKeyOf("ledger").value());
  EXPECT_EQ(hb.service().to_string(), "ledger");
  EXPECT_EQ(hb.stage(), STAGE_NONE);
  EXPECT_EQ(hb.pid(), static_cast<uint32_t>(::getpid()));
  EXPECT_EQ(hb.seq(), 42u);
  EXPECT_EQ(hb.health(), HEALTH_STATE_STOPPING);
  EXPECT_EQ(hb.started_wall_ns(), 1234);
  EXPECT_GE(hb.sent_wall_ns(), before);
  EXPECT_LE(hb.sent_wall_ns(), after);
  EXPECT_EQ(hb.period_ms(), 250u);
}

class ServiceContextTest : public ::testing::Test {
 protected:
  ServiceContextTest()
      : bus_(QosLibrary::LoadFastDdsXml(std::string(GC_SOURCE_DIR) + "/qos/fastdds/groundcell.xml")),
        ctx_(Options(), bus_, MakeStderrJsonLogger("svc_test")) {}

  static ServiceOptions Options() {
    ServiceOptions o;
    o.name = "svc_test";
    o.params["mode"] = "fast";
    return o;
  }

  MemoryBus bus_;
  ServiceContext ctx_;
};

TEST_F(ServiceContextTest, Accessors) {
  EXPECT_EQ(ctx_.name(), "svc_test");
  EXPECT_EQ(ctx_.Param("mode", "slow"), "fast");
  EXPECT_EQ(ctx_.Param("absent", "fallback"), "fallback");
  EXPECT_EQ(&ctx_.bus(), &bus_);
}

TEST_F(ServiceContextTest, SubscribeDeliversUntilBeginStop) {
  int data = 0;
  int deadlines = 0;
  uint64_t seq = 0;
  Subscription sub = ctx_.Subscribe(
      topics::kHeartbeat,
      [&](const groundcell::Heartbeat& hb, const SampleInfo&) {
        ++data;
        seq = hb.seq();
      },
      [&](uint64_t) { ++deadlines; });
  Writer<groundcell::Heartbeat> w = ctx_.Advertise(topics::kHeartbeat);
  w.Write(MakeHeartbeat("svc_test", STAGE_NONE, 1, HEALTH_STATE_RUNNING, 0, 100));
  EXPECT_EQ(data, 1);
  EXPECT_EQ(seq, 1u);
  bus_.CheckDeadlines(MonotonicNowNs() + 300 * kMs);
  EXPECT_EQ(deadlines, 1);

  ctx_.BeginStop();
  w.Write(MakeHeartbeat("svc_test", STAGE_NONE, 2, HEALTH_STATE_RUNNING, 0, 100));
  EXPECT_EQ(data, 1);
  EXPECT_EQ(seq, 1u);
  bus_.CheckDeadlines(MonotonicNowNs() + 10000 * kMs);
  EXPECT_EQ(deadlines, 1);
  EXPECT_EQ(bus_.Published("gc/heartbeat"), 2u);
}

TEST_F(ServiceContextTest, SubscribeRawDeliversUntilBeginStop) {
  int data = 0;
  std::string service;
  Subscription sub = ctx_.SubscribeRaw(topics::kHeartbeatSpec, idl::RecordTypeOf<groundcell::Heartbeat>(),
                                       [&](const void* p, const SampleInfo&) {
                                         ++data;
                                         service = static_cast<const groundcell::Heartbeat*>(p)->service().to_string();
                                       });
  Writer<groundcell::Heartbeat> w = ctx_.Advertise(topics::kHeartbeat);
  w.Write(MakeHeartbeat("raw_one", STAGE_NONE, 1, HEALTH_STATE_RUNNING, 0, 100));
  EXPECT_EQ(data, 1);
  EXPECT_EQ(service, "raw_one");
  ctx_.BeginStop();
  w.Write(MakeHeartbeat("raw_two", STAGE_NONE, 2, HEALTH_STATE_RUNNING, 0, 100));
  EXPECT_EQ(data, 1);
}

TEST_F(ServiceContextTest, ATickHeldBackByABusyCallbackRunsWhenTheCallbackEnds) {
  int ticks = 0;
  ctx_.SetTick([&] { ++ticks; });
  ctx_.Tick();  // the mutex is free: the tick runs now
  EXPECT_EQ(ticks, 1);
  int ticks_during_callback = -1;
  Subscription sub = ctx_.Subscribe(topics::kHeartbeat, [&](const groundcell::Heartbeat&, const SampleInfo&) {
    // the runner's tick, while this callback holds the service mutex: it must not wait for it
    std::thread runner([&] { ctx_.Tick(); });
    runner.join();
    ticks_during_callback = ticks;
  });
  Writer<groundcell::Heartbeat> w = ctx_.Advertise(topics::kHeartbeat);
  w.Write(MakeHeartbeat("svc_test", STAGE_NONE, 1, HEALTH_STATE_RUNNING, 0, 100));
  EXPECT_EQ(ticks_during_callback, 1) << "the tick ran inside another callback";
  EXPECT_EQ(ticks, 2) << "the tick held back was not run when the callback ended";
  w.Write(MakeHeartbeat("svc_test", STAGE_NONE, 2, HEALTH_STATE_RUNNING, 0, 100));
  EXPECT_EQ(ticks, 3);  // held back once more, and run once more
}

}  // namespace
TEST_F(ServiceContextTest, AnInjectedInputDelayHandsEveryRecordOverThatMuchLater) {
  std::atomic<int> data{0};
  std::atomic<int64_t> delivered_ns{0};
  Subscription sub = ctx_.Subscribe(topics::kHeartbeat, [&](const groundcell::Heartbeat&, const SampleInfo&) {
    delivered_ns = MonotonicNowNs();
    ++data;
  });
  Writer<groundcell::Heartbeat> w = ctx_.Advertise(topics::kHeartbeat);
  ctx_.SetInputDelay(200);
  EXPECT_EQ(ctx_.input_delay_ms(), 200);
  const int64_t sent = MonotonicNowNs();
  w.Write(MakeHeartbeat("svc_test", STAGE_NONE, 1, HEALTH_STATE_RUNNING, 0, 100));
  EXPECT_EQ(data, 0) << "held back";
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (data == 0 && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(data, 1);
  EXPECT_GE(delivered_ns - sent, 200 * kMs);
  ctx_.SetInputDelay(0);
  w.Write(MakeHeartbeat("svc_test", STAGE_NONE, 2, HEALTH_STATE_RUNNING, 0, 100));
  EXPECT_EQ(data, 2) << "no delay: handed over at once";
  // records held when the service stops are dropped, never handed to a stopping service
  ctx_.SetInputDelay(100);
  w.Write(MakeHeartbeat("svc_test", STAGE_NONE, 3, HEALTH_STATE_RUNNING, 0, 100));
  ctx_.BeginStop();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(data, 2);
}

TEST_F(ServiceContextTest, AnInputPublishedBeforeThisProcessStartedIsLeftToTheWatchdogWhenItExpires) {
  struct Verdicts {
    std::vector<groundcell::GateVerdict> written;
    bool Write(const groundcell::GateVerdict& v) {
      written.push_back(v);
      return true;
    }
  } verdicts;
  auto intent = [](int64_t published) {
    groundcell::IntentRecord r;
    r.id(0x51);
    groundcell::Provenance p;
    p.turn_id(0x50);
    p.published_wall_ns(published);
    p.expires_wall_ns(WallNowNs() - 10 * kMs);  // expired 10 ms ago: within the watchdog's grace
    p.deadline_wall_ns(WallNowNs() + 1000 * kMs);
    r.prov(p);
    // a whole lineage: an input whose lineage is not whole gets no verdict at all
    r.lineage({MakePass(STAGE_PROPOSER, 0x49, "language_proposer"), MakePass(STAGE_SCHEMA, 0x51, "schema_gate")});
    return r;
  };
  // held by this run: refused by it
  RefuseExpired(ctx_, verdicts, STAGE_GROUNDING, intent(ctx_.started_wall_ns() + 1), "waiting");
  ASSERT_EQ(verdicts.written.size(), 1u);
  EXPECT_EQ(verdicts.written[0].reason(), REASON_DEADLINE_MISSED);
  // said before this process existed: it waited on a run that is gone; the watchdog, which saw
  // that run lost, closes it (gate_unavailable)
  RefuseExpired(ctx_, verdicts, STAGE_GROUNDING, intent(ctx_.started_wall_ns() - 1000 * kMs), "waiting");
  EXPECT_EQ(verdicts.written.size(), 1u);
  // a forged input (no lineage) that expired gets no verdict: it could otherwise close a real turn
  groundcell::IntentRecord forged = intent(ctx_.started_wall_ns() + 1);
  forged.lineage().clear();
  RefuseExpired(ctx_, verdicts, STAGE_GROUNDING, forged, "waiting");
  EXPECT_EQ(verdicts.written.size(), 1u);
}

}  // namespace groundcell
