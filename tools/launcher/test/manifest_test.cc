#include "manifest.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "groundcell/error.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell::launcher {
namespace {

TEST(Manifest, DeployCellYaml) {
  const std::string file = std::string(GC_SOURCE_DIR) + "/deploy/cell.yaml";
  const Manifest m = LoadManifest(file);
  EXPECT_EQ(m.file, file);
  EXPECT_EQ(m.name, "default-cell");
  EXPECT_EQ(m.version, 1);
  EXPECT_EQ(m.heartbeat_ms, 100);
  EXPECT_DOUBLE_EQ(m.stall_restart_s, 2.0);
  ASSERT_EQ(m.services.size(), 12u);
  EXPECT_EQ(m.services[11].name, "evaluator");
  EXPECT_EQ(m.services[10].name, "controller_stub");
  EXPECT_EQ(m.services[9].name, "approval_gate");
  EXPECT_EQ(m.services[0].name, "watchdog");
  EXPECT_EQ(m.services[0].exec, "gc-watchdog");
  EXPECT_EQ(m.services[1].name, "ledger");
  EXPECT_EQ(m.services[1].exec, "gc-ledger");
  EXPECT_EQ(m.services[2].name, "language_proposer");
  EXPECT_EQ(m.services[2].exec, "gc-language_proposer");
  EXPECT_EQ(m.services[3].name, "schema_gate");
  EXPECT_EQ(m.services[3].exec, "gc-schema_gate");
  EXPECT_EQ(m.services[4].name, "perception");
  EXPECT_EQ(m.services[5].name, "grounding_gate");
  EXPECT_EQ(m.services[6].name, "freshness_gate");
  EXPECT_EQ(m.services[6].exec, "gc-freshness_gate");
  EXPECT_EQ(m.services[7].name, "precondition_gate");
  EXPECT_EQ(m.services[8].name, "geometry_gate");
  for (const ServiceSpec& s : m.services) {
    SCOPED_TRACE(s.name);
    EXPECT_EQ(s.restart, RestartPolicy::kAlways);
    EXPECT_EQ(s.max_restarts, 20);
    EXPECT_DOUBLE_EQ(s.restart_backoff_s, 0.2);
    EXPECT_DOUBLE_EQ(s.stop_timeout_s, 5.0);
    EXPECT_TRUE(s.args.empty());
    EXPECT_EQ(s.nice, s.name == "watchdog" ? -5 : 0);  // the safety net first under overload
  }
}

TEST(Manifest, RestartPolicyNames) {
  EXPECT_STREQ(ToString(RestartPolicy::kAlways), "always");
  EXPECT_STREQ(ToString(RestartPolicy::kOnFailure), "on-failure");
  EXPECT_STREQ(ToString(RestartPolicy::kNever), "never");
}

class ManifestFileTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& text) { return scratch_.Write("m" + std::to_string(n_++) + ".yaml", text); }

  /** Loads `text`, which must fail; returns the ConfigError. */
  ConfigError Bad(const std::string& text) {
    const std::string path = Write(text);
    try {
      LoadManifest(path);
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.file(), path);
      return e;
    }
    ADD_FAILURE() << "expected a ConfigError for:\n" << text;
    return ConfigError("", 0, "", "none thrown");
  }

  static std::string Head() {
    return "manifest: test\n"         // 1
           "version: 1\n"             // 2
           "heartbeat_period: 50 ms\n"  // 3
           "services:\n";             // 4
  }

  testing::ScratchDir scratch_{"gc_manifest_test_"};
  const std::string dir_ = scratch_.path();
  int n_ = 0;
};

TEST_F(ManifestFileTest, DefaultsAndArgs) {
  const Manifest m = LoadManifest(Write(Head() +
                                        "  - name: gate_1\n"
                                        "    exec: /bin/true\n"
                                        "    args: [--param, mode=fast]\n"));
  EXPECT_EQ(m.heartbeat_ms, 50);
  ASSERT_EQ(m.services.size(), 1u);
  const ServiceSpec& s = m.services[0];
  EXPECT_EQ(s.restart, RestartPolicy::kOnFailure);
  EXPECT_EQ(s.max_restarts, 5);
  EXPECT_DOUBLE_EQ(s.restart_backoff_s, 0.2);
  EXPECT_DOUBLE_EQ(s.stop_timeout_s, 5.0);
  EXPECT_EQ(s.args, (std::vector<std::string>{"--param", "mode=fast"}));
}

TEST_F(ManifestFileTest, UnknownKeyInAService) {
  const ConfigError e = Bad(Head() +
                            "  - name: a\n"      // 5
                            "    exec: x\n"      // 6
                            "  - name: b\n"      // 7
                            "    exec: y\n"      // 8
                            "    colour: red\n"  // 9
  );
  EXPECT_EQ(e.line(), 9);
  EXPECT_EQ(e.key(), "services[1].colour");
  EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos) << e.what();
}

TEST_F(ManifestFileTest, UnknownTopLevelKey) {
  const ConfigError e = Bad(Head() +
                            "  - name: a\n"
                            "    exec: x\n"
                            "colour: red\n");  // 7
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.key(), "colour");
}

TEST_F(ManifestFileTest, DuplicateServiceName) {
  const ConfigError e = Bad(Head() +
                            "  - name: a\n"  // 5
                            "    exec: x\n"  // 6
                            "  - name: a\n"  // 7
                            "    exec: y\n"  // 8
  );
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.key(), "services[1].name");
  EXPECT_NE(std::string(e.what()).find("listed twice"), std::string::npos) << e.what();
}

TEST_F(ManifestFileTest, BadRestartPolicy) {
  const ConfigError e = Bad(Head() +
                            "  - name: a\n"          // 5
                            "    exec: x\n"          // 6
                            "    restart: sometimes\n"  // 7
  );
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.key(), "services[0].restart");
  EXPECT_NE(std::string(e.what()).find("'sometimes'"), std::string::npos) << e.what();
}

TEST_F(ManifestFileTest, HeartbeatPeriodWithoutUnit) {
  const ConfigError e = Bad("manifest: test\n"
                            "version: 1\n"
                            "heartbeat_period: 100\n"  // 3
                            "services:\n"
                            "  - name: a\n"
                            "    exec: x\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "heartbeat_period");
  EXPECT_NE(std::string(e.what()).find("missing unit"), std::string::npos) << e.what();
}

TEST_F(ManifestFileTest, StallRestartShorterThanThreeHeartbeats) {
  const ConfigError e = Bad("manifest: test\n"
                            "version: 1\n"
                            "heartbeat_period: 100 ms\n"
                            "stall_restart: 200 ms\n"
                            "services:\n"
                            "  - name: a\n"
                            "    exec: x\n");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "stall_restart");
  EXPECT_NE(std::string(e.what()).find("three heartbeat periods"), std::string::npos) << e.what();
}

TEST_F(ManifestFileTest, HeartbeatPeriodOutOfRange) {
  const ConfigError e = Bad("manifest: test\n"
                            "version: 1\n"
                            "heartbeat_period: 5 ms\n"
                            "services:\n"
                            "  - name: a\n"
                            "    exec: x\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "heartbeat_period");
}

TEST_F(ManifestFileTest, NoServices) {
  const ConfigError e = Bad("manifest: test\n"
                            "version: 1\n"
                            "heartbeat_period: 100 ms\n"
                            "services: []\n");  // 4
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "services");
  EXPECT_NE(std::string(e.what()).find("at least one service"), std::string::npos) << e.what();

  const ConfigError e2 = Bad("manifest: test\n"
                             "version: 1\n"
                             "heartbeat_period: 100 ms\n");
  EXPECT_EQ(e2.key(), "services");
  EXPECT_NE(std::string(e2.what()).find("required key is missing"), std::string::npos) << e2.what();
}

TEST_F(ManifestFileTest, BadServiceName) {
  const ConfigError e = Bad(Head() +
                            "  - name: Watch Dog\n"  // 5
                            "    exec: x\n");
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.key(), "services[0].name");
  EXPECT_NE(std::string(e.what()).find("a-z, 0-9 and _"), std::string::npos) << e.what();
  EXPECT_EQ(Bad(Head() + "  - name: " + std::string(33, 'a') + "\n    exec: x\n").key(), "services[0].name");
}

TEST_F(ManifestFileTest, UnknownVersion) {
  const ConfigError e = Bad("manifest: test\n"
                            "version: 2\n"  // 2
                            "heartbeat_period: 100 ms\n"
                            "services:\n"
                            "  - name: a\n"
                            "    exec: x\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "version");
  EXPECT_NE(std::string(e.what()).find("version 1"), std::string::npos) << e.what();
}

TEST_F(ManifestFileTest, OtherBadValues) {
  EXPECT_EQ(Bad(Head() + "  - name: a\n    exec: x\n    max_restarts: -1\n").key(), "services[0].max_restarts");
  EXPECT_EQ(Bad(Head() + "  - name: a\n    exec: x\n    nice: -21\n").key(), "services[0].nice");
  EXPECT_EQ(Bad(Head() + "  - name: a\n    exec: x\n    restart_backoff: 0.2\n").key(),
            "services[0].restart_backoff");
  EXPECT_EQ(Bad(Head() + "  - name: a\n    exec: x\n    stop_timeout: 0 s\n").key(), "services[0].stop_timeout");
  EXPECT_EQ(Bad(Head() + "  - name: a\n    exec: \"\"\n").key(), "services[0].exec");
  EXPECT_EQ(Bad(Head() + "  - name: a\n").key(), "services[0].exec");
}

TEST_F(ManifestFileTest, MissingFile) {
  EXPECT_THROW(LoadManifest(dir_ + "/absent.yaml"), Error);
}

}  // namespace
}  // namespace groundcell::launcher
