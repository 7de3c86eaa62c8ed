#include "groundcell/cdr.hpp"

#include <gtest/gtest.h>

#include "groundcell/error.hpp"
#include "groundcell/hashing.hpp"

namespace groundcell {
namespace {

TEST(Cdr, EveryRecordTypeRoundTripsThroughItsBytes) {
  for (const idl::RecordTypeInfo* type : idl::AllRecordTypes()) {
    void* a = type->create();
    void* b = type->create();
    type->fill(a, 7);
    const std::string bytes = SerializeCdr(*type, a);
    ASSERT_GE(bytes.size(), 4u) << type->name;
    EXPECT_EQ(bytes[0], 0) << type->name << ": CDR little-endian encapsulation";
    EXPECT_EQ(bytes[1], 1) << type->name;
    DeserializeCdr(*type, bytes, b);
    EXPECT_EQ(CanonicalDump(type->to_json(a, false)), CanonicalDump(type->to_json(b, false))) << type->name;
    EXPECT_EQ(SerializeCdr(*type, b), bytes) << type->name;
    type->destroy(a);
    type->destroy(b);
  }
}

TEST(Cdr, BytesThatAreNoSampleAreAnError) {
  const idl::RecordTypeInfo& type = idl::RecordTypeOf<groundcell::IntentRecord>();
  void* a = type.create();
  type.fill(a, 3);
  const std::string bytes = SerializeCdr(type, a);
  void* b = type.create();
  EXPECT_THROW(DeserializeCdr(type, bytes.substr(0, bytes.size() / 2), b), Error);
  EXPECT_THROW(DeserializeCdr(type, "", b), Error);
  type.destroy(a);
  type.destroy(b);
}

}  // namespace
}  // namespace groundcell
