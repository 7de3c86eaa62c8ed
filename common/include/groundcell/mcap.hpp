// MCAP files (https://mcap.dev/spec, major version 0), written and read from the specification:
// no MCAP library is packaged for Debian 12. The writer puts messages in zstd-compressed chunks,
// each followed by its message indexes, and closes the file with the summary (schemas,
// channels, statistics, metadata and chunk indexes), the summary offsets and a footer whose CRC
// covers them, so that a reader can seek. The reader checks all of it and never reads a damaged
// or unfinished file as valid.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace groundcell::mcap {

struct Schema {
  uint16_t id = 0;
  std::string name;
  std::string encoding;  // "omgidl": the IDL text
  std::string data;
};

struct Channel {
  uint16_t id = 0;
  uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;  // "cdr"
  std::map<std::string, std::string> metadata;
};

struct Message {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time = 0;      // ns since the Unix epoch: when the recorder received it
  uint64_t publish_time = 0;  // ns since the Unix epoch: the writer's source timestamp
  std::string data;
};

struct Metadata {
  std::string name;
  std::map<std::string, std::string> entries;
};

struct Statistics {
  uint64_t message_count = 0;
  uint16_t schema_count = 0;
  uint32_t channel_count = 0;
  uint32_t attachment_count = 0;
  uint32_t metadata_count = 0;
  uint32_t chunk_count = 0;
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  std::map<uint16_t, uint64_t> channel_message_counts;
};

struct WriterOptions {
  std::string profile;           // the header's profile ("" : none of the well-known ones)
  std::string library = "groundcell";
  size_t chunk_bytes = 512 * 1024;  // a chunk is closed once its records reach this size
};

/**
 * Writes one MCAP file. Records go to the file as each chunk closes (at chunk_bytes, or on
 * Flush()); Close() writes the summary and footer. A file whose writer never closed it (killed)
 * has no footer: ReadFile reports it as unfinished.
 */
class Writer {
 public:
  /** Creates (or truncates) `path`. Throws Error when it cannot. */
  Writer(const std::string& path, WriterOptions options = {});
  ~Writer();  // Close()s, swallowing errors (call Close() to see them)
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /** A schema, written once; ids start at 1. */
  uint16_t AddSchema(std::string_view name, std::string_view encoding, std::string_view data);
  /** A channel on a schema AddSchema returned; ids start at 0. */
  uint16_t AddChannel(std::string_view topic, uint16_t schema_id, std::string_view message_encoding,
                      const std::map<std::string, std::string>& metadata = {});
  /** A metadata record (indexed in the summary). */
  void AddMetadata(const Metadata& metadata);
  /** A message on a channel AddChannel returned. */
  void Write(const Message& message);
  /** Closes the open chunk and writes it and its indexes to the file (flushed). */
  void Flush();
  /** Data end, summary, summary offsets, footer, magic. Throws Error on a write failure. */
  void Close();

  const Statistics& statistics() const { return stats_; }
  const std::string& path() const { return path_; }

 private:
  struct ChunkIndex {
    uint64_t start_time, end_time, offset, length, message_index_length, compressed_size, uncompressed_size;
    std::map<uint16_t, uint64_t> message_index_offsets;
  };
  void Put(std::string_view bytes);  // to the file, through the data-section CRC

  std::string path_;
  WriterOptions options_;
  std::FILE* file_ = nullptr;
  uint64_t position_ = 0;
  uint32_t data_crc_ = 0;
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::vector<std::pair<uint64_t, uint64_t>> metadata_index_;  // offset, length
  std::vector<std::string> metadata_names_;
  std::vector<ChunkIndex> chunk_indexes_;
  Statistics stats_;
  // the open chunk
  std::string chunk_;
  uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> chunk_messages_;  // log time, offset
};

/** What ReadFile found: every record of a valid, finished file. */
struct File {
  std::string profile, library;
  std::map<uint16_t, Schema> schemas;
  std::map<uint16_t, Channel> channels;
  std::vector<Message> messages;  // in file order
  std::vector<Metadata> metadata;
  Statistics statistics;
  size_t chunk_count = 0;
  bool finished = true;  // false: read with unfinished_ok from a file without its end
};

/**
 * Reads and checks all of `path`: both magics, every record's opcode and length, every chunk
 * (decompressed, its CRC and size), the data-section CRC, the summary's CRC, that the summary's
 * schemas, channels, statistics and chunk indexes agree with the data, and the summary offsets.
 * Throws Error naming the file, the byte offset and what is wrong; a file without its footer is
 * reported as unfinished (the writer was stopped before Close()). With `unfinished_ok`, such a
 * file (no closing magic) is read up to its last whole record outside any damage, every chunk
 * still checked, and File::finished is false: what a killed recorder left, read knowingly.
 */
File ReadFile(const std::string& path, bool unfinished_ok = false);

/** The same, of bytes already in memory (`name` is used in the messages). */
File ReadBytes(std::string_view bytes, const std::string& name, bool unfinished_ok = false);

}  // namespace groundcell::mcap
