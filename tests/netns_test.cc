// Two hosts on one machine: network namespaces joined by a veth pair (addresses from the
// 198.51.100.0/24 documentation range, traffic stays inside the two namespaces). With the
// multi-host profile (qos/fastdds/groundcell_udpv4.xml) a ledger on host B is seen by a watchdog
// on host A, and its death is reported across the link within 1 s.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "support/process.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

class NetnsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (::geteuid() != 0) GTEST_SKIP() << "network namespaces need root";
    const std::string id = std::to_string(::getpid() % 100000);
    a_ = "gc" + id + "a";
    b_ = "gc" + id + "b";
    const std::vector<std::vector<std::string>> steps = {
        {"netns", "add", a_},
        {"netns", "add", b_},
        {"link", "add", a_, "type", "veth", "peer", "name", b_},
        {"link", "set", a_, "netns", a_},
        {"link", "set", b_, "netns", b_},
        {"-n", a_, "addr", "add", "198.51.100.1/24", "dev", a_},
        {"-n", b_, "addr", "add", "198.51.100.2/24", "dev", b_},
        {"-n", a_, "link", "set", a_, "up"},
        {"-n", b_, "link", "set", b_, "up"},
        {"-n", a_, "link", "set", "lo", "up"},
        {"-n", b_, "link", "set", "lo", "up"},
        {"-n", a_, "route", "add", "224.0.0.0/4", "dev", a_},
        {"-n", b_, "route", "add", "224.0.0.0/4", "dev", b_},
    };
    for (const auto& s : steps) {
      std::vector<std::string> argv{Ip()};
      argv.insert(argv.end(), s.begin(), s.end());
      const auto r = testing::Run(argv, {}, 10s);
      ASSERT_EQ(r.exit_code, 0) << "ip " << ::testing::PrintToString(s) << ": " << r.err;
    }
  }
  void TearDown() override {
    if (a_.empty()) return;
    testing::Run({Ip(), "netns", "del", a_}, {}, 10s);
    testing::Run({Ip(), "netns", "del", b_}, {}, 10s);
  }
  static std::string Ip() { return std::filesystem::exists("/usr/sbin/ip") ? "/usr/sbin/ip" : "/sbin/ip"; }
  std::vector<std::string> In(const std::string& ns, std::vector<std::string> argv) {
    argv.insert(argv.begin(), {Ip(), "netns", "exec", ns});
    return argv;
  }
  std::vector<std::string> Service(const std::string& name) {
    return {testing::Bin("gc-" + name), "--domain", "71", "--qos", Qos(), "--run-dir", dir_ + "/" + name};
  }
  static std::string Qos() { return std::string(GC_SOURCE_DIR) + "/qos/fastdds/groundcell_udpv4.xml"; }

  std::string a_, b_;
  testing::ScratchDir scratch_{"gc-netns"};
  const std::string dir_ = scratch_.path();
};

TEST_F(NetnsTest, WatchdogOnHostASeesLedgerOnHostBDie) {
  testing::Background watchdog(In(a_, Service("watchdog")));
  testing::Background ledger(In(b_, Service("ledger")));
  testing::Background states(In(a_, {testing::Bin("groundcell"), "echo", "gc/service_state", "--domain", "71",
                                     "--qos", Qos(), "--timeout", "30", "--insecure"}));  // the services here run plain
  bool alive = false;
  std::string line;
  const auto end = Clock::now() + 20s;
  while (!alive && Clock::now() < end && states.ReadLine(line, 10s)) {
    const auto j = nlohmann::json::parse(line);
    alive = j.at("service") == "ledger" && j.at("health") == "alive" && j.at("pid") == ledger.pid();
  }
  ASSERT_TRUE(alive) << "the watchdog on host A never saw the ledger on host B";
  const auto killed = Clock::now();
  ASSERT_EQ(::kill(ledger.pid(), SIGKILL), 0);
  bool lost = false;
  while (!lost && states.ReadLine(line, 3s)) {
    const auto j = nlohmann::json::parse(line);
    lost = j.at("service") == "ledger" && j.at("health") == "lost";
  }
  ASSERT_TRUE(lost) << "the ledger's death on host B was not reported on host A";
  EXPECT_LT(std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - killed).count(), 1000);
}

}  // namespace
}  // namespace groundcell
