// `groundcell replay` (issue "The evidence bundle", item 2): a run's recording played into a fresh
// mesh gives every dialogue's recorded replay hash again; after a recorded frame's robot state
// changes, and after one lexicon entry changes, the replay names, for the dialogues they changed,
// the first record that differs and why (a changed input: the scene; a changed version: the
// lexicon); a recording that is no recording is an error naming it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <nlohmann/json.hpp>

#include "support/tree_copy.hpp"

namespace groundcell {
namespace {

class ReplayTest : public testing::TreeCopyTest {
 protected:
  ReplayTest() : TreeCopyTest("87", "gc_replay_test_") {}
};

TEST_F(ReplayTest, ARecordingReplaysToItsHashesAndAChangedVersionIsNamed) {
  const auto run = Cli({"run", home_ + "/tests/data/recording_suite.yaml", "--insecure", "--out", out_});
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  const std::string file = out_ + "/run/ledger.mcap";
  const nlohmann::json report = nlohmann::json::parse(Slurp(out_ + "/report.json"));

  const auto same = Cli({"replay", file, "--insecure"});
  EXPECT_EQ(same.exit_code, 0) << same.out << same.err;
  EXPECT_NE(same.out.find("4 of 4 dialogues give their recorded replay hash again"), std::string::npos) << same.out;
  // the hash the recording gives a dialogue is the one the run reported for its case
  for (const auto& c : report.at("cases")) {
    const std::string line = "same    " + c.at("id").get<std::string>();
    const size_t at = same.out.find(line);
    ASSERT_NE(at, std::string::npos) << line << "\n" << same.out;
    EXPECT_NE(same.out.substr(at, 80).find(c.at("replay_hash").get<std::string>().substr(0, 16)), std::string::npos)
        << same.out.substr(at, 80);
  }

  // an input changed: the recorded frames' robot state says the tool is not ready
  const std::string frames = out_ + "/frames/one-blue-bracket/frames.yaml";
  const std::string frames_text = Slurp(frames);
  Replace(frames, "tool_ready: true", "tool_ready: false");
  const auto input = Cli({"replay", file, "--insecure"});
  EXPECT_EQ(input.exit_code, 1) << input.out << input.err;
  EXPECT_TRUE(std::regex_search(input.out, std::regex("differs rec-execute .*first difference: gc/\\w+ .*: a changed input: "
                                                      "the scene perception observed \\(one-blue-bracket, frame 0: [^)]*tool")))
      << input.out;
  std::ofstream(frames) << frames_text;

  // a lexicon entry changed: every dialogue's records carry the new lexicon version
  Replace(home_ + "/services/lexicon/en_tabletop.yaml", "big: large", "big: large, huge: large");
  const auto changed = Cli({"replay", file, "--insecure"});
  EXPECT_EQ(changed.exit_code, 1) << changed.out << changed.err;
  EXPECT_TRUE(std::regex_search(changed.out, std::regex("differs rec-execute .*first difference: gc/\\w+ .*a changed version: lexicon ")))
      << changed.out;
  EXPECT_NE(changed.out.find("0 of 4 dialogues"), std::string::npos) << changed.out;
}

TEST_F(ReplayTest, ARecordingThatIsNoneIsAnErrorNamingIt) {
  const std::string bad = dir_ + "/bad.mcap";
  std::ofstream(bad) << "not an mcap file";
  const auto r = Cli({"replay", bad, "--insecure"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.mcap"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace groundcell
