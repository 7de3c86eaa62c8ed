#include "groundcell/ids.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <type_traits>

#include "groundcell/error.hpp"

namespace groundcell {
namespace {

static_assert(!std::is_convertible_v<InstructionId, ProposalId>, "typed IDs must not convert into each other");
static_assert(!std::is_convertible_v<ProposalId, InstructionId>, "typed IDs must not convert into each other");
static_assert(!std::is_convertible_v<uint64_t, InstructionId>, "a raw integer must not become an ID implicitly");

TEST(HexU64, FormatsSixteenLowercaseDigits) {
  EXPECT_EQ(HexU64(0), "0000000000000000");
  EXPECT_EQ(HexU64(0x1234abcdULL), "000000001234abcd");
  EXPECT_EQ(HexU64(0xFFFFFFFFFFFFFFFFULL), "ffffffffffffffff");
  EXPECT_EQ(InstructionId(0xdeadbeefULL).ToHex(), "00000000deadbeef");
}

TEST(HexU64, RoundTripsThroughParse) {
  for (uint64_t v : {uint64_t{0}, uint64_t{1}, uint64_t{0x0123456789abcdefULL}, uint64_t{0x8000000000000000ULL},
                     uint64_t{0xFFFFFFFFFFFFFFFFULL}}) {
    EXPECT_EQ(ParseHexU64(HexU64(v)), v) << HexU64(v);
  }
}

TEST(ParseHexU64, AcceptsPrefixAndUppercase) {
  EXPECT_EQ(ParseHexU64("0x00000000000000FF"), 0xffULL);
  EXPECT_EQ(ParseHexU64("0X0123456789ABCDEF"), 0x0123456789abcdefULL);
  EXPECT_EQ(ParseHexU64("DEADBEEFdeadbeef"), 0xdeadbeefdeadbeefULL);
}

TEST(ParseHexU64, RejectsBadText) {
  EXPECT_THROW(ParseHexU64(""), Error);
  EXPECT_THROW(ParseHexU64("0x"), Error);
  EXPECT_THROW(ParseHexU64("00000000000000000"), Error);  // 17 digits
  EXPECT_THROW(ParseHexU64("000000000000001"), Error);    // 15 digits: a truncated ID
  EXPECT_THROW(ParseHexU64("abc"), Error);
  EXPECT_THROW(ParseHexU64("0xff"), Error);
  EXPECT_THROW(ParseHexU64("000000000000000g"), Error);
  EXPECT_THROW(ParseHexU64("0000 00000000000"), Error);
  EXPECT_THROW(ParseHexU64("-000000000000001"), Error);
  EXPECT_THROW(ParseHexU64("0x0x00000000000001"), Error);
  try {
    ParseHexU64("xyz");
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'xyz'"), std::string::npos) << e.what();
  }
}

TEST(DeriveRecordId, DeterministicAndNonZero) {
  const uint64_t a = DeriveRecordId("instruction", 0, "pick the red block");
  EXPECT_EQ(a, DeriveRecordId("instruction", 0, "pick the red block"));
  EXPECT_NE(a, 0u);
  EXPECT_NE(DeriveRecordId("", 0, ""), 0u);
}

TEST(DeriveRecordId, DiffersWhenAnyInputDiffers) {
  const uint64_t base = DeriveRecordId("intent", 42, "content");
  EXPECT_NE(base, DeriveRecordId("proposal", 42, "content"));
  EXPECT_NE(base, DeriveRecordId("intent", 43, "content"));
  EXPECT_NE(base, DeriveRecordId("intent", 42, "content!"));
  // kind and content are separated: moving a character across the boundary changes the ID
  EXPECT_NE(DeriveRecordId("ab", 0, "c"), DeriveRecordId("a", 0, "bc"));
  // every byte of the parent counts
  EXPECT_NE(DeriveRecordId("intent", 0x0100000000000000ULL, "x"), DeriveRecordId("intent", 0, "x"));
}

uint64_t Fnv1a64(const std::string& s) {
  uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a 64 offset basis
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ULL;  // FNV-1a 64 prime
  }
  return h;
}

TEST(ServiceKeyOf, IsFnv1a64OfTheName) {
  EXPECT_EQ(ServiceKeyOf("watchdog").value(), Fnv1a64("watchdog"));
  EXPECT_EQ(ServiceKeyOf("watchdog"), ServiceKeyOf("watchdog"));
  EXPECT_NE(ServiceKeyOf("watchdog"), ServiceKeyOf("ledger"));
  // the published reference value of FNV-1a 64 for "a"
  EXPECT_EQ(ServiceKeyOf("a").value(), 0xaf63dc4c8601ec8cULL);
  EXPECT_TRUE(ServiceKeyOf("").valid());
  EXPECT_EQ(ServiceKeyOf("").value(), 0xcbf29ce484222325ULL);
}

TEST(Id, ValidityAndOrdering) {
  EXPECT_FALSE(ProposalId().valid());
  EXPECT_TRUE(ProposalId(5).valid());
  EXPECT_LT(ProposalId(4), ProposalId(5));
  EXPECT_EQ(ProposalId(7).value(), 7u);
}

}  // namespace
}  // namespace groundcell
