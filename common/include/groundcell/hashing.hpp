// Canonical record hashing for replay: SHA-256 over the record's canonical JSON (sorted keys,
// wall-clock fields left out), so the same inputs give the same hash on every run.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "gc_records_fast.hpp"

namespace groundcell {

/** Lowercase hex SHA-256 of bytes (OpenSSL). */
std::string Sha256Hex(std::string_view bytes);

/** Compact JSON with sorted keys; invalid UTF-8 in strings is replaced, never thrown on. */
std::string CanonicalDump(const nlohmann::json& j);

/** SHA-256 of the canonical JSON of any generated record type. */
template <class T>
std::string CanonicalRecordHash(const T& record) {
  std::string json;  // CanonicalDump(idl::ToJson(record, true)), written directly
  idl::AppendJson(record, /*canonical=*/true, json);
  return Sha256Hex(json);
}

/** Same, for a record known only through its type registry entry. */
std::string CanonicalRecordHash(const idl::RecordTypeInfo& type, const void* record);

/** Running hash over a sequence of canonical record hashes (a run's replay hash). */
class ReplayHasher {
 public:
  void Add(std::string_view topic, std::string_view record_hash);
  std::string Hex() const;
  size_t count() const { return count_; }

 private:
  std::string state_ = Sha256Hex("");
  size_t count_ = 0;
};

}  // namespace groundcell
