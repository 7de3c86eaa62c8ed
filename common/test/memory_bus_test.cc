#include "groundcell/memory_bus.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "gc_records_fast.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/ids.hpp"

namespace groundcell {
namespace {

constexpr int64_t kMs = 1000000;

QosLibrary Profiles() { return QosLibrary::LoadFastDdsXml(std::string(GC_SOURCE_DIR) + "/qos/fastdds/groundcell.xml"); }

groundcell::Instruction MakeInstruction(uint64_t seed) {
  groundcell::Instruction in;
  idl::Fill(in, seed);
  return in;
}

groundcell::ServiceState MakeState(const std::string& service, HealthState health, uint64_t seq) {
  groundcell::ServiceState s;
  s.service_key(ServiceKeyOf(service).value());
  s.service(service);
  s.health(health);
  s.last_seq(seq);
  return s;
}

groundcell::Heartbeat MakeBeat(const std::string& service, uint64_t seq) {
  groundcell::Heartbeat hb;
  hb.service_key(ServiceKeyOf(service).value());
  hb.service(service);
  hb.seq(seq);
  hb.health(HEALTH_STATE_RUNNING);
  return hb;
}

TEST(MemoryBus, Kind) {
  MemoryBus bus(Profiles());
  EXPECT_EQ(bus.Kind(), "memory");
}

TEST(MemoryBus, PublishSubscribeDeliversTheSameContent) {
  MemoryBus bus(Profiles());
  std::vector<nlohmann::json> got;
  Subscription sub = bus.Subscribe(topics::kInstruction, [&](const groundcell::Instruction& in, const SampleInfo& info) {
    got.push_back(idl::ToJson(in));
    EXPECT_GT(info.source_wall_ns, 0);
  });
  Writer<groundcell::Instruction> w = bus.Advertise(topics::kInstruction);
  ASSERT_TRUE(w.valid());
  EXPECT_EQ(w.MatchedReaders(), 1);
  EXPECT_EQ(sub->MatchedWriters(), 1);
  const groundcell::Instruction sent = MakeInstruction(3);
  EXPECT_TRUE(w.Write(sent));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], idl::ToJson(sent));
  EXPECT_EQ(got[0].at("text"), std::string(sent.text().to_string()));
}

TEST(MemoryBus, TwoReadersBothReceive) {
  MemoryBus bus(Profiles());
  int a = 0;
  int b = 0;
  nlohmann::json seen_b;
  Subscription sa = bus.Subscribe(topics::kInstruction, [&](const groundcell::Instruction&, const SampleInfo&) { ++a; });
  Subscription sb = bus.Subscribe(topics::kInstruction, [&](const groundcell::Instruction& in, const SampleInfo&) {
    ++b;
    seen_b = idl::ToJson(in);
  });
  Writer<groundcell::Instruction> w = bus.Advertise(topics::kInstruction);
  EXPECT_EQ(w.MatchedReaders(), 2);
  const groundcell::Instruction sent = MakeInstruction(9);
  w.Write(sent);
  EXPECT_EQ(a, 1);
  EXPECT_EQ(b, 1);
  EXPECT_EQ(seen_b, idl::ToJson(sent));
}

TEST(MemoryBus, UnsubscribeStopsDelivery) {
  MemoryBus bus(Profiles());
  int n = 0;
  Writer<groundcell::Instruction> w = bus.Advertise(topics::kInstruction);
  Subscription sub = bus.Subscribe(topics::kInstruction, [&](const groundcell::Instruction&, const SampleInfo&) { ++n; });
  w.Write(MakeInstruction(1));
  sub.reset();
  EXPECT_EQ(w.MatchedReaders(), 0);
  w.Write(MakeInstruction(2));
  EXPECT_EQ(n, 1);
}

TEST(MemoryBus, TransientLocalReplaysLatestPerKey) {
  MemoryBus bus(Profiles());
  Writer<groundcell::ServiceState> w = bus.Advertise(topics::kServiceState);
  w.Write(MakeState("watchdog", HEALTH_STATE_ALIVE, 1));
  w.Write(MakeState("ledger", HEALTH_STATE_ALIVE, 1));
  w.Write(MakeState("watchdog", HEALTH_STATE_LOST, 2));
  w.Write(MakeState("ledger", HEALTH_STATE_STOPPED, 2));

  std::map<std::string, std::pair<HealthState, uint64_t>> got;
  int samples = 0;
  Subscription late = bus.Subscribe(topics::kServiceState, [&](const groundcell::ServiceState& s, const SampleInfo&) {
    ++samples;
    got[s.service().to_string()] = {s.health(), s.last_seq()};
  });
  EXPECT_EQ(samples, 2);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got["watchdog"], std::make_pair(HEALTH_STATE_LOST, uint64_t{2}));
  EXPECT_EQ(got["ledger"], std::make_pair(HEALTH_STATE_STOPPED, uint64_t{2}));
}

TEST(MemoryBus, KeyedInstancesAreDistinct) {
  MemoryBus bus(Profiles());
  std::vector<uint64_t> instances;
  Subscription sub = bus.Subscribe(topics::kServiceState, [&](const groundcell::ServiceState&, const SampleInfo& info) {
    instances.push_back(info.instance);
  });
  Writer<groundcell::ServiceState> w = bus.Advertise(topics::kServiceState);
  w.Write(MakeState("watchdog", HEALTH_STATE_ALIVE, 1));
  w.Write(MakeState("ledger", HEALTH_STATE_ALIVE, 1));
  w.Write(MakeState("watchdog", HEALTH_STATE_LOST, 2));
  ASSERT_EQ(instances.size(), 3u);
  EXPECT_NE(instances[0], instances[1]);
  EXPECT_EQ(instances[0], instances[2]);
}

TEST(MemoryBus, VolatileTopicHasNoReplay) {
  MemoryBus bus(Profiles());
  Writer<groundcell::BenchRecord> w = bus.Advertise(topics::kBenchPing);
  groundcell::BenchRecord r;
  r.seq(1);
  w.Write(r);
  r.seq(2);
  w.Write(r);
  int n = 0;
  Subscription late = bus.Subscribe(topics::kBenchPing, [&](const groundcell::BenchRecord&, const SampleInfo&) { ++n; });
  EXPECT_EQ(n, 0);
  r.seq(3);
  w.Write(r);
  EXPECT_EQ(n, 1);
}

TEST(MemoryBus, TransientLocalInstructionsReachALateReader) {
  MemoryBus bus(Profiles());
  Writer<groundcell::Instruction> w = bus.Advertise(topics::kInstruction);
  w.Write(MakeInstruction(1));
  w.Write(MakeInstruction(2));
  std::vector<uint64_t> ids;
  Subscription late = bus.Subscribe(topics::kInstruction, [&](const groundcell::Instruction& in, const SampleInfo&) {
    ids.push_back(in.id());
  });
  EXPECT_EQ(ids.size(), 2U);
}

TEST(MemoryBus, HeartbeatDeadline) {
  MemoryBus bus(Profiles());
  std::vector<uint64_t> missed;
  uint64_t data_instance = 0;
  Subscription sub = bus.Subscribe(
      topics::kHeartbeat,
      [&](const groundcell::Heartbeat&, const SampleInfo& info) { data_instance = info.instance; },
      [&](uint64_t inst) { missed.push_back(inst); });
  Writer<groundcell::Heartbeat> w = bus.Advertise(topics::kHeartbeat);
  w.Write(MakeBeat("watchdog", 1));
  const int64_t now = MonotonicNowNs();

  bus.CheckDeadlines(now + 100 * kMs);
  EXPECT_TRUE(missed.empty());
  bus.CheckDeadlines(now + 300 * kMs);
  ASSERT_EQ(missed.size(), 1u);
  EXPECT_EQ(missed[0], data_instance);
  // reported once per period of silence, not on every check
  bus.CheckDeadlines(now + 400 * kMs);
  EXPECT_EQ(missed.size(), 1u);
  bus.CheckDeadlines(now + 600 * kMs);
  EXPECT_EQ(missed.size(), 2u);
}

TEST(MemoryBus, DataResetsTheDeadline) {
  MemoryBus bus(Profiles());
  int missed = 0;
  Subscription sub = bus.Subscribe(
      topics::kHeartbeat, [&](const groundcell::Heartbeat&, const SampleInfo&) {}, [&](uint64_t) { ++missed; });
  Writer<groundcell::Heartbeat> w = bus.Advertise(topics::kHeartbeat);
  w.Write(MakeBeat("watchdog", 1));
  bus.CheckDeadlines(MonotonicNowNs() + 300 * kMs);
  EXPECT_EQ(missed, 1);
  w.Write(MakeBeat("watchdog", 2));
  bus.CheckDeadlines(MonotonicNowNs() + 100 * kMs);
  EXPECT_EQ(missed, 1);
}

TEST(MemoryBus, DeadlineThread) {
  MemoryBus bus(Profiles());
  std::atomic<int> missed{0};
  Subscription sub = bus.Subscribe(
      topics::kHeartbeat, [](const groundcell::Heartbeat&, const SampleInfo&) {}, [&](uint64_t) { ++missed; });
  Writer<groundcell::Heartbeat> w = bus.Advertise(topics::kHeartbeat);
  const int64_t start = MonotonicNowNs();
  w.Write(MakeBeat("watchdog", 1));
  bus.StartDeadlineThread(10);
  while (missed.load() == 0 && MonotonicNowNs() - start < 3000 * kMs) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const int64_t elapsed = MonotonicNowNs() - start;
  EXPECT_EQ(missed.load(), 1);
  EXPECT_GE(elapsed, 250 * kMs);
}

TEST(MemoryBus, LateReaderDeadlineStartsAtReplay) {
  MemoryBus bus(Profiles());
  Writer<groundcell::Heartbeat> w = bus.Advertise(topics::kHeartbeat);
  w.Write(MakeBeat("watchdog", 1));
  int data = 0;
  int missed = 0;
  Subscription late = bus.Subscribe(
      topics::kHeartbeat, [&](const groundcell::Heartbeat&, const SampleInfo&) { ++data; }, [&](uint64_t) { ++missed; });
  EXPECT_EQ(data, 1);  // heartbeat is transient-local
  const int64_t now = MonotonicNowNs();
  bus.CheckDeadlines(now + 100 * kMs);
  EXPECT_EQ(missed, 0);
  bus.CheckDeadlines(now + 300 * kMs);
  EXPECT_EQ(missed, 1);
}

TEST(MemoryBus, NoDeadlineOnTopicsWithoutOne) {
  MemoryBus bus(Profiles());
  int missed = 0;
  Subscription sub = bus.Subscribe(
      topics::kServiceState, [&](const groundcell::ServiceState&, const SampleInfo&) {}, [&](uint64_t) { ++missed; });
  Writer<groundcell::ServiceState> w = bus.Advertise(topics::kServiceState);
  w.Write(MakeState("watchdog", HEALTH_STATE_ALIVE, 1));
  bus.CheckDeadlines(MonotonicNowNs() + 3600LL * 1000 * kMs);
  EXPECT_EQ(missed, 0);
}

TEST(MemoryBus, WrongTopicSpecThrows) {
  MemoryBus bus(Profiles());
  const Topic<groundcell::Heartbeat> wrong{&topics::kVerdictSpec};
  EXPECT_THROW(bus.Subscribe(wrong, [](const groundcell::Heartbeat&, const SampleInfo&) {}), Error);
  EXPECT_THROW(bus.Advertise(wrong), Error);
  try {
    bus.Advertise(wrong);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("gc/verdict carries GateVerdict, not Heartbeat"), std::string::npos)
        << e.what();
  }
}

TEST(MemoryBus, PublishedCount) {
  MemoryBus bus(Profiles());
  EXPECT_EQ(bus.Published("gc/instruction"), 0u);
  Writer<groundcell::Instruction> w = bus.Advertise(topics::kInstruction);
  w.Write(MakeInstruction(1));
  w.Write(MakeInstruction(2));
  w.Write(MakeInstruction(3));
  EXPECT_EQ(bus.Published("gc/instruction"), 3u);
  EXPECT_EQ(bus.Published("gc/verdict"), 0u);
  EXPECT_EQ(bus.Published("gc/unknown"), 0u);
}

}  // namespace
}  // namespace groundcell

namespace groundcell {
namespace {

TEST(MemoryBusLifespanTest, ExpiredTransientLocalSamplesAreNotReplayed) {
  // A profile file whose transient-local writer keeps samples for 50 ms only.
  const std::string path = ::testing::TempDir() + "/lifespan_qos.xml";
  {
    std::ofstream out(path);
    out << "<dds><profiles>"
           "<data_writer profile_name=\"service_state\"><topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth>"
           "</historyQos></topic><qos><durability><kind>TRANSIENT_LOCAL</kind></durability>"
           "<lifespan><duration><sec>0</sec><nanosec>50000000</nanosec></duration></lifespan></qos></data_writer>"
           "<data_reader profile_name=\"service_state\"><qos><durability><kind>TRANSIENT_LOCAL</kind></durability>"
           "</qos></data_reader></profiles></dds>";
  }
  MemoryBus bus(QosLibrary::LoadFastDdsXml(path));
  auto writer = bus.Advertise(topics::kServiceState);
  groundcell::ServiceState s;
  s.service_key(7);
  s.service("fresh");
  writer.Write(s);
  int early = 0;
  auto r1 = bus.Subscribe(topics::kServiceState, [&](const groundcell::ServiceState&, const SampleInfo&) { ++early; });
  EXPECT_EQ(early, 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(80));
  int late = 0;
  auto r2 = bus.Subscribe(topics::kServiceState, [&](const groundcell::ServiceState&, const SampleInfo&) { ++late; });
  EXPECT_EQ(late, 0);
}

}  // namespace
}  // namespace groundcell
