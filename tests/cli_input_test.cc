// Bad input to the groundcell CLI and the service binaries: a clear message naming what is wrong
// and where, a non-zero exit, and nothing started or half-written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/process.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell {
namespace {

using namespace std::chrono_literals;

class CliInputTest : public ::testing::Test {
 protected:
  void SetUp() override { env_ = {{"GROUNDCELL_DOMAIN", "52"}, {"GROUNDCELL_RUN_DIR", dir_ + "/run"}}; }

  testing::CommandResult Cli(std::vector<std::string> args, std::map<std::string, std::string> env = {}) {
    args.insert(args.begin(), testing::Bin("groundcell"));
    for (const auto& [k, v] : env_) env.emplace(k, v);
    return testing::Run(args, env, 30s);
  }
  std::string Write(const std::string& name, const std::string& text) { return scratch_.Write(name, text); }
  static std::string Manifest(const std::string& service_extra) {
    return "manifest: t\nversion: 1\nheartbeat_period: 100 ms\nservices:\n  - name: watchdog\n    exec: gc-watchdog\n" +
           service_extra;
  }
  void ExpectNothingStarted() {
    EXPECT_FALSE(std::filesystem::exists(dir_ + "/run/mesh.json"));
    EXPECT_EQ(Cli({"status"}).exit_code, 1);
  }

  testing::ScratchDir scratch_{"gc-cli-test"};
  const std::string dir_ = scratch_.path();
  std::map<std::string, std::string> env_;
};

TEST_F(CliInputTest, NoOrUnknownSubcommand) {
  auto r = Cli({});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("subcommand"), std::string::npos) << r.err;
  r = Cli({"fly"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("fly"), std::string::npos) << r.err;
}

TEST_F(CliInputTest, MissingManifestFile) {
  const auto r = Cli({"up", "--manifest", dir_ + "/nope.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nope.yaml: cannot read file"), std::string::npos) << r.err;
  ExpectNothingStarted();
}

TEST_F(CliInputTest, ManifestUnknownKeyNamesFileLineAndKey) {
  const std::string m = Write("m.yaml", Manifest("    colour: blue\n"));
  const auto r = Cli({"up", "--manifest", m});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(m + ":7: 'services[0].colour': unknown key"), std::string::npos) << r.err;
  ExpectNothingStarted();
}

TEST_F(CliInputTest, ManifestStallRestartPastTheLeaseIsRefused) {
  // restarted after 3 s of silence, a stopped service would already be dropped by its peers
  const std::string m = Write("m.yaml", "manifest: t\nversion: 1\nheartbeat_period: 100 ms\nstall_restart: 3 s\n"
                                        "services:\n  - name: watchdog\n    exec: gc-watchdog\n");
  const auto r = Cli({"up", "--manifest", m});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(m + ": stall_restart (3 s) plus two heartbeat periods must be shorter than the participant lease"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("half-connected"), std::string::npos) << r.err;
  ExpectNothingStarted();
}

TEST_F(CliInputTest, ManifestNumberWithoutUnit) {
  const std::string m = Write("m.yaml", "manifest: t\nversion: 1\nheartbeat_period: 100\nservices:\n  - name: w\n    exec: gc-watchdog\n");
  const auto r = Cli({"up", "--manifest", m});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(m + ":3: 'heartbeat_period': missing unit"), std::string::npos) << r.err;
}

TEST_F(CliInputTest, ManifestWrongTypeAndSyntax) {
  std::string m = Write("t.yaml", Manifest("    max_restarts: lots\n"));
  auto r = Cli({"up", "--manifest", m});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'services[0].max_restarts': expected an integer, found 'lots'"), std::string::npos) << r.err;
  m = Write("s.yaml", "manifest: [unclosed\n");
  r = Cli({"up", "--manifest", m});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("YAML syntax error"), std::string::npos) << r.err;
}

TEST_F(CliInputTest, ManifestUnknownBinary) {
  const std::string m = Write("m.yaml", "manifest: t\nversion: 1\nheartbeat_period: 100 ms\nservices:\n  - name: x\n    exec: gc-no-such-service\n");
  const auto r = Cli({"up", "--manifest", m});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'gc-no-such-service' not found"), std::string::npos) << r.err;
  ExpectNothingStarted();
}

TEST_F(CliInputTest, MissingCellFileAndBadDomain) {
  auto r = Cli({"up", "--cell", dir_ + "/cell.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cell.yaml: no such cell file"), std::string::npos) << r.err;
  ExpectNothingStarted();
  r = Cli({"status", "--domain", "999"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--domain"), std::string::npos) << r.err;
  r = Cli({"status"}, {{"GROUNDCELL_DOMAIN", "abc"}});
  // env_ wins for keys given twice; use a fresh environment for this one
  r = testing::Run({testing::Bin("groundcell"), "status"}, {{"GROUNDCELL_DOMAIN", "abc"}}, 30s);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("GROUNDCELL_DOMAIN must be a DDS domain ID 0..232, not 'abc'"), std::string::npos) << r.err;
}

TEST_F(CliInputTest, BadCellFileNamesLineAndKey) {
  std::ifstream in(std::string(GC_SOURCE_DIR) + "/cells/default.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string cell = text.str();
  cell.replace(cell.find("approval_timeout: 30 s"), 22, "approval_timeout: 30");
  const std::string path = Write("bad_cell.yaml", cell);
  const auto r = Cli({"up", "--cell", path});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'approval_timeout': missing unit"), std::string::npos) << r.err;
  ExpectNothingStarted();
}

TEST_F(CliInputTest, ConsoleAndTokenRefuseWhatTheyCannotTrust) {
  std::ifstream in(std::string(GC_SOURCE_DIR) + "/cells/default.yaml");
  std::stringstream text;
  text << in.rdbuf();
  const std::string cell = Write("cell.yaml", text.str());
  // no token file yet: the console says how to make one, and serves nothing
  auto r = Cli({"console", "--cell", cell, "--port", "0", "--for", "5"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir_ + "/approver-tokens: no approver token file (make one with `groundcell token NAME`)"),
            std::string::npos) << r.err;
  // a token only for a listed approver
  r = Cli({"token", "intruder", "--cell", cell});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'intruder' is not one of the approvers of " + cell + " (shift_lead, suite_runner)"),
            std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/approver-tokens"));
  r = Cli({"token", "shift_lead", "--cell", cell});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.size(), 33u) << "32 hex digits and a newline: " << r.out;
  EXPECT_EQ(std::filesystem::status(dir_ + "/approver-tokens").permissions() & std::filesystem::perms::all,
            std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  // a token file others may write to, or with a line nobody can read, is refused naming it
  std::filesystem::permissions(dir_ + "/approver-tokens", std::filesystem::perms::group_write,
                               std::filesystem::perm_options::add);
  r = Cli({"console", "--cell", cell, "--port", "0", "--for", "5"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("may be written by others"), std::string::npos) << r.err;
  std::filesystem::permissions(dir_ + "/approver-tokens", std::filesystem::perms::owner_read | std::filesystem::perms::owner_write,
                               std::filesystem::perm_options::replace);
  std::ofstream(dir_ + "/approver-tokens", std::ios::app) << "suite_runner hunter2\n";
  r = Cli({"console", "--cell", cell, "--port", "0", "--for", "5"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("approver-tokens:3: expected `NAME sha256:"), std::string::npos) << r.err;
  // a port that is taken
  r = Cli({"console", "--cell", cell, "--port", "99999"});
  EXPECT_EQ(r.exit_code, 2);
}

// A --pki that is a file: `up` stops with exit 2 naming it, and writes nothing beside it.
TEST_F(CliInputTest, UpRefusesAPkiThatIsNotADirectory) {
  const std::string file = dir_ + "/not-a-dir";
  std::ofstream(file) << "x";
  const auto r = Cli({"up", "--pki", file});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--pki " + file), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Not a directory"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(file + ".lock"));
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/run/mesh.json")) << "nothing started";
}

TEST_F(CliInputTest, PkiNeverOverwritesACaAndNamesWhatItCannotFind) {
  const std::string pki = dir_ + "/pki";
  auto r = Cli({"pki", "list", "--dir", pki});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(pki + "/pki.json: cannot read"), std::string::npos) << r.err;
  r = Cli({"pki", "init", "--dir", pki});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("a CA and 17 identities"), std::string::npos) << r.out;
  r = Cli({"pki", "init", "--dir", pki});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("has a CA already"), std::string::npos) << r.err;
  r = Cli({"pki", "regen", "nobody", "--dir", pki});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no identity 'nobody' in this mesh"), std::string::npos) << r.err;
  r = Cli({"pki", "revoke", "--dir", pki});
  EXPECT_EQ(r.exit_code, 2);
  r = Cli({"pki", "forge", "--dir", pki});
  EXPECT_EQ(r.exit_code, 2);
}

TEST_F(CliInputTest, CellBudgetsTheQosProfilesDoNotCarryAreRefused) {
  std::ifstream in(std::string(GC_SOURCE_DIR) + "/cells/default.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string cell = text.str();
  cell.replace(cell.find("grounding: 750 ms"), 17, "grounding: 500 ms");
  const std::string path = Write("fast_cell.yaml", cell);
  const auto r = Cli({"up", "--cell", path});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(path + ": budgets do not match the QoS profiles of "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("gc/intent: writer profile 'pipeline.intent' has deadline 750 ms, the grounding budget is 500 ms"),
            std::string::npos)
      << r.err;
  ExpectNothingStarted();
}

TEST_F(CliInputTest, StatusAndDownWithoutMesh) {
  auto r = Cli({"status"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no mesh is up on domain 52"), std::string::npos) << r.err;
  r = Cli({"down"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no mesh is up on domain 52"), std::string::npos) << r.err;
}

TEST_F(CliInputTest, CorruptStateFile) {
  std::filesystem::create_directories(dir_ + "/run");
  Write("run/mesh.json", "{ not json");
  const auto r = Cli({"status"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("mesh.json: unreadable mesh state"), std::string::npos) << r.err;
}

TEST_F(CliInputTest, EchoUnknownTopicListsKnownOnes) {
  auto r = Cli({"echo", "gc/nope", "--timeout", "1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown topic 'gc/nope'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("gc/heartbeat"), std::string::npos) << r.err;
  r = Cli({"echo", "gc/heartbeat", "--count", "0"});
  EXPECT_EQ(r.exit_code, 2);
}

TEST_F(CliInputTest, EchoCountNotReachedFails) {
  const auto r = Cli({"echo", "gc/verdict", "--count", "1", "--timeout", "0.5"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("received 0 of 1 records on gc/verdict"), std::string::npos) << r.err;
}

TEST_F(CliInputTest, MalformedQosFile) {
  const std::string q = Write("q.xml", "<dds><profiles><data_writer profile_name=\"x\"><qos><bogus/></qos>"
                                       "</data_writer></profiles></dds>");
  auto r = Cli({"topics", "--qos", q});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(q + ":1: 'bogus': unsupported qos policy"), std::string::npos) << r.err;
  const std::string broken = Write("b.xml", "<dds><profiles>");
  r = Cli({"topics", "--qos", broken});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot load QoS profiles"), std::string::npos) << r.err;
}

TEST_F(CliInputTest, ServiceBinaryRejectsBadArguments) {
  const std::string wd = testing::Bin("gc-watchdog");
  auto r = testing::Run({wd, "--bogus"}, env_, 30s);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bogus"), std::string::npos) << r.err;
  r = testing::Run({wd, "--param", "novalue"}, env_, 30s);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--param expects key=value, got 'novalue'"), std::string::npos) << r.err;
  r = testing::Run({wd, "--heartbeat-ms", "5"}, env_, 30s);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("heartbeat-ms"), std::string::npos) << r.err;
  r = testing::Run({wd, "--qos", dir_ + "/missing.xml"}, env_, 30s);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.xml"), std::string::npos) << r.err;
}

TEST_F(CliInputTest, ServiceWithUnloadableProfilesExitsWithError) {
  const std::string q = Write("broken.xml", "<dds><profiles><participant profile_name=\"groundcell.participant\">");
  const auto r = testing::Run({testing::Bin("gc-watchdog"), "--qos", q, "--run-dir", dir_ + "/svc"}, env_, 30s);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("broken.xml:1: cannot load QoS profiles"), std::string::npos) << r.err;
}

TEST_F(CliInputTest, BadSuiteFaultsNameTheLineAndTheKeyAndNothingRuns) {
  auto suite = [&](const std::string& faults) {
    return Write("faults.yaml", "suite: f\nversion: 1\ncases:\n  - id: a\n    class: fault\n    say: \"Pick up the peg.\"\n"
                                "    faults: " + faults + "\n    expect: {outcome: reject}\n");
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{kill: grounding_gate, stop: schema_gate, for: 1}", "one fault per case"},
      {"{stop: schema_gate}", "for"},
      {"{kill: grounding_gate, for: 2}", "only a stop has a duration"},
      {"{delay_ms: 500}", "service"},
      {"{delay_ms: 0, service: schema_gate}", "1 to 60000"},
      {"{kill: grounding_gate, at: 0, on: gc/intent}", "not both"},
      {"{kill: grounding_gate, on: gc/heartbeat}", "expected a pipeline topic"},
      {"{kill: \"rm -rf\"}", "expected a service name"},
      {"{drop: 1.5}", "loss rate"},
      {"{drop: 0.2, at: 1}", "a drop lasts the whole case"},
      {"{at: 0.5}", "no fault to time"},
      {"{kil: grounding_gate}", "kil"},
  };
  for (const auto& [faults, message] : cases) {
    const auto r = Cli({"run", suite(faults), "--out", dir_ + "/o"});
    EXPECT_EQ(r.exit_code, 2) << faults << ": " << r.err;
    EXPECT_NE(r.err.find("faults.yaml:7"), std::string::npos) << faults << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << faults << ": " << r.err;
  }
  ExpectNothingStarted();
}

TEST_F(CliInputTest, UnknownServiceInServicesIsAnInputErrorAndNothingRuns) {
  for (const char* cmd : {"up", "run"}) {
    std::vector<std::string> argv{cmd};
    if (std::string(cmd) == "run") argv.push_back(std::string(GC_SOURCE_DIR) + "/suites/a01-a12.yaml");
    argv.insert(argv.end(), {"--services", "schema_gate,grounding_gat", "--out", dir_ + "/o"});
    if (std::string(cmd) == "up") argv.resize(argv.size() - 2);
    const auto r = Cli(argv);
    EXPECT_EQ(r.exit_code, 2) << cmd << ": " << r.err;
    EXPECT_NE(r.err.find("no service 'grounding_gat'"), std::string::npos) << cmd << ": " << r.err;
    EXPECT_NE(r.err.find("grounding_gate"), std::string::npos) << cmd << ": the manifest's services are listed: " << r.err;
  }
  const auto none = Cli({"up", "--services", "none"});
  EXPECT_EQ(none.exit_code, 2) << none.err;
  EXPECT_NE(none.err.find("nothing to start"), std::string::npos) << none.err;
  ExpectNothingStarted();
}

}  // namespace
}  // namespace groundcell
