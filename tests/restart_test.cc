// Restarts across real processes (docs/architecture.md, "Restarts"): the language proposer and
// the grounding gate killed with kill -9 while a dialogue waits for its answer; the supervisor
// restarts them and the answer is read against the question asked before, with the same outcome
// and contract as a dialogue that saw no restart. Each restarted gate says how many inputs its
// earlier run answered, which it will not judge again.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "support/process.hpp"
#include "support/mesh_fixture.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
constexpr int kDomain = 59;

class RestartTest : public testing::MeshFixture {
 protected:
  RestartTest() : MeshFixture(kDomain, "gc-restart-") {}
  nlohmann::json Say(const std::string& text, const std::string& dialogue, bool answer) {
    std::vector<std::string> args{"say", text, "--dialogue", dialogue, "--timeout", "8"};
    if (answer) {
      args.push_back("--answer");
    } else {
      args.insert(args.end(), {"--scene", std::string(GC_SOURCE_DIR) + "/scenes/two-blue-brackets"});
    }
    const auto r = Cli(args, 30s);
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    const auto j = nlohmann::json::parse(r.out, nullptr, false);
    if (j.is_discarded()) {
      ADD_FAILURE() << "say printed no JSON: " << r.out << r.err;
      return nlohmann::json::object();
    }
    return j;
  }
  /** kill -9, then wait until the supervisor's restart is running with a current heartbeat. */
  void KillAndAwaitRestart(const std::string& name) {
    const nlohmann::json before = Service(name);
    ASSERT_FALSE(before.is_null());
    ASSERT_EQ(::kill(before.at("pid").get<int>(), SIGKILL), 0);
    const auto end = Clock::now() + 15s;
    while (Clock::now() < end) {
      const nlohmann::json s = Service(name);
      if (!s.is_null() && s.at("restarts").get<int>() >= 1 && s.at("state") == "running" &&
          s.at("pid") != before.at("pid") && s.at("heartbeat_age_s").is_number() && !s.at("heartbeat_stale").get<bool>()) {
        return;
      }
      std::this_thread::sleep_for(100ms);
    }
    FAIL() << name << " was not restarted: " << Service(name).dump();
  }
  std::string Log(const std::string& service) {
    std::ifstream in(dir_ + "/run/logs/" + service + ".log");
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }

};

TEST_F(RestartTest, ADialogueSurvivesKillsOfTheProposerAndTheGroundingGateWhileItsQuestionIsOpen) {
  ASSERT_EQ(Cli({"up"}).exit_code, 0);
  const std::string instruction = "Pick up the blue bracket.";
  const std::string answer = "the one on the right, from the robot base viewpoint";
  // the dialogue with no restart, for comparison
  auto j = Say(instruction, "plain", false);
  ASSERT_EQ(j.value("reason", ""), "object_ambiguous") << j.dump();
  const auto plain = Say(answer, "plain", true);
  ASSERT_EQ(plain.value("outcome", ""), "proposal") << plain.dump();

  j = Say(instruction, "killed", false);
  ASSERT_EQ(j.value("reason", ""), "object_ambiguous") << j.dump();
  KillAndAwaitRestart("language_proposer");
  // The restarted proposer takes the question up from the grounding gate's transient-local
  // history once it has matched that writer (discovery: up to about 0.5 s under load). A kill of
  // the grounding gate before that leaves no service holding the question: that case ends
  // differently, and honestly (the next test). Once ran into under ctest -j2.
  std::this_thread::sleep_for(2s);
  KillAndAwaitRestart("grounding_gate");
  const auto resumed = Say(answer, "killed", true);
  EXPECT_EQ(resumed.value("outcome", ""), "proposal") << resumed.dump();
  ASSERT_TRUE(resumed.contains("record")) << resumed.dump();
  // the same skill chain, with the same bound objects and arguments, as the dialogue that saw no restart
  EXPECT_EQ(resumed.at("record").at("skills"), plain.at("record").at("skills"));
  EXPECT_EQ(resumed.at("record").at("precontact_pose"), plain.at("record").at("precontact_pose"));
  EXPECT_NE(Log("language_proposer").find("dialogue killed resumed from question"), std::string::npos);
  // the restarted grounding gate read its earlier run's journal of answers
  EXPECT_NE(Log("grounding_gate").find("inputs answered by an earlier run will not be judged again"),
            std::string::npos);
}

// The question lost with every service that held it: the grounding gate that asked it is killed
// (its writer's history goes with it), then the proposer that remembered it. No record on the bus
// still holds the question, so the dialogue cannot go on; the schema gate, which saw the question
// asked and no answer to it, says so with reject(gate_unavailable), never with the misleading
// "no question is open" (schema_invalid) that a restarted proposer alone would give.
TEST_F(RestartTest, AnAnswerWhoseQuestionWasLostWithEveryServiceThatHeldItEndsSayingSo) {
  ASSERT_EQ(Cli({"up"}).exit_code, 0);
  auto j = Say("Pick up the blue bracket.", "lost", false);
  ASSERT_EQ(j.value("reason", ""), "object_ambiguous") << j.dump();
  KillAndAwaitRestart("grounding_gate");
  KillAndAwaitRestart("language_proposer");
  const auto r = Cli({"say", "the one on the right, from the robot base viewpoint", "--dialogue", "lost", "--answer",
                      "--timeout", "8"},
                     30s);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.value("outcome", ""), "reject") << r.out;
  EXPECT_EQ(j.value("reason", ""), "gate_unavailable") << r.out;
  EXPECT_EQ(j.value("stage", ""), "schema") << r.out;
  const std::string detail = j.at("record").at("detail").get<std::string>();
  EXPECT_NE(detail.find("which is open, but the language proposer does not hold it"), std::string::npos) << detail;
}

}  // namespace
}  // namespace groundcell
