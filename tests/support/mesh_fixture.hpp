// A cross-process test that brings a mesh up on its own DDS domain, in a scratch run directory:
// the `groundcell` command line, the status of one service, and on failure the tail of every
// service log (so that a failure on CI can be read), then `groundcell down`.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/process.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell::testing {

class MeshFixture : public ::testing::Test {
 protected:
  MeshFixture(int domain, const std::string& scratch_prefix)
      : scratch_(scratch_prefix),
        dir_(scratch_.path()),
        env_{{"GROUNDCELL_DOMAIN", std::to_string(domain)}, {"GROUNDCELL_RUN_DIR", dir_ + "/run"}} {}
  void TearDown() override {
    if (HasFailure()) std::printf("%s", LogTails(dir_ + "/run").c_str());
    Cli({"down"});
  }
  /** `groundcell ARGS...` against this test's mesh. */
  CommandResult Cli(std::vector<std::string> args, std::chrono::milliseconds timeout = std::chrono::seconds(240)) {
    args.insert(args.begin(), testing::Bin("groundcell"));
    return testing::Run(args, env_, timeout);
  }
  /** Service `name` as `status --json` shows it; null (and a test failure) when absent. */
  nlohmann::json Service(const std::string& name) {
    const auto r = Cli({"status", "--json"});
    const nlohmann::json status = nlohmann::json::parse(r.out, nullptr, false);
    if (status.is_discarded() || !status.contains("services")) {
      ADD_FAILURE() << "status: " << r.out << r.err;
      return {};
    }
    for (const auto& s : status.at("services")) {
      if (s.at("name") == name) return s;
    }
    ADD_FAILURE() << "no service " << name << " in " << r.out;
    return {};
  }

  /**
   * Waits (at most `timeout`) until service `name` runs with a heartbeat from its own process, as
   * `say` requires of every gate on its path; false when it does not.
   */
  bool WaitRunning(const std::string& name, std::chrono::milliseconds timeout = std::chrono::seconds(15)) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    do {
      const nlohmann::json s = Service(name);
      if (!s.is_null() && s.at("state") == "running") return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    } while (std::chrono::steady_clock::now() < until);
    return false;
  }

  ScratchDir scratch_;
  const std::string dir_;
  std::map<std::string, std::string> env_;
};

}  // namespace groundcell::testing
