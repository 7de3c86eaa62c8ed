#include "groundcell/mcap.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "groundcell/error.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell::mcap {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string Payload(int k) { return "payload-" + std::to_string(k) + std::string(static_cast<size_t>(k % 7), 'x'); }

class McapTest : public ::testing::Test {
 protected:
  /** Two schemas, three channels, `n` messages in chunks of about `chunk` bytes, one metadata. */
  std::string WriteSample(int n, size_t chunk, bool close = true) {
    const std::string path = scratch_.path() + "/sample.mcap";
    WriterOptions o;
    o.profile = "test";
    o.chunk_bytes = chunk;
    auto w = std::make_unique<Writer>(path, o);
    const uint16_t a = w->AddSchema("groundcell::A", "omgidl", "module groundcell { struct A { long x; }; };");
    const uint16_t b = w->AddSchema("groundcell::B", "omgidl", "module groundcell { struct B { string s; }; };");
    const uint16_t c0 = w->AddChannel("gc/a", a, "cdr", {{"qos", "reliable"}});
    const uint16_t c1 = w->AddChannel("gc/b", b, "cdr");
    const uint16_t c2 = w->AddChannel("gc/b2", b, "cdr");
    w->AddMetadata({"run", {{"suite", "x.yaml"}, {"hash", "abc"}}});
    for (int k = 0; k < n; ++k) {
      const uint16_t ch = k % 3 == 0 ? c0 : (k % 3 == 1 ? c1 : c2);
      w->Write({ch, static_cast<uint32_t>(k), 1000u + static_cast<uint64_t>(k) * 10, 900u + static_cast<uint64_t>(k), Payload(k)});
    }
    if (close) {
      w->Close();
    } else {
      w->Flush();
      const std::string copy = scratch_.path() + "/unfinished.mcap";
      std::ofstream(copy, std::ios::binary) << Slurp(path);  // as a kill -9 leaves it
      w.reset();
      return copy;
    }
    return path;
  }
  testing::ScratchDir scratch_{"gc_mcap_test_"};
};

TEST_F(McapTest, WhatIsWrittenIsReadBackWithItsSummary) {
  const File f = ReadFile(WriteSample(200, 256));
  EXPECT_EQ(f.profile, "test");
  EXPECT_EQ(f.library, "groundcell");
  ASSERT_EQ(f.schemas.size(), 2u);
  EXPECT_EQ(f.schemas.at(1).name, "groundcell::A");
  EXPECT_EQ(f.schemas.at(2).encoding, "omgidl");
  ASSERT_EQ(f.channels.size(), 3u);
  EXPECT_EQ(f.channels.at(0).topic, "gc/a");
  EXPECT_EQ(f.channels.at(0).metadata.at("qos"), "reliable");
  EXPECT_EQ(f.channels.at(2).schema_id, 2);
  ASSERT_EQ(f.messages.size(), 200u);
  for (int k = 0; k < 200; ++k) {
    const Message& m = f.messages[static_cast<size_t>(k)];
    EXPECT_EQ(m.sequence, static_cast<uint32_t>(k));
    EXPECT_EQ(m.log_time, 1000u + static_cast<uint64_t>(k) * 10);
    EXPECT_EQ(m.publish_time, 900u + static_cast<uint64_t>(k));
    EXPECT_EQ(m.data, Payload(k));
  }
  ASSERT_EQ(f.metadata.size(), 1u);
  EXPECT_EQ(f.metadata[0].entries.at("hash"), "abc");
  EXPECT_GT(f.chunk_count, 5u);  // 256-byte chunks: many
  EXPECT_EQ(f.statistics.message_count, 200u);
  EXPECT_EQ(f.statistics.chunk_count, f.chunk_count);
  EXPECT_EQ(f.statistics.channel_message_counts.at(0), 67u);
  EXPECT_EQ(f.statistics.message_start_time, 1000u);
  EXPECT_EQ(f.statistics.message_end_time, 1000u + 199 * 10);
}

TEST_F(McapTest, AnEmptyRecordingIsValid) {
  const File f = ReadFile(WriteSample(0, 1024));
  EXPECT_TRUE(f.messages.empty());
  EXPECT_EQ(f.channels.size(), 3u);
  EXPECT_EQ(f.chunk_count, 0u);
}

TEST_F(McapTest, EveryTruncationIsReportedNeverReadAsValid) {
  const std::string bytes = Slurp(WriteSample(30, 200));
  for (size_t n = 0; n < bytes.size(); ++n) {
    try {
      ReadBytes(bytes.substr(0, n), "cut.mcap");
      ADD_FAILURE() << "a file cut at byte " << n << " of " << bytes.size() << " was read as valid";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("cut.mcap: byte "), std::string::npos) << e.what();
    }
  }
}

TEST_F(McapTest, EveryChangedByteIsReportedNeverReadAsValid) {
  const std::string bytes = Slurp(WriteSample(30, 200));
  for (size_t k = 0; k < bytes.size(); ++k) {
    std::string bad = bytes;
    bad[k] = static_cast<char>(bad[k] ^ 0x5a);
    EXPECT_THROW(ReadBytes(bad, "flip.mcap"), Error) << "a change at byte " << k << " of " << bytes.size() << " went unseen";
  }
}

TEST_F(McapTest, AFileItsWriterNeverClosedIsUnfinished) {
  try {
    ReadFile(WriteSample(50, 300, /*close=*/false));
    FAIL() << "an unfinished file was read as valid";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unfinished"), std::string::npos) << e.what();
  }
}

TEST_F(McapTest, AnUnfinishedFileIsReadKnowinglyUpToItsLastWholeChunk) {
  const std::string path = WriteSample(50, 300, /*close=*/false);
  const File f = ReadFile(path, /*unfinished_ok=*/true);
  EXPECT_FALSE(f.finished);
  EXPECT_EQ(f.messages.size(), 50u);  // flushed before the copy: every message is in a chunk
  EXPECT_EQ(f.channels.size(), 3u);
  // cut anywhere, it reads the whole chunks before the cut and never more
  const std::string bytes = Slurp(path);
  size_t last = 0;
  for (size_t n = 64; n <= bytes.size(); n += 7) {  // past the header
    const File g = ReadBytes(bytes.substr(0, n), "cut.mcap", true);
    EXPECT_FALSE(g.finished);
    EXPECT_GE(g.messages.size(), last);
    last = g.messages.size();
  }
  // a damaged chunk is an error even so
  std::string bad = bytes;
  bad[bad.size() / 2] = static_cast<char>(bad[bad.size() / 2] ^ 0x5a);
  EXPECT_THROW(ReadBytes(bad, "bad.mcap", true), Error);
  // and a finished file reads as finished
  EXPECT_TRUE(ReadFile(WriteSample(5, 300), true).finished);
}

TEST_F(McapTest, NotAnMcapFileAndAMissingFileAreErrors) {
  const std::string text = scratch_.path() + "/x.mcap";
  std::ofstream(text) << "{\"topic\": \"gc/intent\"}\n";
  EXPECT_THROW(ReadFile(text), Error);
  EXPECT_THROW(ReadFile(scratch_.path() + "/absent.mcap"), Error);
  EXPECT_THROW(Writer(scratch_.path() + "/no/such/dir/x.mcap"), Error);
}

}  // namespace
}  // namespace groundcell::mcap
