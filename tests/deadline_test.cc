// Wall-clock deadlines across real processes (docs/architecture.md, "Deadlines"): an instruction
// whose next gate is stopped ends in reject(gate_unavailable) from the watchdog within its
// deadline plus 100 ms, never in a late proposal; `say` refuses at once when a gate on its path
// is not up.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <set>

#include "groundcell/clock.hpp"
#include "groundcell/fastdds_bus.hpp"
#include "groundcell/signed_lineage.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/qos.hpp"
#include "mesh_state.hpp"

#include "support/mesh_bus.hpp"
#include "support/process.hpp"
#include "support/mesh_fixture.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
constexpr int kDomain = 58;

class DeadlineTest : public testing::MeshFixture {
 protected:
  DeadlineTest() : MeshFixture(kDomain, "gc-deadline-") {}
  /** Brings the mesh up, with grounding_gate never restarted when `keep_grounding_down`. */
  void Up(bool keep_grounding_down = false) {
    std::vector<std::string> args{"up"};
    if (keep_grounding_down) {
      std::ifstream in(std::string(GC_SOURCE_DIR) + "/deploy/cell.yaml");
      std::stringstream text;
      text << in.rdbuf();
      std::string m = text.str();
      const std::string from = "exec: gc-grounding_gate\n    restart: always";
      ASSERT_NE(m.find(from), std::string::npos);
      m.replace(m.find(from), from.size(), "exec: gc-grounding_gate\n    restart: never");
      std::ofstream(dir_ + "/manifest.yaml") << m;
      args.insert(args.end(), {"--manifest", dir_ + "/manifest.yaml"});
    }
    ASSERT_EQ(Cli(args).exit_code, 0);
  }
  /** Waits until process `pid` is stopped: SIGSTOP takes effect on its next schedule. */
  static bool WaitStopped(int pid) {
    for (int i = 0; i < 200 && !launcher::ProcessStopped(pid); ++i) std::this_thread::sleep_for(10ms);
    return launcher::ProcessStopped(pid);
  }
  std::vector<std::string> SayArgs(const std::string& dialogue) {
    return {testing::Bin("groundcell"), "say", "Insert that blue bracket into socket A.", "--scene",
            std::string(GC_SOURCE_DIR) + "/scenes/two-blue-brackets", "--dialogue", dialogue, "--timeout", "8"};
  }
  int Pid(const std::string& name) {
    const nlohmann::json st = nlohmann::json::parse(Cli({"status", "--json"}).out);
    for (const auto& s : st.at("services")) {
      if (s.at("name") == name) return s.at("pid").get<int>();
    }
    return 0;
  }

};

/**
 * A client of the mesh, matched before any fault (a new participant could not discover a stopped
 * one): instructions out, verdicts in, each with when it arrived.
 */
class VerdictClient {
 public:
  VerdictClient()
      : said_by_(testing::DefaultPki(), "cli"),
        bus_(testing::SecureBus(kDomain, "deadline-test")),
        instructions_(bus_.Advertise(topics::kInstruction)),
        sub_(bus_.Subscribe(topics::kVerdict, [this](const groundcell::GateVerdict& v, const SampleInfo&) {
          std::lock_guard<std::mutex> lock(mu_);
          verdicts_.emplace_back(v, Clock::now());
          cv_.notify_all();
        })) {
    whole_ = WaitWhole(15s);
  }
  /** Whether the whole mesh matched (WaitWhole) before the test's first record. */
  bool ready() const { return whole_; }
  /**
   * Waits until every reader of gc/instruction (proposer, schema, grounding and approval gates,
   * watchdog, ledger, evaluator) and every verdict writer (six gates, the controller stub and the
   * watchdog) has matched. Fewer is not enough: with the stopped proposer not yet matched, the
   * writer's history drains through the others and takes more than 100. A reader that
   * matches after a record gets it only from the writer's history, possibly past its stage's
   * budget, and the writer counts as unacknowledged only what its matched readers lack.
   */
  bool WaitWhole(std::chrono::milliseconds timeout) {
    const auto until = Clock::now() + timeout;
    while (instructions_.MatchedReaders() < 7 || sub_->MatchedWriters() < 8) {
      if (Clock::now() > until) return false;
      std::this_thread::sleep_for(10ms);
    }
    return true;
  }
  /** Says `in` as if it had been sent `late` ago (its DDS source timestamp): it arrives late. */
  void SayLate(const groundcell::Instruction& in, std::chrono::milliseconds late) {
    EXPECT_TRUE(instructions_.WriteStamped(Signed(in), WallNowNs() - std::chrono::nanoseconds(late).count()));
  }
  /** Says `in` without expecting the transport to take it; whether it did. */
  bool TrySay(const groundcell::Instruction& in) { return instructions_.Write(Signed(in)); }
  /** Says `in`; when it was said. */
  Clock::time_point Say(const groundcell::Instruction& in) {
    const auto said = Clock::now();
    EXPECT_TRUE(instructions_.Write(Signed(in)));
    return said;
  }
  /** `in` signed by the command line's identity, which the cell lets speak (docs/security.md). */
  groundcell::Instruction Signed(groundcell::Instruction in) const {
    said_by_.SignAsPublisher(in);
    return in;
  }
  /** The first verdict of the turn rooted at `root`, and when it arrived. */
  std::optional<std::pair<groundcell::GateVerdict, Clock::time_point>> Await(uint64_t root,
                                                                            std::chrono::milliseconds timeout) {
    std::optional<std::pair<groundcell::GateVerdict, Clock::time_point>> got;
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait_for(lock, timeout, [&] {
      for (const auto& v : verdicts_) {
        if (v.first.prov().root_id() == root && !got) got = v;
      }
      return got.has_value();
    });
    return got;
  }
  /** How many distinct outcomes (verdict IDs) the turn rooted at `root` has had. */
  size_t Outcomes(uint64_t root) {
    std::lock_guard<std::mutex> lock(mu_);
    std::set<uint64_t> ids;
    for (const auto& [verdict, at] : verdicts_) {
      if (verdict.prov().root_id() == root) ids.insert(verdict.id());
    }
    return ids.size();
  }

 private:
  LineageAuthority said_by_;
  FastDdsBus bus_;
  Writer<groundcell::Instruction> instructions_;
  bool whole_ = false;
  std::mutex mu_;
  std::condition_variable cv_;
  std::vector<std::pair<groundcell::GateVerdict, Clock::time_point>> verdicts_;
  Subscription sub_;
};

TEST_F(DeadlineTest, AnInstructionWaitingOnAStoppedGateEndsInGateUnavailableWithinItsDeadline) {
  Up();
  VerdictClient client;
  ASSERT_TRUE(client.ready());

  const int pid = Pid("grounding_gate");
  ASSERT_GT(pid, 0);
  ASSERT_EQ(::kill(pid, SIGSTOP), 0);
  const groundcell::Instruction in =
      MakeInstruction("deadline-test", "stopped", "operator", "Insert that blue bracket into socket A.", 0.2);
  const auto said = client.Say(in);
  const auto got = client.Await(in.id(), 6s);
  ::kill(pid, SIGCONT);
  ASSERT_TRUE(got) << "no verdict for the instruction";
  const groundcell::GateVerdict& v = got->first;
  EXPECT_EQ(v.outcome(), OUTCOME_REJECT);
  EXPECT_EQ(v.reason(), REASON_GATE_UNAVAILABLE) << v.detail();
  EXPECT_EQ(v.stage(), STAGE_WATCHDOG);
  EXPECT_NE(v.detail().to_string().find("grounding_gate is "), std::string::npos) << v.detail();
  EXPECT_EQ(v.prov().turn_id(), in.id());
  // within the turn's deadline (2 s after it was said: the cell's end-to-end budget) plus 100 ms
  const auto after_ms = std::chrono::duration_cast<std::chrono::milliseconds>(got->second - said).count();
  EXPECT_LT(after_ms, 2100) << "closed " << after_ms << " ms after it was said";
  EXPECT_LE(WallNowNs(), v.prov().deadline_wall_ns() + 2'000'000'000) << "deadline not carried";
  std::printf("grounding_gate stopped: the instruction ended in gate_unavailable %lld ms after it was said\n",
              static_cast<long long>(after_ms));
  // nothing of this turn passes the stopped gate afterwards: the one verdict is its only outcome
  std::this_thread::sleep_for(1500ms);
  EXPECT_EQ(client.Outcomes(in.id()), 1U);
}

// A record that reaches the mesh later than its topic's lifespan (a saturated machine reads it
// late): the gates drop it, as a gate must never act on an expired record, but the watchdog reads
// every topic without the lifespan (qos.md, "Observers") and still closes the turn, once. Before,
// the watchdog dropped it too, and the turn had no outcome at all.
TEST_F(DeadlineTest, AnInstructionArrivingPastItsLifespanIsStillClosedByTheWatchdog) {
  Up();
  VerdictClient client;
  ASSERT_TRUE(client.ready());
  const groundcell::Instruction in =
      MakeInstruction("deadline-test", "late", "operator", "Insert that blue bracket into socket A.", 0.2);
  client.SayLate(in, 400ms);  // gc/instruction's lifespan is 250 ms
  const auto got = client.Await(in.id(), 6s);
  ASSERT_TRUE(got) << "an instruction that arrived past its lifespan got no outcome: its turn was lost";
  const groundcell::GateVerdict& v = got->first;
  EXPECT_EQ(v.outcome(), OUTCOME_REJECT);
  EXPECT_EQ(v.reason(), REASON_DEADLINE_MISSED) << v.detail();
  EXPECT_EQ(v.stage(), STAGE_WATCHDOG) << "a gate acted on an expired record: " << v.detail();
  EXPECT_NE(v.detail().to_string().find("language_proposer did not answer"), std::string::npos) << v.detail();
  std::this_thread::sleep_for(1000ms);
  EXPECT_EQ(client.Outcomes(in.id()), 1U) << "the turn ended more than once";
}

// Two faults at once: the gate an instruction waits on is stopped and the watchdog, which closes
// such turns, is killed just before the instruction. The supervisor restarts the watchdog, which
// rebuilds the turns in flight from the topics' transient-local history and still ends this one
// once, in reject(gate_unavailable). Here (1.5 to 1.7 s after the instruction in three runs) it
// closes it before the turn's deadline (2 s), but a restarted watchdog can act only once it has
// matched the mesh again, under DDS Security a handshake and an encrypted endpoint exchange with
// every participant, and its verdict reaches a reader only once their endpoints matched: in a
// loaded fresh-clone run it arrived 2261 ms after the instruction. The bounds are therefore the
// deadline plus 1 s for the closing and 5 s for the arrival, generous fault-detection bounds;
// DeadlineTest.AnInstructionWaitingOnAStoppedGateEndsInGateUnavailableWithinItsDeadline holds the
// single fault to the deadline.
TEST_F(DeadlineTest, AStoppedGateWithTheWatchdogKilledStillEndsTheTurnOnce) {
  Up();
  VerdictClient client;
  ASSERT_TRUE(client.ready());

  const int gate = Pid("grounding_gate");
  const int watchdog = Pid("watchdog");
  ASSERT_GT(gate, 0);
  ASSERT_GT(watchdog, 0);
  ASSERT_EQ(::kill(gate, SIGSTOP), 0);
  ASSERT_EQ(::kill(watchdog, SIGKILL), 0);
  const groundcell::Instruction in =
      MakeInstruction("deadline-test", "double-fault", "operator", "Insert that blue bracket into socket A.", 0.2);
  const auto said = client.Say(in);
  const auto got = client.Await(in.id(), 6s);
  ::kill(gate, SIGCONT);
  ASSERT_TRUE(got) << "no verdict for the instruction with its gate stopped and the watchdog killed";
  const groundcell::GateVerdict& v = got->first;
  EXPECT_EQ(v.outcome(), OUTCOME_REJECT);
  EXPECT_EQ(v.reason(), REASON_GATE_UNAVAILABLE) << v.detail();
  EXPECT_EQ(v.stage(), STAGE_WATCHDOG);
  const auto after_ms = std::chrono::duration_cast<std::chrono::milliseconds>(got->second - said).count();
  const int64_t closed_ms = (v.prov().published_wall_ns() - in.prov().published_wall_ns()) / 1'000'000;
  EXPECT_LT(closed_ms, 3000) << "closed " << closed_ms << " ms after it was said";
  EXPECT_LT(after_ms, 5000) << "arrived " << after_ms << " ms after it was said";
  EXPECT_NE(Pid("watchdog"), watchdog) << "the watchdog was not restarted";
  std::printf("grounding_gate stopped and watchdog killed: gate_unavailable published %lld ms and received %lld ms "
              "after the instruction\n",
              static_cast<long long>(closed_ms), static_cast<long long>(after_ms));
  std::this_thread::sleep_for(2500ms);  // past the supervisor's stall kill of the gate and its restart
  EXPECT_EQ(client.Outcomes(in.id()), 1U) << "the turn ended more than once";
}

TEST_F(DeadlineTest, StatusMarksASilentServiceStaleBeforeItIsRestarted) {
  Up();
  const int pid = Pid("grounding_gate");
  const auto stopped = Clock::now();
  ASSERT_EQ(::kill(pid, SIGSTOP), 0);
  bool stale = false;
  while (!stale && Clock::now() - stopped < 1900ms) {
    const nlohmann::json st = nlohmann::json::parse(Cli({"status", "--json"}).out);
    for (const auto& s : st.at("services")) {
      if (s.at("name") != "grounding_gate") {
        EXPECT_FALSE(s.at("heartbeat_stale").get<bool>()) << s.dump();
      } else if (s.at("pid") == pid && s.at("heartbeat_stale").get<bool>()) {
        stale = true;
      }
    }
    std::this_thread::sleep_for(100ms);
  }
  ::kill(pid, SIGCONT);
  EXPECT_TRUE(stale) << "a heartbeat silent for a second was not shown as stale";
}

TEST_F(DeadlineTest, SayRefusesAtOnceWhenAGateOnItsPathIsNotUp) {
  Up(/*keep_grounding_down=*/true);
  ASSERT_EQ(::kill(Pid("grounding_gate"), SIGKILL), 0);
  std::this_thread::sleep_for(500ms);  // the supervisor sees it end and does not restart it
  const auto start = Clock::now();
  const auto r = testing::Run(SayArgs("refused"), env_, 30s);
  const auto took_ms = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("groundcell say: grounding_gate is not up (failed, last signal 9); the path is closed"),
            std::string::npos)
      << r.err;
  EXPECT_LT(took_ms, 5000) << "say took " << took_ms << " ms to refuse";
}

// Admission at the entry, by the transport: while a reader of gc/instruction (the proposer)
// is stopped, the client's writer keeps every instruction it has not acknowledged, at most 100
// (qos/fastdds/groundcell.xml, the instruction profile), and refuses the next at once: the
// client reports reject(overloaded) at the entry (tools/cli/pipeline_client.cpp). With KEEP_LAST
// the writer dropped the oldest instead, and at 1000/s turns nobody had read were never closed.
// Nothing taken is dropped: each of the 100 ends with exactly one outcome.
TEST_F(DeadlineTest, TheEntryRefusesWhatItsReadersHaveNotTakenUpAndDropsNothingItTook) {
  Up();
  VerdictClient client;
  ASSERT_TRUE(client.ready());
  const int pid = Pid("language_proposer");
  ASSERT_GT(pid, 0);
  ASSERT_EQ(::kill(pid, SIGSTOP), 0);
  ASSERT_TRUE(WaitStopped(pid));
  std::vector<uint64_t> taken, refused;
  const auto start = Clock::now();
  for (int i = 0; i < 150; ++i) {
    const groundcell::Instruction in = MakeInstruction("deadline-test", "entry-" + std::to_string(i), "operator",
                                                       "Insert that blue bracket into socket A.", 0.2);
    (client.TrySay(in) ? taken : refused).push_back(in.id());
  }
  const auto wrote_ms = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start).count();
  ::kill(pid, SIGCONT);  // well before the supervisor's stall restart (2 s)
  EXPECT_EQ(taken.size(), 100U) << "the writer took " << taken.size() << " of 150 with a reader stopped";
  EXPECT_EQ(refused.size(), 50U);
  // refused at once (1 ms each), not after a wait in discovery or a timeout
  EXPECT_LT(wrote_ms, 1500) << "150 writes took " << wrote_ms << " ms";
  const auto until = Clock::now() + 15s;
  size_t without = 0;
  for (const uint64_t id : taken) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now());
    if (!client.Await(id, std::max(left, std::chrono::milliseconds(1)))) ++without;
  }
  EXPECT_EQ(without, 0U) << without << " instructions the transport took have no outcome";
  std::this_thread::sleep_for(500ms);
  for (const uint64_t id : taken) EXPECT_EQ(client.Outcomes(id), 1U) << id;
  for (const uint64_t id : refused) EXPECT_EQ(client.Outcomes(id), 0U) << "a refused instruction entered the mesh";
  // the entry opens again once the reader has taken up what it held
  const groundcell::Instruction after =
      MakeInstruction("deadline-test", "entry-after", "operator", "Insert that blue bracket into socket A.", 0.2);
  EXPECT_TRUE(client.TrySay(after));
  EXPECT_TRUE(client.Await(after.id(), 10s));
  std::printf("proposer stopped: %zu of 150 taken, %zu refused in %lld ms, every one taken ended once\n",
              taken.size(), refused.size(), static_cast<long long>(wrote_ms));
}

}  // namespace
}  // namespace groundcell
