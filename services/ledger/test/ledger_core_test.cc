#include "ledger_core.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "groundcell/cdr.hpp"
#include "groundcell/error.hpp"
#include "groundcell/idl_text.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell::ledger {
namespace {

class LedgerCoreTest : public ::testing::Test {
 protected:
  testing::ScratchDir scratch_{"gc_ledger_test_"};
  const std::string dir_ = scratch_.path();
};

const std::string* MetadataEntry(const Recording& r, const std::string& name, const std::string& key) {
  for (const mcap::Metadata& m : r.metadata) {
    if (m.name == name && m.entries.count(key) != 0) return &m.entries.at(key);
  }
  return nullptr;
}

TEST_F(LedgerCoreTest, RecordsEveryRecordAsItsCdrBytesWithTheReplayHash) {
  const std::string path = dir_ + "/run/ledger.mcap";  // the directory is created
  groundcell::Instruction in;
  idl::Fill(in, 1);
  groundcell::GateVerdict v;
  idl::Fill(v, 2);
  const idl::RecordTypeInfo& in_type = idl::RecordTypeOf<groundcell::Instruction>();
  const idl::RecordTypeInfo& v_type = idl::RecordTypeOf<groundcell::GateVerdict>();
  const std::string received_bytes = SerializeCdr(v_type, &v);
  std::string replay;
  {
    LedgerCore core(path);
    core.AddTopic(*FindTopic("gc/instruction"), in_type);
    core.AddTopic(*FindTopic("gc/verdict"), v_type);
    core.AddTopic(*FindTopic("gc/intent"), idl::RecordTypeOf<groundcell::IntentRecord>());  // declared, never written
    EXPECT_EQ(core.count(), 0u);
    core.Record("gc/instruction", in_type, &in, 111, 100);
    core.Record("gc/verdict", v_type, &v, 222, 200, received_bytes);  // the bytes as received
    EXPECT_EQ(core.count(), 2u);
    replay = core.replay_hash();
    EXPECT_EQ(core.path(), path);
  }
  const Recording r = ReadRecording(path);
  ASSERT_EQ(r.messages.size(), 2u);
  EXPECT_EQ(r.channel_types.size(), 3u);  // every declared topic has its channel
  EXPECT_EQ(r.channel_types.at("gc/intent"), "IntentRecord");
  const RecordedMessage& a = r.messages[0];
  EXPECT_EQ(a.topic, "gc/instruction");
  EXPECT_EQ(a.type, &in_type);
  EXPECT_EQ(a.log_wall_ns, 111);
  EXPECT_EQ(a.publish_wall_ns, 100);
  EXPECT_EQ(a.cdr, SerializeCdr(in_type, &in));
  EXPECT_EQ(RecordJson(a), idl::ToJson(in));
  const RecordedMessage& b = r.messages[1];
  EXPECT_EQ(b.topic, "gc/verdict");
  EXPECT_EQ(b.cdr, received_bytes);
  EXPECT_EQ(RecordJson(b, true), idl::ToJson(v, true));

  ReplayHasher expect;
  expect.Add("gc/instruction", CanonicalRecordHash(in));
  expect.Add("gc/verdict", CanonicalRecordHash(v));
  EXPECT_EQ(replay, expect.Hex());
  ASSERT_NE(MetadataEntry(r, "ledger", "replay_hash"), nullptr);
  EXPECT_EQ(*MetadataEntry(r, "ledger", "replay_hash"), expect.Hex());
  EXPECT_EQ(*MetadataEntry(r, "ledger", "records"), "2");
  // the JSON-lines view of a record is the one the ledger used to write
  const nlohmann::json line = nlohmann::json::parse(LedgerLine("gc/verdict", v_type, &v, 222));
  EXPECT_EQ(line.at("hash"), CanonicalRecordHash(v));
  EXPECT_EQ(line.at("record"), idl::ToJson(v));
}

TEST_F(LedgerCoreTest, ReplayHashIgnoresReceiveTimeAndWallClock) {
  groundcell::Heartbeat hb;
  idl::Fill(hb, 3);
  const idl::RecordTypeInfo& t = idl::RecordTypeOf<groundcell::Heartbeat>();
  const TopicSpec& topic = *FindTopic("gc/heartbeat");
  LedgerCore one(dir_ + "/one.mcap");
  one.AddTopic(topic, t);
  one.Record("gc/heartbeat", t, &hb, 1, 1);
  hb.sent_wall_ns(hb.sent_wall_ns() + 12345);
  LedgerCore two(dir_ + "/two.mcap");
  two.AddTopic(topic, t);
  two.Record("gc/heartbeat", t, &hb, 999, 5);
  EXPECT_EQ(one.replay_hash(), two.replay_hash());
  hb.seq(hb.seq() + 1);
  LedgerCore three(dir_ + "/three.mcap");
  three.AddTopic(topic, t);
  three.Record("gc/heartbeat", t, &hb, 1, 1);
  EXPECT_NE(one.replay_hash(), three.replay_hash());
}

TEST_F(LedgerCoreTest, ARestartedLedgerNeverOverwritesTheOneBefore) {
  groundcell::Instruction in;
  idl::Fill(in, 1);
  const idl::RecordTypeInfo& t = idl::RecordTypeOf<groundcell::Instruction>();
  for (int k = 0; k < 3; ++k) {
    LedgerCore core(dir_ + "/ledger.mcap");
    core.AddTopic(*FindTopic("gc/instruction"), t);
    for (int n = 0; n <= k; ++n) core.Record("gc/instruction", t, &in, 1, 1);
  }
  const std::vector<std::string> segments = LedgerSegments(dir_);
  ASSERT_EQ(segments.size(), 3u);
  EXPECT_EQ(segments[0], dir_ + "/ledger.mcap");
  EXPECT_EQ(segments[2], dir_ + "/ledger-2.mcap");
  for (size_t k = 0; k < 3; ++k) EXPECT_EQ(ReadRecording(segments[k]).messages.size(), k + 1);
  EXPECT_TRUE(LedgerSegments(dir_ + "/none").empty());
}

TEST_F(LedgerCoreTest, WhatIsHeldInMemoryReachesTheFileOnceItIsOld) {
  const std::string path = dir_ + "/ledger.mcap";
  groundcell::Instruction in;
  idl::Fill(in, 1);
  const idl::RecordTypeInfo& t = idl::RecordTypeOf<groundcell::Instruction>();
  LedgerCore core(path);
  core.AddTopic(*FindTopic("gc/instruction"), t);
  core.Record("gc/instruction", t, &in, 1'000'000'000, 1);
  core.FlushIfOlder(1'500'000'000, 1'000'000'000);  // half a second: still in memory
  EXPECT_TRUE(mcap::ReadFile(path, true).messages.empty());
  core.FlushIfOlder(2'000'000'000, 1'000'000'000);  // a second: in the file, as a kill -9 would leave it
  const mcap::File f = mcap::ReadFile(path, true);
  EXPECT_FALSE(f.finished);
  EXPECT_EQ(f.messages.size(), 1u);
  EXPECT_THROW(ReadRecording(path), Error);  // unfinished: never read as a valid recording
}

TEST_F(LedgerCoreTest, ARecordingOfAnotherRecordContractIsRefused) {
  const std::string path = dir_ + "/other.mcap";
  {
    mcap::Writer w(path);
    const std::string other = std::string(idl::SchemaText("groundcell::Instruction")) + "\nmodule extra { @final struct X { long y; }; };\n";
    const uint16_t s = w.AddSchema("groundcell::Instruction", "omgidl", other);
    w.AddChannel("gc/instruction", s, "cdr");
  }
  try {
    ReadRecording(path);
    FAIL() << "a recording of another IDL was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("another record contract"), std::string::npos) << e.what();
  }
}

TEST_F(LedgerCoreTest, UnwritablePathThrowsError) {
  // a regular file in place of the parent directory (root ignores permissions, not this)
  std::ofstream(dir_ + "/plain_file") << "x";
  EXPECT_THROW(LedgerCore(dir_ + "/plain_file/ledger.mcap"), Error);
  EXPECT_THROW(LedgerCore(dir_ + "/plain_file/sub/ledger.mcap"), Error);
}

}  // namespace
}  // namespace groundcell::ledger
