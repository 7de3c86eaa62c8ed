#include "groundcell/hashing.hpp"

#include <gtest/gtest.h>

#include <string>

namespace groundcell {
namespace {

TEST(Sha256Hex, KnownDigests) {
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

groundcell::Heartbeat SampleHeartbeat() {
  groundcell::Heartbeat hb;
  hb.service_key(0x1234);
  hb.service("watchdog");
  hb.stage(STAGE_WATCHDOG);
  hb.pid(4242);
  hb.seq(17);
  hb.health(HEALTH_STATE_RUNNING);
  hb.started_wall_ns(1000);
  hb.sent_wall_ns(2000);
  hb.period_ms(100);
  return hb;
}

TEST(CanonicalRecordHash, IgnoresWallClockFields) {
  const groundcell::Heartbeat a = SampleHeartbeat();
  groundcell::Heartbeat b = a;
  b.sent_wall_ns(999999999);
  b.started_wall_ns(123456789);
  EXPECT_EQ(CanonicalRecordHash(a), CanonicalRecordHash(b));
  EXPECT_EQ(CanonicalRecordHash(a).size(), 64u);
}

TEST(CanonicalRecordHash, ChangesWithContent) {
  const groundcell::Heartbeat a = SampleHeartbeat();
  groundcell::Heartbeat b = a;
  b.seq(18);
  EXPECT_NE(CanonicalRecordHash(a), CanonicalRecordHash(b));
  groundcell::Heartbeat c = a;
  c.service("ledger");
  EXPECT_NE(CanonicalRecordHash(a), CanonicalRecordHash(c));
}

TEST(CanonicalRecordHash, TypeErasedMatchesTyped) {
  const groundcell::Heartbeat a = SampleHeartbeat();
  EXPECT_EQ(CanonicalRecordHash(idl::RecordTypeOf<groundcell::Heartbeat>(), &a), CanonicalRecordHash(a));
  EXPECT_EQ(CanonicalRecordHash(a), Sha256Hex(CanonicalDump(idl::ToJson(a, true))));
}

TEST(CanonicalDump, SortedCompactKeys) {
  nlohmann::json j;
  j["zeta"] = 1;
  j["alpha"] = "x";
  j["mid"] = nlohmann::json::array({1, 2});
  EXPECT_EQ(CanonicalDump(j), R"({"alpha":"x","mid":[1,2],"zeta":1})");
}

TEST(CanonicalDump, InvalidUtf8DoesNotThrow) {
  nlohmann::json j;
  j["s"] = std::string("ok\xff\xfe" "end");
  std::string out;
  EXPECT_NO_THROW(out = CanonicalDump(j));
  EXPECT_NE(out.find("ok"), std::string::npos);
  EXPECT_NE(out.find("end"), std::string::npos);
  EXPECT_EQ(out.find('\xff'), std::string::npos);
}

TEST(ReplayHasher, DeterministicAndOrderSensitive) {
  ReplayHasher empty;
  EXPECT_EQ(empty.count(), 0u);
  EXPECT_EQ(empty.Hex(), Sha256Hex(""));

  ReplayHasher a;
  a.Add("gc/instruction", Sha256Hex("1"));
  a.Add("gc/verdict", Sha256Hex("2"));
  ReplayHasher b;
  b.Add("gc/instruction", Sha256Hex("1"));
  b.Add("gc/verdict", Sha256Hex("2"));
  EXPECT_EQ(a.Hex(), b.Hex());
  EXPECT_EQ(a.count(), 2u);
  EXPECT_NE(a.Hex(), empty.Hex());

  ReplayHasher swapped;
  swapped.Add("gc/verdict", Sha256Hex("2"));
  swapped.Add("gc/instruction", Sha256Hex("1"));
  EXPECT_NE(a.Hex(), swapped.Hex());

  // the topic is part of the hash, not only the record hash
  ReplayHasher other_topic;
  other_topic.Add("gc/answer", Sha256Hex("1"));
  other_topic.Add("gc/verdict", Sha256Hex("2"));
  EXPECT_NE(a.Hex(), other_topic.Hex());
}

TEST(ReplayHasher, ChainsSha256) {
  ReplayHasher h;
  h.Add("t", "abc");
  EXPECT_EQ(h.Hex(), Sha256Hex(Sha256Hex("") + "\nt\nabc"));
}

}  // namespace
}  // namespace groundcell
