// Ledger logic without DDS: one JSON line per record (topic, type, canonical hash, record), and
// the running replay hash over everything recorded.
#pragma once

#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "groundcell/hashing.hpp"

namespace groundcell::ledger {

class LedgerCore {
 public:
  /** Appends to `path` (created with its directory). Throws Error when it cannot be opened. */
  explicit LedgerCore(const std::string& path);
  ~LedgerCore();
  LedgerCore(const LedgerCore&) = delete;
  LedgerCore& operator=(const LedgerCore&) = delete;

  /** Records one sample; the line is flushed before this returns. */
  void Record(std::string_view topic, const idl::RecordTypeInfo& type, const void* sample, int64_t received_wall_ns);

  size_t count() const { return hasher_.count(); }
  std::string replay_hash() const { return hasher_.Hex(); }

 private:
  std::FILE* file_ = nullptr;
  ReplayHasher hasher_;
};

/** One ledger line as written by Record(). */
std::string LedgerLine(std::string_view topic, const idl::RecordTypeInfo& type, const void* sample,
                       int64_t received_wall_ns);

}  // namespace groundcell::ledger
