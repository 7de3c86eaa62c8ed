// Stalls across real processes (docs/architecture.md, "Stalls"). A gate stopped (SIGSTOP) for
// less than its participant lease resumes in full service, and an instruction said while it was
// stopped is answered; a gate stopped longer is killed and restarted by the supervisor before its
// peers drop its participant, so the path never stays half-connected; a service stopped past the
// lease without a supervisor exits to be restarted rather than run half-connected.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include <nlohmann/json.hpp>

#include "support/process.hpp"
#include "support/mesh_fixture.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
constexpr int kDomain = 57;

class StallTest : public testing::MeshFixture {
 protected:
  StallTest() : MeshFixture(kDomain, "gc-stall-") {}
  std::vector<std::string> SayArgs(const std::string& dialogue) {
    return {testing::Bin("groundcell"), "say", "Insert that blue bracket into socket A.", "--scene",
            std::string(GC_SOURCE_DIR) + "/scenes/two-blue-brackets", "--dialogue", dialogue, "--timeout", "8"};
  }
  /** The instruction's outcome, which needs the grounding gate: two identical brackets, one question. */
  static void ExpectAsked(const testing::CommandResult& r) {
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("outcome"), "clarify") << r.out;
    EXPECT_EQ(j.at("reason"), "object_ambiguous") << r.out;
  }

};

TEST_F(StallTest, GateStoppedShorterThanItsLeaseResumesInFullService) {
  ASSERT_EQ(Cli({"up"}).exit_code, 0);
  ExpectAsked(testing::Run(SayArgs("before"), env_, 30s));
  const int pid = Service("grounding_gate").at("pid").get<int>();
  ASSERT_EQ(::kill(pid, SIGSTOP), 0);
  // said while the gate is stopped: it waits, and is answered once the gate runs again
  testing::Background queued(SayArgs("during"), env_);
  std::this_thread::sleep_for(1500ms);
  ASSERT_EQ(::kill(pid, SIGCONT), 0);
  const auto resumed = Clock::now();
  std::string out, line;
  while (queued.ReadLine(line, 10s)) out += line + "\n";
  const auto answered_ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - resumed).count();
  EXPECT_EQ(queued.Wait(10s), 0) << out;
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j.at("reason"), "object_ambiguous") << out;
  // back in full service within 1 s of SIGCONT: the instruction that waited is answered by then
  EXPECT_LT(answered_ms, 1000) << "the queued instruction was answered " << answered_ms << " ms after SIGCONT";
  // and the path is whole within a second of SIGCONT
  const auto after = testing::Run(SayArgs("after"), env_, 30s);
  ExpectAsked(after);
  std::printf("stopped 1.5 s: queued instruction answered %lld ms after SIGCONT\n", static_cast<long long>(answered_ms));
  const auto g = Service("grounding_gate");
  EXPECT_EQ(g.at("restarts"), 0) << g.dump();
  EXPECT_EQ(g.at("pid"), pid);
}

TEST_F(StallTest, GateStoppedPastItsLeaseIsRestartedNotLeftHalfConnected) {
  ASSERT_EQ(Cli({"up"}).exit_code, 0);
  ExpectAsked(testing::Run(SayArgs("before"), env_, 30s));
  const int pid = Service("grounding_gate").at("pid").get<int>();
  const auto stopped = Clock::now();
  ASSERT_EQ(::kill(pid, SIGSTOP), 0);
  // the supervisor kills it after stall_restart (2 s of silence), before the 3 s lease runs out
  nlohmann::json g;
  while (Clock::now() - stopped < 6s) {
    g = Service("grounding_gate");
    if (!g.is_null() && g.at("restarts").get<int>() >= 1) break;
    std::this_thread::sleep_for(100ms);
  }
  const auto killed_ms = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - stopped).count();
  ::kill(pid, SIGCONT);
  ASSERT_FALSE(g.is_null());
  EXPECT_EQ(g.at("restarts"), 1) << g.dump();
  EXPECT_EQ(g.at("last_exit"), "signal 9") << g.dump();
  // the supervisor's own measure of the silence it acted on ("no heartbeat for 2.0 s ..."): it
  // must act before peers may drop the participant (lease 3 s minus one 0.5 s announcement)
  const std::string why = g.at("last_stall").get<std::string>();
  const std::string prefix = "no heartbeat for ";
  ASSERT_EQ(why.rfind(prefix, 0), 0u) << g.dump();
  const double silent_s = std::stod(why.substr(prefix.size()));
  EXPECT_GE(silent_s, 2.0) << why;
  EXPECT_LT(silent_s, 2.5) << why;
  EXPECT_LT(killed_ms, 6000) << "status showed the restart only after " << killed_ms << " ms";
  std::printf("stopped past the lease: killed after %.1f s of silence, restart seen in status after %lld ms\n",
              silent_s, static_cast<long long>(killed_ms));
  // the restarted gate is a new participant, discovered whole by its peers (`say` refuses while
  // a gate on its path is still starting, so wait for its first heartbeat)
  ASSERT_TRUE(WaitRunning("grounding_gate")) << Service("grounding_gate").dump();
  ExpectAsked(testing::Run(SayArgs("after"), env_, 30s));
}

TEST_F(StallTest, ServiceStoppedPastTheLeaseWithoutSupervisorExitsToRejoin) {
  testing::Background ledger({testing::Bin("gc-ledger"), "--domain", std::to_string(kDomain), "--run-dir", dir_ + "/solo"});
  std::this_thread::sleep_for(1s);
  ASSERT_EQ(::kill(ledger.pid(), SIGSTOP), 0);
  std::this_thread::sleep_for(3500ms);
  ASSERT_EQ(::kill(ledger.pid(), SIGCONT), 0);
  EXPECT_EQ(ledger.Wait(3s), 75) << "a service stopped past its lease must exit to be restarted";
}

}  // namespace
}  // namespace groundcell
