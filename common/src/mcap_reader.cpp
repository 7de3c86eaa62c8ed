#include <zlib.h>
#include <zstd.h>

#include <fstream>
#include <set>
#include <sstream>

#include "groundcell/error.hpp"
#include "groundcell/mcap.hpp"
#include "mcap_format.hpp"

namespace groundcell::mcap {

using namespace format;

namespace {

uint32_t Crc(std::string_view bytes) {
  return static_cast<uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(bytes.data()), bytes.size()));
}

std::string Hex(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%08x", v);
  return buf;
}

constexpr size_t kFooterRecord = 1 + 8 + 20;

struct ChunkSeen {
  uint64_t offset, length, start_time, end_time, compressed_size, uncompressed_size;
};

class FileReader {
 public:
  FileReader(std::string_view bytes, std::string name, bool unfinished_ok)
      : bytes_(bytes), name_(std::move(name)), unfinished_ok_(unfinished_ok) {}

  File Read() {
    if (bytes_.size() < sizeof kMagic || bytes_.substr(0, sizeof kMagic) != std::string_view(kMagic, sizeof kMagic)) {
      Fail(0, "not an MCAP file (it does not start with the MCAP magic)");
    }
    const bool closed = bytes_.size() >= 2 * sizeof kMagic + kFooterRecord &&
                        bytes_.substr(bytes_.size() - sizeof kMagic) == std::string_view(kMagic, sizeof kMagic) &&
                        static_cast<uint8_t>(bytes_[bytes_.size() - sizeof kMagic - kFooterRecord]) == kFooter;
    const size_t data_end = ReadData(closed);
    if (!closed && unfinished_ok_) {  // up to its last whole record, or its whole data section
      file_.finished = false;
      file_.chunk_count = chunks_.size();
      return std::move(file_);
    }
    if (!closed) {
      Fail(bytes_.size(), "unfinished: no footer and closing magic at the end (the file was cut, or its writer was "
                          "stopped before it closed it)");
    }
    ReadSummary(data_end);
    return std::move(file_);
  }

 private:
  [[noreturn]] void Fail(size_t at, const std::string& what) const {
    throw Error(name_ + ": byte " + std::to_string(at) + ": " + what);
  }

  /** The record at `at`: opcode, body, and where the next one starts. */
  std::tuple<uint8_t, std::string_view, size_t> RecordAt(std::string_view in, size_t at, size_t base,
                                                         const char* where) const {
    if (in.size() - at < 9) {
      Fail(base + at, std::string("truncated: a record header runs past the end of the ") + where);
    }
    Cursor c(in.substr(at, 9), name_);
    const uint8_t op = c.U8();
    const uint64_t len = c.U64();
    if (len > in.size() - at - 9) {
      Fail(base + at, "truncated: record 0x" + Hex(op).substr(6) + " of " + std::to_string(len) +
                          " bytes runs past the end of the " + where);
    }
    return {op, in.substr(at + 9, len), at + 9 + len};
  }

  /** Whether a whole record starts at `at`. */
  bool Fits(size_t at) const {
    if (bytes_.size() - at < 9) return false;
    Cursor c(bytes_.substr(at + 1, 8), name_);
    return c.U64() <= bytes_.size() - at - 9;
  }

  void AddSchema(const Schema& s, size_t at) {
    if (s.id == 0) Fail(at, "schema id 0 (reserved for 'no schema')");
    auto [it, fresh] = file_.schemas.emplace(s.id, s);
    if (!fresh && (it->second.name != s.name || it->second.data != s.data || it->second.encoding != s.encoding)) {
      Fail(at, "schema " + std::to_string(s.id) + " defined twice, differently");
    }
  }

  void AddChannel(const Channel& c, size_t at) {
    if (c.schema_id != 0 && file_.schemas.count(c.schema_id) == 0) {
      Fail(at, "channel " + std::to_string(c.id) + " (" + c.topic + ") names schema " + std::to_string(c.schema_id) +
                   ", which comes nowhere before it");
    }
    auto [it, fresh] = file_.channels.emplace(c.id, c);
    if (!fresh && (it->second.topic != c.topic || it->second.schema_id != c.schema_id ||
                   it->second.message_encoding != c.message_encoding || it->second.metadata != c.metadata)) {
      Fail(at, "channel " + std::to_string(c.id) + " defined twice, differently");
    }
  }

  static Schema ParseSchema(Cursor& c) {
    Schema s;
    s.id = c.U16();
    s.name = c.String();
    s.encoding = c.String();
    s.data = c.String();
    return s;
  }

  static Channel ParseChannel(Cursor& c) {
    Channel ch;
    ch.id = c.U16();
    ch.schema_id = c.U16();
    ch.topic = c.String();
    ch.message_encoding = c.String();
    ch.metadata = c.Map();
    return ch;
  }

  /** The records of one decompressed chunk at file offset `at`. */
  void ReadChunkRecords(std::string_view records, size_t at, uint64_t start_time, uint64_t end_time) {
    for (size_t k = 0; k < records.size();) {
      auto [op, body, next] = RecordAt(records, k, at, "chunk");
      Cursor c(body, name_ + ": byte " + std::to_string(at) + ": a record in the chunk");
      if (op == kSchema) {
        AddSchema(ParseSchema(c), at);
      } else if (op == kChannel) {
        AddChannel(ParseChannel(c), at);
      } else if (op == kMessage) {
        Message m;
        m.channel_id = c.U16();
        m.sequence = c.U32();
        m.log_time = c.U64();
        m.publish_time = c.U64();
        m.data = std::string(c.Rest());
        if (file_.channels.count(m.channel_id) == 0) {
          Fail(at, "a message on channel " + std::to_string(m.channel_id) + ", which comes nowhere before it");
        }
        if (m.log_time < start_time || m.log_time > end_time) {
          Fail(at, "a message's log time is outside its chunk's time range");
        }
        file_.messages.push_back(std::move(m));
      } else {
        Fail(at, "record 0x" + Hex(op).substr(6) + " inside a chunk (only schemas, channels and messages belong there)");
      }
      k = next;
    }
  }

  /** The data section, checked record by record; returns where it ends (after the data end). */
  size_t ReadData(bool closed) {
    size_t at = sizeof kMagic;
    bool header = false;
    for (;;) {
      if (!closed && unfinished_ok_ && header && !Fits(at)) return std::string_view::npos;
      if (at == bytes_.size() || (!closed && bytes_.size() - at < 9)) {
        Fail(at, "unfinished: the data section has no end (the file was cut, or its writer was stopped before it "
                 "closed it)");
      }
      auto [op, body, next] = RecordAt(bytes_, at, 0, "file");
      Cursor c(body, name_ + ": byte " + std::to_string(at));
      if (!header) {
        if (op != kHeader) Fail(at, "the first record is not the header");
        file_.profile = c.String();
        file_.library = c.String();
        header = true;
      } else if (op == kHeader) {
        Fail(at, "a second header");
      } else if (op == kSchema) {
        AddSchema(ParseSchema(c), at);
      } else if (op == kChannel) {
        AddChannel(ParseChannel(c), at);
      } else if (op == kMessage) {
        Fail(at, "a message outside any chunk (this reader reads chunked files)");
      } else if (op == kChunk) {
        ChunkSeen seen{at, next - at, c.U64(), c.U64(), 0, c.U64()};
        const uint32_t crc = c.U32();
        const std::string compression = c.String();
        const uint64_t size = c.U64();
        const std::string_view records = c.Take(size);
        seen.compressed_size = size;
        std::string plain;
        if (compression.empty()) {
          plain = std::string(records);
        } else if (compression == "zstd") {
          // the frame says what it holds: nothing is allocated on a size the frame does not confirm
          const unsigned long long framed = ZSTD_getFrameContentSize(records.data(), records.size());
          if (framed != seen.uncompressed_size) {
            Fail(at, "a chunk's zstd frame does not hold the " + std::to_string(seen.uncompressed_size) +
                         " bytes the chunk claims");
          }
          plain.resize(seen.uncompressed_size);
          const size_t n = ZSTD_decompress(plain.data(), plain.size(), records.data(), records.size());
          if (ZSTD_isError(n)) Fail(at, std::string("a chunk does not decompress (zstd: ") + ZSTD_getErrorName(n) + ")");
          plain.resize(n);
        } else {
          Fail(at, "a chunk compressed with '" + compression + "' (this reader reads zstd and uncompressed chunks)");
        }
        if (plain.size() != seen.uncompressed_size) {
          Fail(at, "a chunk decompresses to " + std::to_string(plain.size()) + " bytes, not the " +
                       std::to_string(seen.uncompressed_size) + " it claims");
        }
        if (crc != 0 && Crc(plain) != crc) {
          Fail(at, "a chunk's CRC does not match its records (" + Hex(Crc(plain)) + ", recorded " + Hex(crc) + ")");
        }
        ReadChunkRecords(plain, at, seen.start_time, seen.end_time);
        chunks_.push_back(seen);
      } else if (op == kMessageIndex) {
        c.U16();
        if (c.U32() % 16 != 0) Fail(at, "a message index whose entries are not 16 bytes each");
      } else if (op == kMetadata) {
        Metadata m;
        m.name = c.String();
        m.entries = c.Map();
        metadata_at_.insert(at);
        file_.metadata.push_back(std::move(m));
      } else if (op == kDataEnd) {
        const uint32_t crc = c.U32();
        if (crc != 0 && Crc(bytes_.substr(0, at)) != crc) {
          Fail(at, "the data section's CRC does not match (" + Hex(Crc(bytes_.substr(0, at))) + ", recorded " + Hex(crc) +
                       "): the file was changed after it was written");
        }
        return next;
      } else if (op == kFooter) {
        Fail(at, "a footer before the data end");
      }  // other records (attachments, unknown opcodes) are skipped, as the specification says
      at = next;
    }
  }

  void ReadSummary(size_t data_end) {
    const size_t footer_at = bytes_.size() - sizeof kMagic - kFooterRecord;
    Cursor f(bytes_.substr(footer_at + 1, 8 + 20), name_ + ": the footer");
    if (f.U64() != 20) Fail(footer_at, "the footer's length is not 20");
    const uint64_t summary_start = f.U64();
    const uint64_t offsets_start = f.U64();
    const uint32_t crc = f.U32();
    if (summary_start == 0) {
      if (data_end != footer_at) Fail(data_end, "bytes between the data end and the footer, and no summary");
      return;  // a valid file without a summary: nothing more to check against
    }
    if (summary_start != data_end) {
      Fail(data_end, "the summary does not start where the data section ends (footer says " +
                         std::to_string(summary_start) + ")");
    }
    const uint64_t summary_end = offsets_start == 0 ? footer_at : offsets_start;
    if (summary_end < summary_start || summary_end > footer_at) Fail(footer_at, "the footer's summary offsets are out of range");
    if (crc != 0) {
      const std::string_view covered = bytes_.substr(summary_start, footer_at + 1 + 8 + 16 - summary_start);
      if (Crc(covered) != crc) {
        Fail(summary_start, "the summary's CRC does not match (" + Hex(Crc(covered)) + ", recorded " + Hex(crc) + ")");
      }
    }
    const std::string_view summary = bytes_.substr(0, summary_end);
    bool have_stats = false;
    std::set<uint64_t> indexed_chunks;
    for (size_t at = summary_start; at < summary_end;) {
      auto [op, body, next] = RecordAt(summary, at, 0, "summary");
      Cursor c(body, name_ + ": byte " + std::to_string(at));
      if (op == kSchema) {
        const Schema s = ParseSchema(c);
        auto it = file_.schemas.find(s.id);
        if (it == file_.schemas.end() || it->second.data != s.data || it->second.name != s.name) {
          Fail(at, "the summary's schema " + std::to_string(s.id) + " is not the data section's");
        }
      } else if (op == kChannel) {
        const Channel ch = ParseChannel(c);
        auto it = file_.channels.find(ch.id);
        if (it == file_.channels.end() || it->second.topic != ch.topic || it->second.schema_id != ch.schema_id) {
          Fail(at, "the summary's channel " + std::to_string(ch.id) + " is not the data section's");
        }
      } else if (op == kStatistics) {
        Statistics& s = file_.statistics;
        s.message_count = c.U64();
        s.schema_count = c.U16();
        s.channel_count = c.U32();
        s.attachment_count = c.U32();
        s.metadata_count = c.U32();
        s.chunk_count = c.U32();
        s.message_start_time = c.U64();
        s.message_end_time = c.U64();
        Cursor counts(c.Take(c.U32()), name_ + ": statistics");
        while (!counts.done()) {
          const uint16_t ch = counts.U16();
          s.channel_message_counts[ch] = counts.U64();
        }
        have_stats = true;
      } else if (op == kChunkIndex) {
        ChunkSeen ci{0, 0, c.U64(), c.U64(), 0, 0};
        ci.offset = c.U64();
        ci.length = c.U64();
        c.Take(c.U32());  // message index offsets
        c.U64();          // message index length
        c.String();       // compression
        ci.compressed_size = c.U64();
        ci.uncompressed_size = c.U64();
        bool found = false;
        for (const ChunkSeen& s : chunks_) {
          found = found || (s.offset == ci.offset && s.length == ci.length && s.compressed_size == ci.compressed_size &&
                            s.uncompressed_size == ci.uncompressed_size && s.start_time == ci.start_time &&
                            s.end_time == ci.end_time);
        }
        if (!found) Fail(at, "a chunk index points at no chunk of the data section (offset " + std::to_string(ci.offset) + ")");
        indexed_chunks.insert(ci.offset);
      } else if (op == kMetadataIndex) {
        const uint64_t offset = c.U64();
        if (metadata_at_.count(offset) == 0) Fail(at, "a metadata index points at no metadata record");
      }
      at = next;
    }
    if (indexed_chunks.size() != chunks_.size()) {
      Fail(summary_start, std::to_string(chunks_.size() - indexed_chunks.size()) + " chunks of the data section have no chunk index");
    }
    if (have_stats) {
      const Statistics& s = file_.statistics;
      std::map<uint16_t, uint64_t> counted;
      for (const Message& m : file_.messages) ++counted[m.channel_id];
      if (s.message_count != file_.messages.size() || s.chunk_count != chunks_.size() ||
          s.channel_count != file_.channels.size() || s.schema_count != file_.schemas.size() ||
          s.metadata_count != file_.metadata.size() || s.channel_message_counts != counted) {
        Fail(summary_start, "the statistics do not count what the data section holds (" +
                                std::to_string(s.message_count) + " messages recorded, " +
                                std::to_string(file_.messages.size()) + " found)");
      }
    }
    for (size_t at = summary_end; at < footer_at;) {
      auto [op, body, next] = RecordAt(bytes_.substr(0, footer_at), at, 0, "summary offsets");
      if (op != kSummaryOffset) Fail(at, "a record other than a summary offset among the summary offsets");
      Cursor c(body, name_ + ": byte " + std::to_string(at));
      const uint8_t group = c.U8();
      const uint64_t start = c.U64();
      const uint64_t length = c.U64();
      if (start < summary_start || start + length > summary_end) Fail(at, "a summary offset points outside the summary");
      for (size_t g = start; g < start + length;) {
        auto [gop, gbody, gnext] = RecordAt(summary, g, 0, "summary");
        if (gop != group) Fail(at, "a summary offset's group holds a record of another kind");
        g = gnext;
      }
      at = next;
    }
    file_.chunk_count = chunks_.size();
  }

  std::string_view bytes_;
  std::string name_;
  bool unfinished_ok_;
  File file_;
  std::vector<ChunkSeen> chunks_;
  std::set<uint64_t> metadata_at_;
};

}  // namespace

File ReadBytes(std::string_view bytes, const std::string& name, bool unfinished_ok) {
  return FileReader(bytes, name, unfinished_ok).Read();
}

File ReadFile(const std::string& path, bool unfinished_ok) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the MCAP file");
  std::ostringstream all;
  all << in.rdbuf();
  return ReadBytes(all.str(), path, unfinished_ok);
}

}  // namespace groundcell::mcap
