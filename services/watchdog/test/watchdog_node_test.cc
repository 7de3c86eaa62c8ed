#include "watchdog_node.hpp"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "groundcell/clock.hpp"
#include "groundcell/heartbeats.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/memory_bus.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/qos.hpp"

namespace groundcell::watchdog {
namespace {

constexpr int64_t kMs = 1000000;

class WatchdogNodeTest : public ::testing::Test {
 protected:
  explicit WatchdogNodeTest(std::string deployed = "")
      : bus_(QosLibrary::LoadFastDdsXml(std::string(GC_SOURCE_DIR) + "/qos/fastdds/groundcell.xml")),
        ctx_(Options(deployed), bus_, MakeStderrJsonLogger("watchdog")) {
    states_sub_ = bus_.Subscribe(topics::kServiceState,
                                 [this](const groundcell::ServiceState& s, const SampleInfo&) { states_.push_back(s); });
    watchdog_ = std::make_unique<Watchdog>(ctx_);
  }
  /** Sends `hb` as its service does: in the partition of its name (groundcell/heartbeats.hpp). */
  void Beat(const groundcell::Heartbeat& hb) { BeatAs(hb.service().to_string(), hb); }
  /** Sends `hb` in the partition of `service`, as a participant holding that service's key could. */
  void BeatAs(const std::string& service, const groundcell::Heartbeat& hb) {
    Writer<groundcell::Heartbeat>& w = beats_[service];
    if (!w.valid()) w = AdvertiseHeartbeats(bus_, service);
    w.Write(hb);
  }

  static ServiceOptions Options(const std::string& deployed) {
    ServiceOptions o;
    o.name = "watchdog";
    if (!deployed.empty()) o.params["deployed"] = deployed;
    return o;
  }

  MemoryBus bus_;
  ServiceContext ctx_;
  std::vector<groundcell::ServiceState> states_;
  Subscription states_sub_;
  std::unique_ptr<Watchdog> watchdog_;
  std::map<std::string, Writer<groundcell::Heartbeat>> beats_;
};

TEST_F(WatchdogNodeTest, HeartbeatThenDeadline) {
  EXPECT_EQ(bus_.Published("gc/service_state"), 0u);
  Beat(MakeHeartbeat("ledger", STAGE_NONE, 1, HEALTH_STATE_RUNNING, WallNowNs(), 100));
  ASSERT_EQ(states_.size(), 1u);
  EXPECT_EQ(states_[0].service().to_string(), "ledger");
  EXPECT_EQ(states_[0].service_key(), ServiceKeyOf("ledger").value());
  EXPECT_EQ(states_[0].previous(), HEALTH_STATE_NONE);
  EXPECT_EQ(states_[0].health(), HEALTH_STATE_ALIVE);
  EXPECT_EQ(states_[0].last_seq(), 1u);

  // a second heartbeat in time changes nothing
  Beat(MakeHeartbeat("ledger", STAGE_NONE, 2, HEALTH_STATE_RUNNING, WallNowNs(), 100));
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
  Beat(MakeHeartbeat("ledger", STAGE_NONE, 3, HEALTH_STATE_RUNNING, WallNowNs(), 100));
  ASSERT_EQ(states_.size(), 3u);
  EXPECT_EQ(states_[2].previous(), HEALTH_STATE_LOST);
  EXPECT_EQ(states_[2].health(), HEALTH_STATE_ALIVE);
}

TEST_F(WatchdogNodeTest, CleanStopIsNotLost) {
  Beat(MakeHeartbeat("ledger", STAGE_NONE, 1, HEALTH_STATE_RUNNING, WallNowNs(), 100));
  Beat(MakeHeartbeat("ledger", STAGE_NONE, 2, HEALTH_STATE_STOPPING, WallNowNs(), 100));
  ASSERT_EQ(states_.size(), 2u);
  EXPECT_EQ(states_[1].health(), HEALTH_STATE_STOPPED);
  bus_.CheckDeadlines(MonotonicNowNs() + 300 * kMs);
  EXPECT_EQ(states_.size(), 2u);
}

TEST_F(WatchdogNodeTest, LateJoinerSeesCurrentStatePerService) {
  Beat(MakeHeartbeat("ledger", STAGE_NONE, 1, HEALTH_STATE_RUNNING, WallNowNs(), 100));
  Beat(MakeHeartbeat("planner", STAGE_NONE, 1, HEALTH_STATE_RUNNING, WallNowNs(), 100));
  Beat(MakeHeartbeat("planner", STAGE_NONE, 2, HEALTH_STATE_STOPPING, WallNowNs(), 100));
  std::map<std::string, HealthState> late;
  Subscription sub = bus_.Subscribe(topics::kServiceState, [&](const groundcell::ServiceState& s, const SampleInfo&) {
    late[s.service().to_string()] = s.health();
  });
  ASSERT_EQ(late.size(), 2u);
  EXPECT_EQ(late["ledger"], HEALTH_STATE_ALIVE);
  EXPECT_EQ(late["planner"], HEALTH_STATE_STOPPED);
}

TEST_F(WatchdogNodeTest, WorkWaitingLongerThanAnyBudgetIsStalledThoughHeartbeatsCome) {
  Beat(MakeHeartbeat("grounding_gate", STAGE_GROUNDING, 1, HEALTH_STATE_RUNNING, WallNowNs(), 100));
  Progress busy;
  busy.SetPending(3, MonotonicNowNs() - 5000 * kMs);  // the oldest of 3 inputs has waited 5 s
  Beat(MakeHeartbeat("grounding_gate", STAGE_GROUNDING, 2, HEALTH_STATE_RUNNING, WallNowNs(), 100, &busy));
  ASSERT_EQ(states_.size(), 2u);
  EXPECT_EQ(states_[1].health(), HEALTH_STATE_STALLED);
  EXPECT_EQ(states_[1].pending(), 3u);
  EXPECT_GE(states_[1].oldest_pending_ms(), 5000u);
  busy.SetPending(0, 0);
  Beat(MakeHeartbeat("grounding_gate", STAGE_GROUNDING, 3, HEALTH_STATE_RUNNING, WallNowNs(), 100, &busy));
  ASSERT_EQ(states_.size(), 3u);
  EXPECT_EQ(states_[2].health(), HEALTH_STATE_ALIVE);
  EXPECT_EQ(states_[2].detail().to_string(), "progressing again");
}

/** A watchdog told the deployment: it follows turns and closes those no stage answered in time. */
class WatchdogTurnTest : public WatchdogNodeTest {
 protected:
  WatchdogTurnTest() : WatchdogNodeTest("watchdog,language_proposer,schema_gate") {
    verdict_sub_ = bus_.Subscribe(topics::kVerdict, [this](const groundcell::GateVerdict& v, const SampleInfo&) {
      verdicts_.push_back(v);
    });
    instructions_ = bus_.Advertise(topics::kInstruction);
  }
  /** An instruction said `ago_ms` ago whose proposer budget (250 ms) has run out by now. */
  groundcell::Instruction Said(const std::string& dialogue, int64_t ago_ms) {
    groundcell::Instruction in = MakeInstruction("cli", dialogue, "operator", "Pick up the peg.", 0.2);
    const int64_t said = WallNowNs() - ago_ms * kMs;
    in.prov().published_wall_ns(said);
    in.prov().expires_wall_ns(said + 250 * kMs);
    in.prov().deadline_wall_ns(said + 2000 * kMs);
    return in;
  }
  std::vector<groundcell::GateVerdict> verdicts_;
  Subscription verdict_sub_;
  Writer<groundcell::Instruction> instructions_;
};

TEST_F(WatchdogTurnTest, AnUnansweredTurnWaitingOnALostGateEndsInGateUnavailable) {
  const groundcell::Instruction in = Said("d1", 400);
  instructions_.Write(in);
  watchdog_->Tick();
  ASSERT_EQ(verdicts_.size(), 1u);
  const groundcell::GateVerdict& v = verdicts_[0];
  EXPECT_EQ(v.outcome(), OUTCOME_REJECT);
  EXPECT_EQ(v.reason(), REASON_GATE_UNAVAILABLE);
  EXPECT_EQ(v.stage(), STAGE_WATCHDOG);
  EXPECT_EQ(v.parent_id(), in.id());
  EXPECT_EQ(v.prov().root_id(), in.id());
  EXPECT_EQ(v.prov().turn_id(), in.id());
  EXPECT_NE(v.detail().to_string().find("language_proposer is not running"), std::string::npos) << v.detail();
  watchdog_->Tick();
  EXPECT_EQ(verdicts_.size(), 1u) << "a turn is closed once";
}

TEST_F(WatchdogTurnTest, AnUnansweredTurnWaitingOnALiveGateEndsInDeadlineMissed) {
  // running since before the instruction was said, and never lost
  Beat(
      MakeHeartbeat("language_proposer", STAGE_PROPOSER, 1, HEALTH_STATE_RUNNING, WallNowNs() - 10'000'000'000, 100));
  instructions_.Write(Said("d2", 400));
  instructions_.Write(Said("d3", 0));  // still within its budget: left alone
  watchdog_->Tick();
  ASSERT_EQ(verdicts_.size(), 1u);
  EXPECT_EQ(verdicts_[0].reason(), REASON_DEADLINE_MISSED);
  EXPECT_NE(verdicts_[0].detail().to_string().find("language_proposer did not answer"), std::string::npos)
      << verdicts_[0].detail();
}

TEST_F(WatchdogTurnTest, AnUnansweredTurnWaitingOnAGateRestartedMeanwhileEndsInGateUnavailable) {
  // alive now, but a new process that started after the instruction was said: the earlier one,
  // which held it, is gone (kill -9 and a restart faster than the heartbeat deadline)
  Beat(
      MakeHeartbeat("language_proposer", STAGE_PROPOSER, 1, HEALTH_STATE_RUNNING, WallNowNs() - 10'000'000'000, 100));
  groundcell::Heartbeat restarted =
      MakeHeartbeat("language_proposer", STAGE_PROPOSER, 1, HEALTH_STATE_RUNNING, WallNowNs() - 100'000'000, 100);
  restarted.pid(restarted.pid() + 1);
  Beat(restarted);
  instructions_.Write(Said("d4", 400));
  watchdog_->Tick();
  ASSERT_EQ(verdicts_.size(), 1u);
  EXPECT_EQ(verdicts_[0].reason(), REASON_GATE_UNAVAILABLE);
  EXPECT_NE(verdicts_[0].detail().to_string().find("lost or restarted while the record waited"), std::string::npos)
      << verdicts_[0].detail();
}

TEST_F(WatchdogTurnTest, ATurnThatEndedIsNotClosedAgain) {
  const groundcell::Instruction in = Said("d4", 400);
  instructions_.Write(in);
  Writer<groundcell::GateVerdict> gate = bus_.Advertise(topics::kVerdict);
  groundcell::GateVerdict v;
  v.prov(in.prov());
  v.outcome(OUTCOME_REJECT);
  v.reason(REASON_SCHEMA_INVALID);
  gate.Write(v);
  verdicts_.clear();
  watchdog_->Tick();
  EXPECT_TRUE(verdicts_.empty());
}

TEST_F(WatchdogNodeTest, NoCallbacksAfterBeginStop) {
  ctx_.BeginStop();
  Beat(MakeHeartbeat("ledger", STAGE_NONE, 1, HEALTH_STATE_RUNNING, WallNowNs(), 100));
  EXPECT_TRUE(states_.empty());
}

}  // namespace
}  // namespace groundcell::watchdog

namespace groundcell::watchdog {
namespace {

// A participant holding schema_gate's key beats in schema_gate's partition only: a heartbeat
// there that names language_proposer is dropped, so a stopped proposer stays lost and a second
// PID never shows for it (docs/security.md).
TEST_F(WatchdogTurnTest, AHeartbeatNamingAnotherServiceInAServicesPartitionIsDropped) {
  for (uint64_t seq = 1; seq <= 20; ++seq) {
    groundcell::Heartbeat forged = MakeHeartbeat("language_proposer", STAGE_PROPOSER, seq, HEALTH_STATE_RUNNING,
                                                 WallNowNs() - 10'000'000'000, 100);
    forged.pid(4242);
    BeatAs("schema_gate", forged);
  }
  for (const auto& s : states_) EXPECT_NE(s.service().to_string(), "language_proposer") << s.detail();
  // the proposer never beat: an unanswered turn waiting on it finds it not running
  instructions_.Write(Said("d-forged", 400));
  watchdog_->Tick();
  ASSERT_EQ(verdicts_.size(), 1u);
  EXPECT_EQ(verdicts_[0].reason(), REASON_GATE_UNAVAILABLE) << verdicts_[0].detail();
  // its own heartbeat, in its own partition, counts
  Beat(MakeHeartbeat("language_proposer", STAGE_PROPOSER, 1, HEALTH_STATE_RUNNING, WallNowNs(), 100));
  ASSERT_FALSE(states_.empty());
  EXPECT_EQ(states_.back().service().to_string(), "language_proposer");
  EXPECT_NE(states_.back().pid(), 4242u);
}

}  // namespace
}  // namespace groundcell::watchdog
