// A groundcell recording: records of the mesh's topics in an MCAP file, as standard tools read
// it (Foxglove, the mcap CLI, rosbag2's MCAP storage). One channel per topic (metadata: the
// record type and the topic's QoS profile), one schema per record type (its DDS name, encoding
// "omgidl", the data the whole IDL text: idl_text.hpp), every message the record's CDR bytes
// (encoding "cdr": encapsulation header, then XCDR1), log time when it was received, publish
// time the writer's source timestamp. The ledger writes one per run; `groundcell record` writes
// one of any topics.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "gc_records_fast.hpp"
#include "groundcell/mcap.hpp"
#include "groundcell/topics.hpp"

namespace groundcell {

class RecordingWriter {
 public:
  /** Creates `path` (and its directory). Throws Error when it cannot. */
  explicit RecordingWriter(const std::string& path, size_t chunk_bytes = 512 * 1024);
  ~RecordingWriter();  // closes the file (Close() first to see a failure)

  /** Declares a topic's channel (and its type's schema, once). Idempotent. */
  void AddTopic(const TopicSpec& topic, const idl::RecordTypeInfo& type);
  /** One record of an added topic: its CDR bytes (SerializeCdr, or as received). */
  void Write(std::string_view topic, std::string_view cdr, int64_t log_wall_ns, int64_t publish_wall_ns);
  /** Writes the open chunk out when its first record is older than `age_ns` (durability). */
  void FlushIfOlder(int64_t now_wall_ns, int64_t age_ns);
  void Flush();
  /** Writes `metadata` records, then the summary and footer. */
  void Close(const std::vector<mcap::Metadata>& metadata = {});

  uint64_t count() const;
  const std::string& path() const;

 private:
  std::unique_ptr<mcap::Writer> writer_;
  std::map<std::string, uint16_t, std::less<>> schemas_;   // DDS type name -> schema id
  struct Chan {
    uint16_t id;
    uint32_t sequence;
  };
  std::map<std::string, Chan, std::less<>> channels_;    // topic -> channel
  int64_t oldest_unflushed_ns_ = 0;
};

/** One message of a recording, with the record type its channel carries. */
struct RecordedMessage {
  std::string topic;
  const idl::RecordTypeInfo* type = nullptr;
  uint32_t sequence = 0;
  int64_t log_wall_ns = 0;
  int64_t publish_wall_ns = 0;
  std::string cdr;
};

struct Recording {
  std::vector<RecordedMessage> messages;  // in the order they were recorded
  std::vector<mcap::Metadata> metadata;
  std::map<std::string, std::string> channel_types;  // topic -> record type, every channel
};

/**
 * Reads a recording (mcap::ReadFile's checks) and checks that every channel is a groundcell
 * topic of a known record type, in CDR, whose schema is this build's IDL text: a recording made
 * with another record contract is refused (naming the type), never decoded wrongly. Throws Error.
 */
Recording ReadRecording(const std::string& path);

/** The same checks, of a file already read (mcap::ReadFile; `name` is used in the messages). */
Recording RecordingOf(const mcap::File& file, const std::string& name);

/** Decodes a message into `sample` (created by m.type->create()). Throws Error naming the message. */
void DecodeRecord(const RecordedMessage& m, void* sample);

/** The record a message holds, as the record's JSON view (canonical: the replay hash's view). */
nlohmann::json RecordJson(const RecordedMessage& m, bool canonical = false);

}  // namespace groundcell
