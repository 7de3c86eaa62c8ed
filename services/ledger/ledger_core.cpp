#include "ledger_core.hpp"

#include <filesystem>

#include "groundcell/cdr.hpp"
#include "groundcell/error.hpp"

namespace groundcell::ledger {

namespace {

/** Segment `n` of a ledger at `path`: the path itself for 0, else "ledger-N.mcap" beside it. */
std::string Segment(const std::string& path, int n) {
  if (n == 0) return path;
  const std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + "-" + std::to_string(n) + p.extension().string())).string();
}

std::string FreeSegment(const std::string& path) {
  int n = 0;
  while (std::filesystem::exists(Segment(path, n))) ++n;
  return Segment(path, n);
}

}  // namespace

std::string LedgerLine(std::string_view topic, const idl::RecordTypeInfo& type, const void* sample,
                       int64_t received_wall_ns) {
  nlohmann::ordered_json j;
  j["topic"] = std::string(topic);
  j["type"] = type.name;
  j["hash"] = CanonicalRecordHash(type, sample);
  j["received_wall_ns"] = received_wall_ns;
  j["record"] = type.to_json(sample, false);
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

LedgerCore::LedgerCore(const std::string& path) : rec_(FreeSegment(path)) {}

LedgerCore::~LedgerCore() {
  try {
    Close();
  } catch (const Error&) {
    // the destructor cannot report it; Close() called first does
  }
}

void LedgerCore::AddTopic(const TopicSpec& topic, const idl::RecordTypeInfo& type) { rec_.AddTopic(topic, type); }

void LedgerCore::Record(std::string_view topic, const idl::RecordTypeInfo& type, const void* sample,
                        int64_t received_wall_ns, int64_t source_wall_ns, std::string_view cdr) {
  GC_DEMAND(!closed_);
  if (cdr.empty()) {
    const std::string bytes = SerializeCdr(type, sample);
    rec_.Write(topic, bytes, received_wall_ns, source_wall_ns);
  } else {
    rec_.Write(topic, cdr, received_wall_ns, source_wall_ns);
  }
  hasher_.Add(topic, CanonicalRecordHash(type, sample));
}

void LedgerCore::Close() {
  if (closed_) return;
  closed_ = true;
  rec_.Close({{"ledger", {{"records", std::to_string(hasher_.count())}, {"replay_hash", hasher_.Hex()}}}});
}

std::vector<std::string> LedgerSegments(const std::string& run_dir) {
  std::vector<std::string> out;
  for (int n = 0; std::filesystem::exists(Segment(run_dir + "/ledger.mcap", n)); ++n) out.push_back(Segment(run_dir + "/ledger.mcap", n));
  return out;
}

}  // namespace groundcell::ledger
