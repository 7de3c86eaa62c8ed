#include "watchdog_core.hpp"

#include <gtest/gtest.h>

#include <string>

namespace groundcell::watchdog {
namespace {

constexpr int64_t kMs = 1000000;
constexpr int64_t kT0 = 1700000000LL * 1000 * kMs;  // a wall-clock instant

groundcell::Heartbeat Beat(const std::string& service, uint64_t key, uint32_t pid, uint64_t seq,
                           groundcell::HealthState health = groundcell::HEALTH_STATE_RUNNING) {
  groundcell::Heartbeat hb;
  hb.service_key(key);
  hb.service(service);
  hb.pid(pid);
  hb.seq(seq);
  hb.health(health);
  return hb;
}

TEST(WatchdogCore, FirstHeartbeatIsAlive) {
  WatchdogCore core;
  const auto s = core.OnHeartbeat(Beat("ledger", 11, 100, 1), 1, kT0);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->service_key(), 11u);
  EXPECT_EQ(s->service().to_string(), "ledger");
  EXPECT_EQ(s->previous(), groundcell::HEALTH_STATE_NONE);
  EXPECT_EQ(s->health(), groundcell::HEALTH_STATE_ALIVE);
  EXPECT_EQ(s->pid(), 100u);
  EXPECT_EQ(s->last_seq(), 1u);
  EXPECT_EQ(s->last_heartbeat_wall_ns(), kT0);
  EXPECT_EQ(s->changed_wall_ns(), kT0);
  EXPECT_EQ(s->detail().to_string(), "first heartbeat");
}

TEST(WatchdogCore, FurtherHeartbeatsChangeNothing) {
  WatchdogCore core;
  ASSERT_TRUE(core.OnHeartbeat(Beat("ledger", 11, 100, 1), 1, kT0).has_value());
  EXPECT_FALSE(core.OnHeartbeat(Beat("ledger", 11, 100, 2), 1, kT0 + 100 * kMs).has_value());
  EXPECT_FALSE(core.OnHeartbeat(Beat("ledger", 11, 100, 3), 1, kT0 + 200 * kMs).has_value());
  ASSERT_EQ(core.States().size(), 1u);
  EXPECT_EQ(core.States()[0].last_seq(), 3u);
}

TEST(WatchdogCore, DeadlineMissedIsLost) {
  WatchdogCore core;
  core.OnHeartbeat(Beat("ledger", 11, 100, 5), 1, kT0);
  const auto s = core.OnDeadlineMissed(1, kT0 + 300 * kMs);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->previous(), groundcell::HEALTH_STATE_ALIVE);
  EXPECT_EQ(s->health(), groundcell::HEALTH_STATE_LOST);
  EXPECT_EQ(s->pid(), 100u);
  EXPECT_EQ(s->last_seq(), 5u);
  EXPECT_EQ(s->last_heartbeat_wall_ns(), kT0);
  EXPECT_EQ(s->changed_wall_ns(), kT0 + 300 * kMs);
  const std::string detail = s->detail().to_string();
  EXPECT_NE(detail.find("deadline missed"), std::string::npos) << detail;
  EXPECT_NE(detail.find("silent for 300 ms"), std::string::npos) << detail;
}

TEST(WatchdogCore, DeadlineForUnknownInstance) {
  WatchdogCore core;
  EXPECT_FALSE(core.OnDeadlineMissed(42, kT0).has_value());
  core.OnHeartbeat(Beat("ledger", 11, 100, 1), 1, kT0);
  EXPECT_FALSE(core.OnDeadlineMissed(42, kT0 + 300 * kMs).has_value());
  // an unknown instance does not create an entry
  EXPECT_EQ(core.States().size(), 1u);
}

TEST(WatchdogCore, RepeatedDeadlineWhileLost) {
  WatchdogCore core;
  core.OnHeartbeat(Beat("ledger", 11, 100, 1), 1, kT0);
  ASSERT_TRUE(core.OnDeadlineMissed(1, kT0 + 250 * kMs).has_value());
  EXPECT_FALSE(core.OnDeadlineMissed(1, kT0 + 500 * kMs).has_value());
  EXPECT_FALSE(core.OnDeadlineMissed(1, kT0 + 750 * kMs).has_value());
  EXPECT_EQ(core.States()[0].health(), groundcell::HEALTH_STATE_LOST);
}

TEST(WatchdogCore, BackAfterLostWithNewPid) {
  WatchdogCore core;
  core.OnHeartbeat(Beat("ledger", 11, 100, 9), 1, kT0);
  core.OnDeadlineMissed(1, kT0 + 300 * kMs);
  const auto s = core.OnHeartbeat(Beat("ledger", 11, 200, 1), 1, kT0 + 2000 * kMs);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->previous(), groundcell::HEALTH_STATE_LOST);
  EXPECT_EQ(s->health(), groundcell::HEALTH_STATE_ALIVE);
  EXPECT_EQ(s->pid(), 200u);
  EXPECT_EQ(s->last_seq(), 1u);
  const std::string detail = s->detail().to_string();
  EXPECT_NE(detail.find("back after lost"), std::string::npos) << detail;
  EXPECT_NE(detail.find("100"), std::string::npos) << detail;
  EXPECT_NE(detail.find("200"), std::string::npos) << detail;
  EXPECT_EQ(detail, "back after lost (pid 100 -> 200)");
}

TEST(WatchdogCore, BackAfterLostSamePid) {
  WatchdogCore core;
  core.OnHeartbeat(Beat("ledger", 11, 100, 1), 1, kT0);
  core.OnDeadlineMissed(1, kT0 + 300 * kMs);  // e.g. SIGSTOP then SIGCONT
  const auto s = core.OnHeartbeat(Beat("ledger", 11, 100, 2), 1, kT0 + 900 * kMs);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->health(), groundcell::HEALTH_STATE_ALIVE);
  EXPECT_EQ(s->detail().to_string(), "back after lost");
}

TEST(WatchdogCore, StoppingHeartbeatIsStopped) {
  WatchdogCore core;
  core.OnHeartbeat(Beat("ledger", 11, 100, 1), 1, kT0);
  const auto s = core.OnHeartbeat(Beat("ledger", 11, 100, 2, groundcell::HEALTH_STATE_STOPPING), 1, kT0 + 50 * kMs);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->previous(), groundcell::HEALTH_STATE_ALIVE);
  EXPECT_EQ(s->health(), groundcell::HEALTH_STATE_STOPPED);
  EXPECT_EQ(s->detail().to_string(), "stopped cleanly");
  // the deadline that follows a clean stop is expected, not a loss
  EXPECT_FALSE(core.OnDeadlineMissed(1, kT0 + 300 * kMs).has_value());
  // a repeated STOPPING heartbeat changes nothing
  EXPECT_FALSE(
      core.OnHeartbeat(Beat("ledger", 11, 100, 3, groundcell::HEALTH_STATE_STOPPING), 1, kT0 + 60 * kMs).has_value());
  EXPECT_EQ(core.States()[0].health(), groundcell::HEALTH_STATE_STOPPED);
}

TEST(WatchdogCore, BackAfterStop) {
  WatchdogCore core;
  core.OnHeartbeat(Beat("ledger", 11, 100, 1), 1, kT0);
  core.OnHeartbeat(Beat("ledger", 11, 100, 2, groundcell::HEALTH_STATE_STOPPING), 1, kT0 + 50 * kMs);
  const auto s = core.OnHeartbeat(Beat("ledger", 11, 300, 1), 1, kT0 + 5000 * kMs);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->previous(), groundcell::HEALTH_STATE_STOPPED);
  EXPECT_EQ(s->health(), groundcell::HEALTH_STATE_ALIVE);
  EXPECT_EQ(s->detail().to_string(), "back after stop (pid 100 -> 300)");
}

TEST(WatchdogCore, PidChangeWhileAliveIsARestart) {
  WatchdogCore core;
  core.OnHeartbeat(Beat("ledger", 11, 100, 7), 1, kT0);
  const auto s = core.OnHeartbeat(Beat("ledger", 11, 101, 1), 1, kT0 + 150 * kMs);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->previous(), groundcell::HEALTH_STATE_ALIVE);
  EXPECT_EQ(s->health(), groundcell::HEALTH_STATE_ALIVE);
  EXPECT_EQ(s->pid(), 101u);
  const std::string detail = s->detail().to_string();
  EXPECT_NE(detail.find("restarted"), std::string::npos) << detail;
  EXPECT_NE(detail.find("100 -> 101"), std::string::npos) << detail;
}

TEST(WatchdogCore, AvailableSinceFollowsLossAndRestart) {
  WatchdogCore core;
  EXPECT_EQ(core.AvailableSince("ledger"), 0) << "never seen";
  groundcell::Heartbeat first = Beat("ledger", 11, 100, 1);
  first.started_wall_ns(kT0 - 5000 * kMs);
  core.OnHeartbeat(first, 1, kT0);
  EXPECT_EQ(core.AvailableSince("ledger"), kT0 - 5000 * kMs) << "first seen: available since its process started";
  core.OnHeartbeat(Beat("ledger", 11, 100, 2), 1, kT0 + 100 * kMs);
  EXPECT_EQ(core.AvailableSince("ledger"), kT0 - 5000 * kMs) << "beats of the same process change nothing";
  core.OnDeadlineMissed(1, kT0 + 500 * kMs);
  EXPECT_EQ(core.AvailableSince("ledger"), 0) << "lost";
  core.OnHeartbeat(Beat("ledger", 11, 100, 3), 1, kT0 + 900 * kMs);
  EXPECT_EQ(core.AvailableSince("ledger"), kT0 + 900 * kMs) << "back after lost: available from then";
  // restarted within a heartbeat deadline: never seen lost, but a new process since it started
  groundcell::Heartbeat restarted = Beat("ledger", 11, 101, 1);
  restarted.started_wall_ns(kT0 + 1000 * kMs);
  core.OnHeartbeat(restarted, 1, kT0 + 1100 * kMs);
  EXPECT_EQ(core.AvailableSince("ledger"), kT0 + 1000 * kMs);
}

TEST(WatchdogCore, StatesSortedByName) {
  WatchdogCore core;
  core.OnHeartbeat(Beat("watchdog", 1, 10, 1), 101, kT0);  // key order differs from name order
  core.OnHeartbeat(Beat("ledger", 3, 20, 4), 102, kT0);
  core.OnHeartbeat(Beat("approval_gate", 2, 30, 9), 103, kT0);
  core.OnDeadlineMissed(102, kT0 + 300 * kMs);
  const auto states = core.States();
  ASSERT_EQ(states.size(), 3u);
  EXPECT_EQ(states[0].service().to_string(), "approval_gate");
  EXPECT_EQ(states[1].service().to_string(), "ledger");
  EXPECT_EQ(states[2].service().to_string(), "watchdog");
  EXPECT_EQ(states[0].health(), groundcell::HEALTH_STATE_ALIVE);
  EXPECT_EQ(states[1].health(), groundcell::HEALTH_STATE_LOST);
  EXPECT_EQ(states[1].pid(), 20u);
  EXPECT_EQ(states[1].last_seq(), 4u);
  EXPECT_EQ(states[2].service_key(), 1u);
}

TEST(WatchdogCore, ServicesAreIndependent) {
  WatchdogCore core;
  core.OnHeartbeat(Beat("a", 1, 10, 1), 101, kT0);
  core.OnHeartbeat(Beat("b", 2, 20, 1), 102, kT0);
  const auto lost = core.OnDeadlineMissed(101, kT0 + 300 * kMs);
  ASSERT_TRUE(lost.has_value());
  EXPECT_EQ(lost->service().to_string(), "a");
  const auto states = core.States();
  EXPECT_EQ(states[0].health(), groundcell::HEALTH_STATE_LOST);
  EXPECT_EQ(states[1].health(), groundcell::HEALTH_STATE_ALIVE);
}

}  // namespace
}  // namespace groundcell::watchdog
