// A record's CDR bytes as they travel on DDS: the 4-byte encapsulation header and the XCDR1 body
// that the Fast DDS type support of the generated types writes and reads (every record is
// @final, so Cyclone writes the same bytes).
#pragma once

#include <string>
#include <string_view>

#include "gc_records_fast.hpp"

namespace groundcell {

/** The serialized sample, encapsulation header first. */
std::string SerializeCdr(const idl::RecordTypeInfo& type, const void* sample);

/**
 * Reads `bytes` into `sample` (created by type.create()). Throws Error naming the type when the
 * bytes are not a whole sample of it (truncated, a wrong encapsulation, a string past its bound).
 */
void DeserializeCdr(const idl::RecordTypeInfo& type, std::string_view bytes, void* sample);

}  // namespace groundcell
