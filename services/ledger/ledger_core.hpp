// Ledger logic without DDS: every record into an MCAP recording (groundcell/recording.hpp), and
// the running replay hash over everything recorded.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "groundcell/hashing.hpp"
#include "groundcell/recording.hpp"

namespace groundcell::ledger {

class LedgerCore {
 public:
  /**
   * Records into `path` (created with its directory). A ledger never overwrites one before it:
   * when `path` exists (a ledger restarted in the same run), it records into the next free
   * segment, "ledger-1.mcap", "ledger-2.mcap", ... (LedgerSegments). Throws Error when it cannot.
   */
  explicit LedgerCore(const std::string& path);
  ~LedgerCore();  // closes the recording: summary, the replay hash as metadata "ledger", footer
  LedgerCore(const LedgerCore&) = delete;
  LedgerCore& operator=(const LedgerCore&) = delete;

  /** Declares a topic it will record (its channel is in the file from the start). */
  void AddTopic(const TopicSpec& topic, const idl::RecordTypeInfo& type);
  /**
   * Records one sample of an added topic: `cdr` as it was received (empty: serialized here),
   * received and published at the given wall-clock times.
   */
  void Record(std::string_view topic, const idl::RecordTypeInfo& type, const void* sample, int64_t received_wall_ns,
              int64_t source_wall_ns, std::string_view cdr = {});
  /** Writes out what is held in memory once its oldest record is `age_ns` old (see the node). */
  void FlushIfOlder(int64_t now_wall_ns, int64_t age_ns) { rec_.FlushIfOlder(now_wall_ns, age_ns); }
  /** Closes the recording now (the destructor does it too); Error on a write failure. */
  void Close();

  size_t count() const { return hasher_.count(); }
  std::string replay_hash() const { return hasher_.Hex(); }
  const std::string& path() const { return rec_.path(); }

 private:
  RecordingWriter rec_;
  ReplayHasher hasher_;
  bool closed_ = false;
};

/** The ledger files of a run directory, in the order they were written (ledger.mcap first). */
std::vector<std::string> LedgerSegments(const std::string& run_dir);

/**
 * One record as a JSON line: topic, type, canonical hash, received time and the record's JSON
 * view (what the ledger wrote before it wrote MCAP; `groundcell echo FILE --jsonl` prints it).
 */
std::string LedgerLine(std::string_view topic, const idl::RecordTypeInfo& type, const void* sample,
                       int64_t received_wall_ns);

}  // namespace groundcell::ledger
