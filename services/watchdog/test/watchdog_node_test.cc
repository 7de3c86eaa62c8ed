#include "watchdog_node.hpp"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "groundcell/clock.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/memory_bus.hpp"
#include "groundcell/qos.hpp"

namespace groundcell::watchdog {
namespace {

constexpr int64_t kMs = 1000000;

class WatchdogNodeTest : public ::testing::Test {
 protected:
  WatchdogNodeTest()
      : bus_(QosLibrary::LoadFastDdsXml(std::string(GC_SOURCE_DIR) + "/qos/fastdds/groundcell.xml")),
        ctx_(Options(), bus_, MakeStderrJsonLogger("watchdog")) {
    states_sub_ = bus_.Subscribe(topics::kServiceState,
                                 [this](const groundcell::ServiceState& s, const SampleInfo&) { states_.push_back(s); });
    watchdog_ = std::make_unique<Watchdog>(ctx_);
    heartbeats_ = bus_.Advertise(topics::kHeartbeat);
  }

  static ServiceOptions Options() {
    ServiceOptions o;
    o.name = "watchdog";
    return o;
  }

  MemoryBus bus_;
  ServiceContext ctx_;
  std::vector<groundcell::ServiceState> states_;
  Subscription states_sub_;
  std::unique_ptr<Watchdog> watchdog_;
  Writer<groundcell::Heartbeat> heartbeats_;
};

TEST_F(WatchdogNodeTest, HeartbeatThenDeadline) {
  EXPECT_EQ(bus_.Published("gc/service_state"), 0u);
  heartbeats_.Write(MakeHeartbeat("ledger", STAGE_NONE, 1, HEALTH_STATE_RUNNING, WallNowNs(), 100));
  ASSERT_EQ(states_.size(), 1u);
  EXPECT_EQ(states_[0].service().to_string(), "ledger");
  EXPECT_EQ(states_[0].service_key(), ServiceKeyOf("ledger").value());
  EXPECT_EQ(states_[0].previous(), HEALTH_STATE_NONE);
  EXPECT_EQ(states_[0].health(), HEALTH_STATE_ALIVE);
  EXPECT_EQ(states_[0].last_seq(), 1u);

  // a second heartbeat in time changes nothing
  heartbeats_.Write(MakeHeartbeat("ledger", STAGE_NONE, 2, HEALTH_STATE_RUNNING, WallNowNs(), 100));
  EXPECT_EQ(states_.size(), 1u);

  const int64_t now = MonotonicNowNs();
  bus_.CheckDeadlines(now + 100 * kMs);
  EXPECT_EQ(states_.size(), 1u);
  bus_.CheckDeadlines(now + 300 * kMs);
  ASSERT_EQ(states_.size(), 2u);
  EXPECT_EQ(states_[1].service().to_string(), "ledger");
  EXPECT_EQ(states_[1].previous(), HEALTH_STATE_ALIVE);
  EXPECT_EQ(states_[1].health(), HEALTH_STATE_LOST);
  EXPECT_EQ(states_[1].last_seq(), 2u);
  EXPECT_EQ(bus_.Published("gc/service_state"), 2u);

  // further silence is not reported again
  bus_.CheckDeadlines(now + 600 * kMs);
  EXPECT_EQ(states_.size(), 2u);

  // back
  heartbeats_.Write(MakeHeartbeat("ledger", STAGE_NONE, 3, HEALTH_STATE_RUNNING, WallNowNs(), 100));
  ASSERT_EQ(states_.size(), 3u);
  EXPECT_EQ(states_[2].previous(), HEALTH_STATE_LOST);
  EXPECT_EQ(states_[2].health(), HEALTH_STATE_ALIVE);
}

TEST_F(WatchdogNodeTest, CleanStopIsNotLost) {
  heartbeats_.Write(MakeHeartbeat("ledger", STAGE_NONE, 1, HEALTH_STATE_RUNNING, WallNowNs(), 100));
  heartbeats_.Write(MakeHeartbeat("ledger", STAGE_NONE, 2, HEALTH_STATE_STOPPING, WallNowNs(), 100));
  ASSERT_EQ(states_.size(), 2u);
  EXPECT_EQ(states_[1].health(), HEALTH_STATE_STOPPED);
  bus_.CheckDeadlines(MonotonicNowNs() + 300 * kMs);
  EXPECT_EQ(states_.size(), 2u);
}

TEST_F(WatchdogNodeTest, LateJoinerSeesCurrentStatePerService) {
  heartbeats_.Write(MakeHeartbeat("ledger", STAGE_NONE, 1, HEALTH_STATE_RUNNING, WallNowNs(), 100));
  heartbeats_.Write(MakeHeartbeat("planner", STAGE_NONE, 1, HEALTH_STATE_RUNNING, WallNowNs(), 100));
  heartbeats_.Write(MakeHeartbeat("planner", STAGE_NONE, 2, HEALTH_STATE_STOPPING, WallNowNs(), 100));
  std::map<std::string, HealthState> late;
  Subscription sub = bus_.Subscribe(topics::kServiceState, [&](const groundcell::ServiceState& s, const SampleInfo&) {
    late[s.service().to_string()] = s.health();
  });
  ASSERT_EQ(late.size(), 2u);
  EXPECT_EQ(late["ledger"], HEALTH_STATE_ALIVE);
  EXPECT_EQ(late["planner"], HEALTH_STATE_STOPPED);
}

TEST_F(WatchdogNodeTest, NoCallbacksAfterBeginStop) {
  ctx_.BeginStop();
  heartbeats_.Write(MakeHeartbeat("ledger", STAGE_NONE, 1, HEALTH_STATE_RUNNING, WallNowNs(), 100));
  EXPECT_TRUE(states_.empty());
}

}  // namespace
}  // namespace groundcell::watchdog
