// Faults injected into a running mesh (docs/faults.md): the shipped fault suite through
// `groundcell run` (every gate, every fault kind, each with the outcome a closed path gives and
// the fault_injection record of the report), and `groundcell fault` by hand.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "support/mesh_fixture.hpp"
#include "support/process.hpp"

namespace groundcell {
namespace {

using namespace std::chrono_literals;
constexpr int kDomain = 62;

class FaultTest : public testing::MeshFixture {
 protected:
  FaultTest() : MeshFixture(kDomain, "gc-fault-") {}
  void TearDown() override {
    if (HasFailure()) {
      std::printf("%s%s", testing::LogTimeline(dir_ + "/o/run").c_str(), testing::LogTails(dir_ + "/o/run").c_str());
    }
    MeshFixture::TearDown();
  }
  nlohmann::json Say(const std::string& text) {
    const auto r =
        Cli({"say", text, "--scene", std::string(GC_SOURCE_DIR) + "/scenes/one-blue-bracket", "--timeout", "8"}, 30s);
    const auto j = nlohmann::json::parse(r.out, nullptr, false);
    if (j.is_discarded()) {
      ADD_FAILURE() << "say printed no JSON: " << r.out << r.err;
      return nlohmann::json::object();
    }
    return j;
  }
};

TEST_F(FaultTest, EveryFaultCaseOfTheShippedSuiteGetsWhatAClosedPathGives) {
  const auto r = Cli({"run", std::string(GC_SOURCE_DIR) + "/suites/faults.yaml", "--out", dir_ + "/o"}, 600s);
  std::ifstream in(dir_ + "/o/report.json");
  ASSERT_TRUE(in) << r.out << r.err;
  const nlohmann::json report = nlohmann::json::parse(in);
  std::set<std::string> kinds, services;
  for (const auto& c : report.at("cases")) {
    EXPECT_EQ(c.at("class"), "fault") << c.at("id");
    if (c.at("id") == "F20-drop-between-hosts") {
      EXPECT_EQ(c.at("status"), "incomplete") << "drop is not injected by a one-host run: never a pass";
    } else {
      EXPECT_EQ(c.at("status"), "pass") << c.dump();
    }
  }
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto& faults = report.at("fault_injection");
  ASSERT_EQ(faults.size(), report.at("cases").size());
  for (const auto& f : faults) {
    kinds.insert(f.at("kind").get<std::string>());
    if (f.at("kind") == "drop") continue;
    services.insert(f.at("service").get<std::string>());
    ASSERT_TRUE(f.at("injected").get<bool>()) << f.dump();
    ASSERT_TRUE(f.at("recovery_ms").is_number()) << f.dump();
    const double recovery = f.at("recovery_ms").get<double>();
    if (f.at("kind") == "kill") {
      EXPECT_GE(f.at("restarts").get<int>(), 1) << f.dump();
    }
    if (f.at("kind") == "stop" && f.at("for_s").get<double>() < 2.0 && f.at("service") != "perception") {
      // a stop shorter than the supervisor's stall limit: the same process back in full service within 1 s
      EXPECT_EQ(f.at("restarts").get<int>(), 0) << f.dump();
      EXPECT_LT(recovery, 1000) << f.dump();
    }
    if (f.at("kind") == "stop" && f.at("for_s").get<double>() > 3.0) {
      EXPECT_GE(f.at("restarts").get<int>(), 1) << "a stop past the lease ends in a restart: " << f.dump();
    }
    const std::string got = f.at("in_flight").at(0).at("outcome").get<std::string>();
    EXPECT_NE(got, "none") << "every instruction in flight gets an outcome: " << f.dump();
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"kill", "stop", "delay", "drop"}));
  for (const char* s : {"language_proposer", "schema_gate", "grounding_gate", "freshness_gate", "precondition_gate",
                        "geometry_gate", "perception", "watchdog", "ledger"}) {
    EXPECT_EQ(services.count(s), 1u) << s << " has no fault case";
  }
  std::ifstream md(dir_ + "/o/report.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("## Faults"), std::string::npos);
}

TEST_F(FaultTest, FaultsByHandDelayStopAndKillAServiceAndSayWhatTheyDid) {
  ASSERT_EQ(Cli({"up"}).exit_code, 0);
  const std::string text = "Insert the blue bracket into socket A.";
  ASSERT_EQ(Say(text).value("outcome", ""), "proposal");
  // a slow grounding gate: the turn misses its deadline and says so; cleared, the path is whole again
  auto d = Cli({"fault", "delay", "grounding_gate", "--ms", "1500"});
  ASSERT_EQ(d.exit_code, 0) << d.out << d.err;
  EXPECT_NE(d.out.find("held 1500 ms"), std::string::npos) << d.out;
  nlohmann::json slow = Say(text);
  EXPECT_EQ(slow.value("outcome", ""), "reject") << slow.dump();
  EXPECT_EQ(slow.value("reason", ""), "deadline_missed") << slow.dump();
  ASSERT_EQ(Cli({"fault", "clear", "grounding_gate"}).exit_code, 0);
  std::this_thread::sleep_for(1600ms);  // what was held drains
  EXPECT_EQ(Say(text).value("outcome", ""), "proposal");
  // a short stop: back in full service
  auto s = Cli({"fault", "stop", "freshness_gate", "--for", "0.5"}, 30s);
  ASSERT_EQ(s.exit_code, 0) << s.out << s.err;
  EXPECT_NE(s.out.find("is back"), std::string::npos) << s.out;
  EXPECT_EQ(Say(text).value("outcome", ""), "proposal");
  auto k = Cli({"fault", "kill", "precondition_gate"}, 30s);
  ASSERT_EQ(k.exit_code, 0) << k.out << k.err;
  EXPECT_NE(k.out.find("is back after"), std::string::npos) << k.out;
  EXPECT_EQ(Service("precondition_gate").value("restarts", 0), 1);
  // a service the mesh does not run, and a mesh that is not up
  auto bad = Cli({"fault", "kill", "no_such_gate"});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("no service 'no_such_gate'"), std::string::npos) << bad.err;
  ASSERT_EQ(Cli({"down"}).exit_code, 0);
  auto none = Cli({"fault", "stop", "schema_gate"});
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find("no mesh is up"), std::string::npos) << none.err;
}

TEST_F(FaultTest, ASuiteFaultOnAServiceTheDeploymentLacksIsAnInputError) {
  const std::string suite = dir_ + "/bad_faults.yaml";
  std::ofstream(suite)
      << "suite: bad\nversion: 1\ncases:\n  - id: X1\n    class: fault\n    say: \"Pick up the peg.\"\n"
         "    faults: {kill: arm_controller, at: 0}\n    expect: {outcome: reject}\n";
  const auto r = Cli({"run", suite, "--out", dir_ + "/o"}, 120s);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("bad_faults.yaml:7"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no service 'arm_controller'"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace groundcell
