#include "ledger_core.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "groundcell/error.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell::ledger {
namespace {

class LedgerCoreTest : public ::testing::Test {
 protected:
  static std::vector<std::string> Lines(const std::string& file) {
    std::ifstream in(file);
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  }

  testing::ScratchDir scratch_{"gc_ledger_test_"};
  const std::string dir_ = scratch_.path();
};

TEST_F(LedgerCoreTest, RecordsLinesAndReplayHash) {
  const std::string path = dir_ + "/run/ledger.jsonl";  // the directory is created
  groundcell::Instruction in;
  idl::Fill(in, 1);
  groundcell::GateVerdict v;
  idl::Fill(v, 2);
  const idl::RecordTypeInfo& in_type = idl::RecordTypeOf<groundcell::Instruction>();
  const idl::RecordTypeInfo& v_type = idl::RecordTypeOf<groundcell::GateVerdict>();
  std::string replay;
  {
    LedgerCore core(path);
    EXPECT_EQ(core.count(), 0u);
    core.Record("gc/instruction", in_type, &in, 111);
    core.Record("gc/verdict", v_type, &v, 222);
    EXPECT_EQ(core.count(), 2u);
    replay = core.replay_hash();
    // flushed before Record returns: readable while the ledger is open
    EXPECT_EQ(Lines(path).size(), 2u);
  }
  const std::vector<std::string> lines = Lines(path);
  ASSERT_EQ(lines.size(), 2u);

  const nlohmann::json a = nlohmann::json::parse(lines[0]);
  EXPECT_EQ(a.at("topic"), "gc/instruction");
  EXPECT_EQ(a.at("type"), "Instruction");
  EXPECT_EQ(a.at("hash"), CanonicalRecordHash(in));
  EXPECT_EQ(a.at("received_wall_ns"), 111);
  EXPECT_EQ(a.at("record"), idl::ToJson(in));
  groundcell::Instruction back;
  idl::FromJson(a.at("record"), back);
  EXPECT_EQ(CanonicalRecordHash(back), a.at("hash").get<std::string>());

  const nlohmann::json b = nlohmann::json::parse(lines[1]);
  EXPECT_EQ(b.at("topic"), "gc/verdict");
  EXPECT_EQ(b.at("type"), "GateVerdict");
  EXPECT_EQ(b.at("hash"), CanonicalRecordHash(v));
  EXPECT_EQ(b.at("record"), idl::ToJson(v));

  ReplayHasher expect;
  expect.Add("gc/instruction", CanonicalRecordHash(in));
  expect.Add("gc/verdict", CanonicalRecordHash(v));
  EXPECT_EQ(replay, expect.Hex());
  EXPECT_EQ(LedgerLine("gc/verdict", v_type, &v, 222), lines[1]);
}

TEST_F(LedgerCoreTest, ReplayHashIgnoresReceiveTimeAndWallClock) {
  groundcell::Heartbeat hb;
  idl::Fill(hb, 3);
  const idl::RecordTypeInfo& t = idl::RecordTypeOf<groundcell::Heartbeat>();
  LedgerCore one(dir_ + "/one.jsonl");
  one.Record("gc/heartbeat", t, &hb, 1);
  hb.sent_wall_ns(hb.sent_wall_ns() + 12345);
  LedgerCore two(dir_ + "/two.jsonl");
  two.Record("gc/heartbeat", t, &hb, 999);
  EXPECT_EQ(one.replay_hash(), two.replay_hash());
  hb.seq(hb.seq() + 1);
  LedgerCore three(dir_ + "/three.jsonl");
  three.Record("gc/heartbeat", t, &hb, 1);
  EXPECT_NE(one.replay_hash(), three.replay_hash());
}

TEST_F(LedgerCoreTest, AppendsToAnExistingLedger) {
  const std::string path = dir_ + "/ledger.jsonl";
  groundcell::Instruction in;
  idl::Fill(in, 1);
  const idl::RecordTypeInfo& t = idl::RecordTypeOf<groundcell::Instruction>();
  { LedgerCore(path).Record("gc/instruction", t, &in, 1); }
  { LedgerCore(path).Record("gc/instruction", t, &in, 2); }
  EXPECT_EQ(Lines(path).size(), 2u);
}

TEST_F(LedgerCoreTest, UnwritablePathThrowsError) {
  // a directory in place of the file
  std::filesystem::create_directories(dir_ + "/is_a_dir");
  EXPECT_THROW(LedgerCore(dir_ + "/is_a_dir"), Error);
  // a regular file in place of the parent directory (root ignores permissions, not this)
  std::ofstream(dir_ + "/plain_file") << "x";
  EXPECT_THROW(LedgerCore(dir_ + "/plain_file/ledger.jsonl"), Error);
  EXPECT_THROW(LedgerCore(dir_ + "/plain_file/sub/ledger.jsonl"), Error);
}

}  // namespace
}  // namespace groundcell::ledger
