// MCAP's binary encoding (little-endian integers; strings and byte arrays prefixed by a uint32
// length; maps and arrays prefixed by their byte length; a record is opcode, uint64 length,
// body), shared by mcap_writer.cpp and mcap_reader.cpp.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "groundcell/error.hpp"
#include "groundcell/mcap.hpp"

namespace groundcell::mcap::format {

inline constexpr char kMagic[8] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum Opcode : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

inline void PutLE(std::string& out, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out += static_cast<char>((v >> (8 * i)) & 0xff);
}
inline void Put16(std::string& out, uint16_t v) { PutLE(out, v, 2); }
inline void Put32(std::string& out, uint32_t v) { PutLE(out, v, 4); }
inline void Put64(std::string& out, uint64_t v) { PutLE(out, v, 8); }
inline void PutString(std::string& out, std::string_view s) {
  Put32(out, static_cast<uint32_t>(s.size()));
  out += s;
}
inline void PutMap(std::string& out, const std::map<std::string, std::string>& m) {
  std::string body;
  for (const auto& [k, v] : m) {
    PutString(body, k);
    PutString(body, v);
  }
  Put32(out, static_cast<uint32_t>(body.size()));
  out += body;
}
inline void PutRecord(std::string& out, uint8_t opcode, std::string_view body) {
  out += static_cast<char>(opcode);
  Put64(out, body.size());
  out += body;
}

inline std::string SchemaBody(const Schema& s) {
  std::string b;
  Put16(b, s.id);
  PutString(b, s.name);
  PutString(b, s.encoding);
  PutString(b, s.data);
  return b;
}

inline std::string ChannelBody(const Channel& c) {
  std::string b;
  Put16(b, c.id);
  Put16(b, c.schema_id);
  PutString(b, c.topic);
  PutString(b, c.message_encoding);
  PutMap(b, c.metadata);
  return b;
}

/** Reads fields of one record's body; every read past its end throws Error naming the record. */
class Cursor {
 public:
  Cursor(std::string_view bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}
  uint64_t LE(int n) {
    Need(static_cast<size_t>(n));
    uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<uint64_t>(static_cast<unsigned char>(bytes_[at_ + i])) << (8 * i);
    at_ += static_cast<size_t>(n);
    return v;
  }
  uint8_t U8() { return static_cast<uint8_t>(LE(1)); }
  uint16_t U16() { return static_cast<uint16_t>(LE(2)); }
  uint32_t U32() { return static_cast<uint32_t>(LE(4)); }
  uint64_t U64() { return LE(8); }
  std::string_view Take(uint64_t n) {
    Need(n);
    std::string_view v = bytes_.substr(at_, n);
    at_ += n;
    return v;
  }
  std::string String() { return std::string(Take(U32())); }
  std::map<std::string, std::string> Map() {
    Cursor m(Take(U32()), what_ + " (map)");
    std::map<std::string, std::string> out;
    while (!m.done()) {
      std::string k = m.String();
      out[k] = m.String();
    }
    return out;
  }
  std::string_view Rest() { return Take(bytes_.size() - at_); }
  bool done() const { return at_ == bytes_.size(); }
  size_t at() const { return at_; }

 private:
  void Need(uint64_t n) const {
    if (n > bytes_.size() - at_) {
      throw Error(what_ + ": a field runs past the end of the record (" + std::to_string(n) + " bytes wanted at " +
                  std::to_string(at_) + " of " + std::to_string(bytes_.size()) + ")");
    }
  }
  std::string_view bytes_;
  size_t at_ = 0;
  std::string what_;
};

}  // namespace groundcell::mcap::format
