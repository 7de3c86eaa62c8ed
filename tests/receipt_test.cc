// The grounding_receipt and its restore test (issue "The evidence bundle", item 3). A small suite
// runs against a copy of the tree's inputs (GROUNDCELL_HOME), so that the test can change them:
// `groundcell verify` first restores the run (the tuple holds, the rerun gives every replay hash
// again), then, after one lexicon entry and one skill version are changed, names each as
// incompatible and stops, without a rerun.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/tree_copy.hpp"

namespace groundcell {
namespace {

namespace fs = std::filesystem;

class ReceiptTest : public testing::TreeCopyTest {
 protected:
  ReceiptTest() : TreeCopyTest("85", "gc_receipt_test_") {}
};

TEST_F(ReceiptTest, VerifyRestoresTheRunAndNamesEveryChangedInput) {
  const auto run = Cli({"run", home_ + "/tests/data/recording_suite.yaml", "--insecure", "--out", out_});
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  const std::string receipt_file = out_ + "/grounding_receipt.json";
  const nlohmann::json receipt = nlohmann::json::parse(Slurp(receipt_file));
  const nlohmann::json report = nlohmann::json::parse(Slurp(out_ + "/report.json"));

  // what the receipt holds
  EXPECT_EQ(receipt.at("format"), "groundcell.grounding_receipt/1");
  EXPECT_EQ(receipt.at("stage_of_evidence"), "simulation");  // a case was executed by the controller stub
  EXPECT_EQ(receipt.at("suite_replay_hash"), report.at("replay_hash"));
  std::set<std::string> kinds;
  for (const auto& e : receipt.at("tuple")) {
    kinds.insert(e.at("kind"));
    ASSERT_TRUE(e.at("sha256").is_string()) << e.dump();
    EXPECT_EQ(e.at("sha256").get<std::string>().size(), 64u) << e.dump();
  }
  for (const char* k : {"suite", "scene", "frame", "cell", "asset", "skill", "task", "lexicon", "qos", "manifest", "binary"}) {
    EXPECT_EQ(kinds.count(k), 1u) << "no " << k << " in the tuple";
  }
  ASSERT_EQ(receipt.at("cases").size(), 4u);
  for (const auto& c : receipt.at("cases")) EXPECT_EQ(c.at("replay_hash").get<std::string>().size(), 64u);
  EXPECT_FALSE(receipt.at("not_measured").empty());

  // the restore test: the tuple holds, the rerun gives every hash again
  const auto restored = Cli({"verify", receipt_file});
  EXPECT_EQ(restored.exit_code, 0) << restored.out << restored.err;
  EXPECT_NE(restored.out.find("restored: every one of 4 cases"), std::string::npos) << restored.out;

  // one lexicon entry and one skill version changed: each named, and no rerun
  Replace(home_ + "/services/lexicon/en_tabletop.yaml", "big: large", "big: large, huge: large");
  Replace(home_ + "/skills/insert.yaml", "version: \"2.3\"", "version: \"2.4\"");
  fs::remove_all(out_ + "/verify");
  const auto changed = Cli({"verify", receipt_file});
  EXPECT_EQ(changed.exit_code, 3) << changed.out << changed.err;
  EXPECT_TRUE(std::regex_search(changed.out, std::regex("incompatible: lexicon en_tabletop.yaml .*SHA-256"))) << changed.out;
  EXPECT_TRUE(std::regex_search(changed.out, std::regex("incompatible: skill insert .*version 2.3 in the run, 2.4 now")))
      << changed.out;
  EXPECT_EQ(std::count(changed.out.begin(), changed.out.end(), '\n') - 1, 2) << "exactly the two changes: " << changed.out;
  EXPECT_FALSE(fs::exists(out_ + "/verify")) << "an incompatible tree is not rerun";
}

TEST_F(ReceiptTest, ABadReceiptIsAnErrorNamingIt) {
  const std::string bad = dir_ + "/bad.json";
  std::ofstream(bad) << "{\"format\": \"something else\"}";
  const auto r = Cli({"verify", bad});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
  std::ofstream(bad) << "not json";
  EXPECT_EQ(Cli({"verify", bad}).exit_code, 2);
  EXPECT_EQ(Cli({"verify", dir_ + "/absent.json"}).exit_code, 2);
}

}  // namespace
}  // namespace groundcell
