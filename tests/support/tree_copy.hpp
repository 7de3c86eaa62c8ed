// A cross-process test that runs the product against a copy of the tree's inputs (cells,
// assets, skills, QoS, the manifest, the lexicon, one scene and the recording suite) through
// GROUNDCELL_HOME, so that it can change them: the receipt's restore test and the replay.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell::testing {

class TreeCopyTest : public ::testing::Test {
 protected:
  TreeCopyTest(std::string domain, const std::string& scratch_prefix) : scratch_(scratch_prefix), domain_(std::move(domain)) {
    namespace fs = std::filesystem;
    for (const char* d : {"cells", "assets", "skills", "qos", "deploy", "scenes/one-blue-bracket"}) {
      fs::create_directories(home_ + "/" + d);
      fs::copy(std::string(GC_SOURCE_DIR) + "/" + d, home_ + "/" + d, fs::copy_options::recursive);
    }
    fs::create_directories(home_ + "/services/lexicon");
    fs::copy_file(std::string(GC_SOURCE_DIR) + "/services/lexicon/en_tabletop.yaml", home_ + "/services/lexicon/en_tabletop.yaml");
    fs::create_directories(home_ + "/tests/data");
    fs::copy_file(std::string(GC_SOURCE_DIR) + "/tests/data/recording_suite.yaml", home_ + "/tests/data/recording_suite.yaml");
  }
  /** `groundcell ARGS...` with the copy as its source root, on this test's domain. */
  CommandResult Cli(std::vector<std::string> args) {
    args.insert(args.begin(), groundcell::testing::Bin("groundcell"));
    return groundcell::testing::Run(args, {{"GROUNDCELL_HOME", home_}, {"GROUNDCELL_DOMAIN", domain_}, {"GROUNDCELL_RUN_DIR", dir_ + "/run"}},
               std::chrono::seconds(240));
  }
  /** Replaces the first `from` in `file` by `to` (a test failure when it is not there). */
  void Replace(const std::string& file, const std::string& from, const std::string& to) {
    std::string text = Slurp(file);
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from << " in " << file;
    text.replace(at, from.size(), to);
    std::ofstream(file) << text;
  }
  static std::string Slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  ScratchDir scratch_;
  const std::string dir_ = scratch_.path();
  const std::string home_ = dir_ + "/home";
  const std::string out_ = dir_ + "/out";
  std::string domain_;
};

}  // namespace groundcell::testing
