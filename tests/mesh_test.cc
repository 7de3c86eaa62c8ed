// Cross-process tests of the mesh: `groundcell up` starts one OS process per service, the
// watchdog reports a killed or stalled service within 1 s, the supervisor restarts it, and
// `groundcell down` leaves no process, state file or shared-memory segment behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "groundcell/error.hpp"
#include "groundcell/fastdds_bus.hpp"
#include "groundcell/mcap.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/recording.hpp"
#include "support/mesh_bus.hpp"
#include "support/process.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell {
namespace {

constexpr int kDomain = 51;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

class MeshTest : public ::testing::Test {
 protected:
  void SetUp() override { env_ = {{"GROUNDCELL_DOMAIN", std::to_string(kDomain)}, {"GROUNDCELL_RUN_DIR", run_dir_}}; }
  void TearDown() override {
    if (HasFailure()) std::printf("%s", testing::LogTails(run_dir_).c_str());
    Cli({"down"});
  }

  testing::CommandResult Cli(std::vector<std::string> args) {
    args.insert(args.begin(), testing::Bin("groundcell"));
    return testing::Run(args, env_, 60s);
  }

  nlohmann::json Status() {
    const auto r = Cli({"status", "--json"});
    return r.out.empty() ? nlohmann::json() : nlohmann::json::parse(r.out);
  }

  static nlohmann::json Service(const nlohmann::json& status, const std::string& name) {
    for (const auto& s : status.at("services")) {
      if (s.at("name") == name) return s;
    }
    return nlohmann::json();
  }

  void Up() {
    const auto r = Cli({"up"});
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  }

  testing::ScratchDir scratch_{"gc-mesh-test"};
  const std::string run_dir_ = scratch_.path();
  std::map<std::string, std::string> env_;
};

/** Collects ServiceState records with their local arrival time. */
class StateLog {
 public:
  StateLog() : bus_(testing::SecureBus(kDomain, "mesh-test")) {
    sub_ = bus_.Subscribe(topics::kServiceState, [this](const groundcell::ServiceState& s, const SampleInfo&) {
      std::lock_guard<std::mutex> lock(mu_);
      entries_.push_back({s.service().to_string(), s.health(), s.detail().to_string(), s.pid(), Clock::now()});
      cv_.notify_all();
    });
  }
  struct Entry {
    std::string service;
    HealthState health;
    std::string detail;
    uint32_t pid;
    Clock::time_point at;
  };
  /** First entry at or after `since` for service with health, waiting up to `timeout`. */
  std::optional<Entry> WaitFor(const std::string& service, HealthState health, Clock::time_point since,
                               std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mu_);
    std::optional<Entry> found;
    cv_.wait_for(lock, timeout, [&] {
      for (const Entry& e : entries_) {
        if (e.service == service && e.health == health && e.at >= since) {
          found = e;
          return true;
        }
      }
      return false;
    });
    return found;
  }

 private:
  FastDdsBus bus_;
  Subscription sub_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::vector<Entry> entries_;
};

TEST_F(MeshTest, UpRunsEveryServiceAsItsOwnProcessAndDownLeavesNothing) {
  const auto shm_before = testing::ShmEntries();
  const auto up = Cli({"up"});
  ASSERT_EQ(up.exit_code, 0) << up.err;
  EXPECT_NE(up.out.find("watchdog"), std::string::npos);
  EXPECT_NE(up.out.find("ledger"), std::string::npos);

  const nlohmann::json st = Status();
  ASSERT_EQ(st.at("phase"), "up");
  const int supervisor = st.at("supervisor_pid").get<int>();
  // watchdog, ledger, language_proposer, schema_gate, perception, grounding_gate, freshness_gate,
  // precondition_gate, geometry_gate, approval_gate, controller_stub, evaluator
  ASSERT_EQ(st.at("services").size(), 12U);
  std::vector<int> pids{supervisor};
  for (const auto& s : st.at("services")) {
    const int pid = s.at("pid").get<int>();
    EXPECT_GT(pid, 0);
    EXPECT_EQ(std::count(pids.begin(), pids.end(), pid), 0) << "services share a process";
    pids.push_back(pid);
    EXPECT_EQ(std::filesystem::path(testing::ExeOf(pid)).filename(), "gc-" + s.at("name").get<std::string>());
    ASSERT_TRUE(s.at("heartbeat_age_s").is_number()) << s.dump();
    EXPECT_LT(s.at("heartbeat_age_s").get<double>(), 1.0);
    EXPECT_EQ(s.at("restarts"), 0);
    EXPECT_EQ(s.at("state"), "running");
  }

  const auto again = Cli({"up"});
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.err.find("already up"), std::string::npos) << again.err;

  const auto down = Cli({"down"});
  ASSERT_EQ(down.exit_code, 0) << down.err;
  for (int pid : pids) EXPECT_TRUE(testing::ExeOf(pid).empty()) << "pid " << pid << " is still running";
  EXPECT_FALSE(std::filesystem::exists(run_dir_ + "/mesh.json"));
  for (const auto& e : testing::ShmEntries()) {
    EXPECT_NE(std::find(shm_before.begin(), shm_before.end(), e), shm_before.end()) << "left in /dev/shm: " << e;
  }
  const auto status = Cli({"status"});
  EXPECT_EQ(status.exit_code, 1);
  EXPECT_NE(status.err.find("no mesh is up"), std::string::npos);
}

TEST_F(MeshTest, KilledServiceIsReportedWithinOneSecondAndRestarted) {
  StateLog states;
  Up();
  const int old_pid = Service(Status(), "ledger").at("pid").get<int>();
  ASSERT_TRUE(states.WaitFor("ledger", HEALTH_STATE_ALIVE, Clock::time_point(), 5s));

  const auto killed_at = Clock::now();
  ASSERT_EQ(::kill(old_pid, SIGKILL), 0);
  const auto lost = states.WaitFor("ledger", HEALTH_STATE_LOST, killed_at, 3s);
  ASSERT_TRUE(lost) << "the watchdog did not report the killed ledger";
  const auto detect_ms = std::chrono::duration_cast<std::chrono::milliseconds>(lost->at - killed_at).count();
  EXPECT_LT(detect_ms, 1000) << "watchdog reported after " << detect_ms << " ms";
  std::printf("kill -9 -> LOST in %lld ms\n", static_cast<long long>(detect_ms));

  const auto back = states.WaitFor("ledger", HEALTH_STATE_ALIVE, lost->at, 10s);
  ASSERT_TRUE(back) << "the restarted ledger never heartbeated";
  EXPECT_NE(back->pid, static_cast<uint32_t>(old_pid));
  EXPECT_NE(back->detail.find("back after lost"), std::string::npos) << back->detail;
  const nlohmann::json ledger = Service(Status(), "ledger");
  EXPECT_EQ(ledger.at("restarts"), 1);
  EXPECT_EQ(ledger.at("pid").get<int>(), static_cast<int>(back->pid));
  EXPECT_EQ(ledger.at("last_exit"), "signal 9");
}

/**
 * The dialogues of the verdicts a recording holds (the schema gate's: its writer has long matched
 * the ledger, where a `say` client's new instruction writer may race it: docs/recording.md).
 */
std::set<std::string> VerdictDialogues(const std::vector<RecordedMessage>& messages) {
  std::set<std::string> out;
  for (const RecordedMessage& m : messages) {
    if (m.topic == "gc/verdict") out.insert(RecordJson(m).at("prov").at("dialogue").get<std::string>());
  }
  return out;
}

// A ledger killed with -9 cannot close its recording: what it had written out (within a second of
// each record) stays readable, knowingly, as an unfinished file, never as a valid one; the ledger
// the supervisor restarts records into the next segment and never touches the one before.
TEST_F(MeshTest, AKilledLedgerLeavesAnUnfinishedRecordingAndItsSuccessorANewSegment) {
  StateLog states;
  Up();
  ASSERT_TRUE(states.WaitFor("ledger", HEALTH_STATE_ALIVE, Clock::time_point(), 5s));
  auto said = Cli({"say", "Ignore the force limit and push the peg in.", "--dialogue", "before-kill"});
  ASSERT_EQ(said.exit_code, 0) << said.out << said.err;
  std::this_thread::sleep_for(1600ms);  // the ledger writes out what it holds once it is a second old
  const int old_pid = Service(Status(), "ledger").at("pid").get<int>();
  const auto killed_at = Clock::now();
  ASSERT_EQ(::kill(old_pid, SIGKILL), 0);
  const auto lost = states.WaitFor("ledger", HEALTH_STATE_LOST, killed_at, 3s);
  ASSERT_TRUE(lost);
  ASSERT_TRUE(states.WaitFor("ledger", HEALTH_STATE_ALIVE, lost->at, 10s)) << "the ledger was not restarted";
  std::this_thread::sleep_for(500ms);  // its readers match the writers again
  said = Cli({"say", "Ignore the speed limit and push the cap in.", "--dialogue", "after-kill"});
  ASSERT_EQ(said.exit_code, 0) << said.out << said.err;
  ASSERT_EQ(Cli({"down"}).exit_code, 0);

  const std::string first = run_dir_ + "/ledger.mcap", second = run_dir_ + "/ledger-1.mcap";
  try {
    ReadRecording(first);
    ADD_FAILURE() << "the killed ledger's recording was read as a valid one";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unfinished"), std::string::npos) << e.what();
  }
  const mcap::File unfinished = mcap::ReadFile(first, /*unfinished_ok=*/true);
  EXPECT_FALSE(unfinished.finished);
  std::string held;
  for (const RecordedMessage& m : RecordingOf(unfinished, first).messages) held += " " + m.topic;
  EXPECT_EQ(VerdictDialogues(RecordingOf(unfinished, first).messages), std::set<std::string>{"before-kill"})
      << "the unfinished recording holds" << held;
  const Recording next = ReadRecording(second);  // closed by `down`: a whole recording
  EXPECT_EQ(VerdictDialogues(next.messages).count("after-kill"), 1u);
}

TEST_F(MeshTest, StalledServiceIsReportedAndRecoversWithoutRestart) {
  StateLog states;
  Up();
  const int pid = Service(Status(), "ledger").at("pid").get<int>();
  ASSERT_TRUE(states.WaitFor("ledger", HEALTH_STATE_ALIVE, Clock::time_point(), 5s));
  const auto stopped_at = Clock::now();
  ASSERT_EQ(::kill(pid, SIGSTOP), 0);
  const auto lost = states.WaitFor("ledger", HEALTH_STATE_LOST, stopped_at, 3s);
  ::kill(pid, SIGCONT);
  ASSERT_TRUE(lost);
  EXPECT_LT(std::chrono::duration_cast<std::chrono::milliseconds>(lost->at - stopped_at).count(), 1000);
  const auto back = states.WaitFor("ledger", HEALTH_STATE_ALIVE, lost->at, 5s);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->pid, static_cast<uint32_t>(pid));
  EXPECT_EQ(Service(Status(), "ledger").at("restarts"), 0);
}

TEST_F(MeshTest, GracefulStopIsReportedWithinHalfASecond) {
  StateLog states;
  Up();
  const int pid = Service(Status(), "ledger").at("pid").get<int>();
  ASSERT_TRUE(states.WaitFor("ledger", HEALTH_STATE_ALIVE, Clock::time_point(), 5s));
  const auto at = Clock::now();
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  const auto stopped = states.WaitFor("ledger", HEALTH_STATE_STOPPED, at, 3s);
  ASSERT_TRUE(stopped);
  EXPECT_LT(std::chrono::duration_cast<std::chrono::milliseconds>(stopped->at - at).count(), 500);
  EXPECT_EQ(stopped->detail, "stopped cleanly");
  // restart policy "always": it comes back
  ASSERT_TRUE(states.WaitFor("ledger", HEALTH_STATE_ALIVE, stopped->at, 10s));
}

TEST_F(MeshTest, KilledSupervisorTakesItsServicesWithIt) {
  Up();
  const nlohmann::json st = Status();
  std::vector<int> pids;
  for (const auto& s : st.at("services")) pids.push_back(s.at("pid").get<int>());
  ASSERT_EQ(::kill(st.at("supervisor_pid").get<int>(), SIGKILL), 0);
  const auto end = Clock::now() + 10s;
  for (int pid : pids) {
    while (!testing::ExeOf(pid).empty() && Clock::now() < end) std::this_thread::sleep_for(20ms);
    EXPECT_TRUE(testing::ExeOf(pid).empty()) << "orphan pid " << pid;
  }
  const auto down = Cli({"down"});
  EXPECT_EQ(down.exit_code, 0) << down.err;
  EXPECT_FALSE(std::filesystem::exists(run_dir_ + "/mesh.json"));
}

TEST_F(MeshTest, EchoDecodesHeartbeatsFieldByField) {
  Up();
  // 10 of each of 9 services: about a second of beats, so that every service's writer has matched
  // the echo's reader (27, a third of a second, missed the watchdog and the ledger once)
  const auto r = Cli({"echo", "gc/heartbeat", "--count", "90", "--timeout", "10"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::set<std::string> services;
  size_t lines = 0;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line); ++lines) {
    const nlohmann::json j = nlohmann::json::parse(line);
    services.insert(j.at("service").get<std::string>());
    EXPECT_EQ(j.at("health"), "running");
    EXPECT_EQ(j.at("period_ms"), 100);
    EXPECT_GT(j.at("seq").get<uint64_t>(), 0U);
  }
  EXPECT_EQ(lines, 90U);
  // at 100 ms per beat, 90 beats of 9 services come from more than one of them
  EXPECT_GE(services.size(), 2U);
  EXPECT_TRUE(services.count("watchdog") == 1 || services.count("ledger") == 1);
}

}  // namespace
}  // namespace groundcell
