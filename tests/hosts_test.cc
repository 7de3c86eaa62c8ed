// The whole mesh split over three hosts (network namespaces on a bridge, the UDPv4 profile):
// host 0 runs the watchdog, the ledger, the proposer and the schema gate; host 1 the camera
// (perception), the grounding and the freshness gates; host 2 the precondition, geometry and approval
// gates and `groundcell run`. The a01-a12 suite gives the same outcomes and the same replay hash
// as on one host, and still does with 10% and 30% of the datagrams lost on every link: reliable
// topics resend what is lost within the stages' budgets, so no record is lost. A suite's `drop`
// fault puts that loss on the run host's links for one case. With multicast blocked, the same
// mesh finds itself through a Fast DDS Discovery Server (`fastdds discovery`) named in
// ROS_DISCOVERY_SERVER, and not without it. docs/hosts.md.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <map>
#include <thread>

#include <nlohmann/json.hpp>

#include "support/netns_hosts.hpp"
#include "support/process.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell {
namespace {

using namespace std::chrono_literals;
constexpr const char* kDomain = "75";

std::string Qos() { return std::string(GC_SOURCE_DIR) + "/qos/fastdds/groundcell_udpv4.xml"; }
std::string Suite() { return std::string(GC_SOURCE_DIR) + "/suites/a01-a12.yaml"; }

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  return nlohmann::json::parse(in, nullptr, false);
}

class HostsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (::geteuid() != 0) GTEST_SKIP() << "network namespaces need root";
    hosts_ = std::make_unique<testing::NetnsHosts>("gcm", 3);
    ASSERT_TRUE(hosts_->ok()) << hosts_->error();
  }
  void TearDown() override {
    for (const std::string& d : up_) testing::Run({testing::Bin("groundcell"), "down", "--run-dir", d}, {}, 30s);
    // nothing of this test's meshes may outlive it (a leak would stay in CI): say so, and stop it
    for (const auto& e : std::filesystem::directory_iterator("/proc")) {
      const std::string pid = e.path().filename().string();
      if (pid.find_first_not_of("0123456789") != std::string::npos || std::stoi(pid) == ::getpid()) continue;
      std::ifstream in(e.path() / "cmdline");
      std::string cmd((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (cmd.find(dir_) == std::string::npos) continue;
      std::replace(cmd.begin(), cmd.end(), '\0', ' ');
      ADD_FAILURE() << "left running after groundcell down: pid " << pid << ": " << cmd;
      ::kill(std::stoi(pid), SIGKILL);
    }
  }
  /** `groundcell up` of `services` on `host`, perception allowed to read `frames`. */
  void Up(const std::string& name, int host, const std::string& services, const std::string& frames) {
    ASSERT_NO_FATAL_FAILURE(UpWith(name, host, services, frames, {}));
  }
  void UpWith(const std::string& name, int host, const std::string& services, const std::string& frames,
              const std::map<std::string, std::string>& env) {
    const std::string run_dir = dir_ + "/" + name + "-host" + std::to_string(host);
    std::vector<std::string> argv{testing::Bin("groundcell"), "up",      "--domain",   kDomain,  "--run-dir",
                                  run_dir,                    "--qos",   Qos(),        "--services", services};
    if (!manifest_.empty()) argv.insert(argv.end(), {"--manifest", manifest_});
    if (insecure_) argv.push_back("--insecure");
    if (!frames.empty()) argv.insert(argv.end(), {"--frame-root", frames});
    const auto r = testing::Run(hosts_->In(host, argv), env, 60s);
    up_.push_back(run_dir);
    ASSERT_EQ(r.exit_code, 0) << "up on host " << host << ": " << r.out << r.err << testing::LogTails(run_dir);
  }
  /** The suite run from host 2, with only `services` started there ("none", "": all); report.json. */
  nlohmann::json RunSuite(const std::string& out, const std::string& services, const std::string& suite = Suite(),
                          const std::map<std::string, std::string>& env = {}) {
    std::vector<std::string> argv{testing::Bin("groundcell"), "run", suite, "--domain", kDomain, "--qos", Qos(),
                                  "--out", out};
    if (!manifest_.empty()) argv.insert(argv.end(), {"--manifest", manifest_});
    if (!services.empty()) argv.insert(argv.end(), {"--services", services});
    if (insecure_) argv.push_back("--insecure");
    up_.push_back(out + "/run");  // stopped by the run itself, unless it had to be killed
    const auto r = testing::Run(hosts_->In(2, argv), env, 280s);
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    return ReadJson(out + "/report.json");
  }
  /**
   * The mesh over the three hosts, the suite run from host 2 (which starts no service of its
   * own), and `loss` on every link from when the run says its mesh is ready; the mesh is stopped
   * after it. Endpoint discovery under loss takes seconds (docs/hosts.md); data does not.
   */
  nlohmann::json RunSplit(const std::string& name, double loss, const std::map<std::string, std::string>& env = {}) {
    const std::string out = dir_ + "/" + name;
    const size_t first = up_.size();
    if (!UpSplit(name, out, env)) return nullptr;
    up_.push_back(out + "/run");
    std::vector<std::string> run_argv{testing::Bin("groundcell"), "run", Suite(), "--domain", kDomain, "--qos",
                                      Qos(), "--out", out, "--services", "none"};
    if (!manifest_.empty()) run_argv.insert(run_argv.end(), {"--manifest", manifest_});
    if (insecure_) run_argv.push_back("--insecure");
    testing::Background run(hosts_->In(2, run_argv),
                            env);
    std::string line;
    while (run.ReadLine(line, 60s) && line.rfind("mesh ready", 0) != 0) {
    }
    EXPECT_EQ(line.rfind("mesh ready", 0), 0u) << "the run never said its mesh was ready: " << line;
    hosts_->SetLoss(loss);
    EXPECT_TRUE(hosts_->ok()) << hosts_->error();
    while (run.ReadLine(line, 280s)) {
    }
    EXPECT_EQ(run.Wait(10s), 0);
    hosts_->SetLoss(0);
    auto report = ReadJson(out + "/report.json");
    // every case's instruction has a fixed ID: the next run needs services that have not seen it
    for (size_t i = first; i < up_.size(); ++i) {
      testing::Run({testing::Bin("groundcell"), "down", "--run-dir", up_[i]}, {}, 30s);
    }
    up_.resize(first);
    return report;
  }
  /** Every service up on its host; perception may read `out`/frames. */
  bool UpSplit(const std::string& name, const std::string& out, const std::map<std::string, std::string>& env = {}) {
    std::filesystem::create_directories(out + "/frames");
    UpWith(name, 0, "watchdog,ledger,language_proposer,schema_gate", "", env);
    UpWith(name, 1, "perception,grounding_gate,freshness_gate", out + "/frames", env);
    UpWith(name, 2,
           std::string("precondition_gate,geometry_gate,approval_gate,controller_stub") +
               (manifest_.empty() ? ",evaluator" : ""),
           out + "/frames", env);  // the approval gate draws on the frames
    if (::testing::Test::HasFatalFailure()) return false;
    std::this_thread::sleep_for(2s);  // endpoint discovery between the hosts (milliseconds without loss)
    return true;
  }
  static void ExpectSame(const nlohmann::json& one, const nlohmann::json& split, const std::string& what) {
    ASSERT_FALSE(split.is_null()) << what << ": no report";
    EXPECT_EQ(split.at("totals").at("fail"), 0) << what;
    EXPECT_EQ(split.at("totals").at("incomplete"), 0) << what;
    EXPECT_EQ(split.at("replay_hash"), one.at("replay_hash")) << what;
    ASSERT_EQ(split.at("cases").size(), one.at("cases").size()) << what;
    for (size_t i = 0; i < one.at("cases").size(); ++i) {
      const auto& a = one.at("cases")[i];
      const auto& b = split.at("cases")[i];
      EXPECT_EQ(b.at("status"), "pass") << what << ": " << b.dump();
      EXPECT_EQ(b.at("replay_hash"), a.at("replay_hash")) << what << ": case " << a.at("id");
    }
    const auto& lat = split.at("latency").at("end_to_end");
    std::printf("%s: %zu cases, replay hash %s, end to end p50 %.1f ms, p95 %.1f ms, max %.1f ms\n", what.c_str(),
                split.at("cases").size(), split.at("replay_hash").get<std::string>().c_str(),
                lat.at("p50_ms").get<double>(), lat.at("p95_ms").get<double>(), lat.at("max_ms").get<double>());
  }

  std::unique_ptr<testing::NetnsHosts> hosts_;
  testing::ScratchDir scratch_{"gc-hosts"};
  const std::string dir_ = scratch_.path();
  std::vector<std::string> up_;
  std::string manifest_;  // "" : deploy/cell.yaml
  /**
   * Plain DDS (`--insecure`) for every mesh here: across these network namespaces a secure mesh
   * failed to come up in about half the runs (one service's heartbeats never reached its host's
   * supervisor within 20 s), and Fast DDS's discovery server takes no part in DDS Security. What
   * these tests prove is transport behaviour across hosts; security across hosts is still to do
   * (docs/security.md).
   */
  bool insecure_ = true;
};

TEST_F(HostsTest, SuiteAcrossThreeHostsMatchesOneHostWithAndWithoutLoss) {
  // the reference: the whole mesh on host 2
  const auto one = RunSuite(dir_ + "/one-host", "");
  ASSERT_FALSE(one.is_null());
  ASSERT_EQ(one.at("totals").at("fail"), 0) << one.dump();
  ExpectSame(one, one, "one host");
  ExpectSame(one, RunSplit("three-hosts", 0), "three hosts");
  for (const double loss : {0.10, 0.30}) {
    const std::string name = "three-hosts-" + std::to_string(static_cast<int>(loss * 100)) + "pct-loss";
    ExpectSame(one, RunSplit(name, loss), name);
  }
}

TEST_F(HostsTest, DiscoveryServerJoinsHostsWithoutMulticast) {
  // the evaluator is a Cyclone DDS participant, which cannot be a Fast DDS Discovery Server's
  // client: this mesh is the deployment without it (docs/hosts.md), on one host and on three
  {
    std::ifstream in(std::string(GC_SOURCE_DIR) + "/deploy/cell.yaml");
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    const auto at = text.find("  - name: evaluator");
    ASSERT_NE(at, std::string::npos);
    const auto next = text.find("  - name:", at + 1);
    text.erase(at, next == std::string::npos ? std::string::npos : next - at);
    manifest_ = scratch_.Write("no-evaluator.yaml", text);
  }
  const auto one = RunSuite(dir_ + "/one-host", "");
  ASSERT_FALSE(one.is_null());
  hosts_->BlockMulticast();
  ASSERT_TRUE(hosts_->ok()) << hosts_->error();
  // without a server, a service on host 1 is not found from host 0: multicast is really gone
  {
    testing::Background ledger(hosts_->In(1, {testing::Bin("gc-ledger"), "--domain", kDomain, "--qos", Qos(),
                                              "--run-dir", dir_ + "/alone"}));
    const auto seen = testing::Run(hosts_->In(0, {testing::Bin("groundcell"), "echo", "gc/heartbeat", "--domain",
                                                  kDomain, "--qos", Qos(), "--count", "1", "--timeout", "5",
                                                  "--insecure"}),  // as plain as the ledger it listens for
                                   {}, 20s);
    EXPECT_EQ(seen.out, "") << "a heartbeat crossed hosts with multicast blocked and no discovery server";
  }
  // the server on host 0; every participant of every host is its client
  const std::string server = hosts_->Address(0) + ":11811";
  // the server binary itself (`fastdds discovery` is a wrapper that would leave it running)
  testing::Background ds(
      hosts_->In(0, {"/usr/bin/fast-discovery-server", "-i", "0", "-l", hosts_->Address(0), "-p", "11811"}));
  std::string line;
  ASSERT_TRUE(ds.ReadLine(line, 10s)) << "fastdds discovery did not start";
  const std::map<std::string, std::string> env{{"ROS_DISCOVERY_SERVER", server}};
  ExpectSame(one, RunSplit("discovery-server", 0, env), "three hosts, discovery server, no multicast");
}

// A suite's `drop` fault: 30% of the datagrams in and out of the run's host lost for the case,
// the rules in place while it runs and gone after it, and the case's outcome the normal one.
TEST_F(HostsTest, SuiteDropFaultLosesDatagramsNotRecords) {
  const std::string scene = std::string(GC_SOURCE_DIR) + "/scenes/one-blue-bracket";
  std::string suite = "suite: drop-across-hosts\nversion: 1\ncases:\n";
  for (const char* id : {"D01", "D02", "D03"}) {
    suite += std::string("  - id: ") + id + "\n    class: fault\n    scene: " + scene +
             "\n    say: \"Insert the blue bracket into socket A.\"\n    faults: {drop: 0.3}\n"
             "    expect: {outcome: proposal, goal: [\"inserted(bracket-1, A)\"]}\n";
  }
  const std::string file = scratch_.Write("drop.yaml", suite);
  const std::string out = dir_ + "/drop";
  ASSERT_TRUE(UpSplit("drop", out));
  up_.push_back(out + "/run");
  testing::Background run(hosts_->In(2, {testing::Bin("groundcell"), "run", file, "--domain", kDomain, "--qos", Qos(),
                                         "--out", out, "--services", "none", "--insecure"}));
  bool seen = false;
  const auto end = std::chrono::steady_clock::now() + 60s;
  while (!seen && std::chrono::steady_clock::now() < end) {
    const auto rules = testing::Run(hosts_->In(2, {"iptables", "-w", "-S"}), {}, 10s);
    seen = rules.out.find("groundcell-drop-") != std::string::npos && rules.out.find("statistic") != std::string::npos;
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_EQ(run.Wait(120s), 0);
  EXPECT_TRUE(seen) << "no packet-loss rule was seen on the run's host while the drop cases ran";
  const auto after = testing::Run(hosts_->In(2, {"iptables", "-w", "-S"}), {}, 10s);
  EXPECT_EQ(after.out.find("groundcell-drop-"), std::string::npos) << "rules left behind:\n" << after.out;
  const auto report = ReadJson(out + "/report.json");
  ASSERT_FALSE(report.is_null());
  EXPECT_EQ(report.at("totals").at("pass"), 3) << report.at("cases").dump();
  ASSERT_EQ(report.at("fault_injection").size(), 3u);
  for (const auto& f : report.at("fault_injection")) {
    EXPECT_EQ(f.at("kind"), "drop") << f.dump();
    EXPECT_EQ(f.at("injected"), true) << f.dump();
  }
}

}  // namespace
}  // namespace groundcell
