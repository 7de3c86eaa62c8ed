#include "ledger_core.hpp"

#include <filesystem>

#include "groundcell/cdr.hpp"
#include "groundcell/error.hpp"

namespace groundcell::ledger {

namespace {

std::string FreeSegment(const std::string& path) {
  if (!std::filesystem::exists(path)) return path;
  const std::filesystem::path p(path);
  for (int n = 1;; ++n) {
    const std::string next = (p.parent_path() / (p.stem().string() + "-" + std::to_string(n) + p.extension().string())).string();
    if (!std::filesystem::exists(next)) return next;
  }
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
  const std::string first = run_dir + "/ledger.mcap";
  if (!std::filesystem::exists(first)) return out;
  out.push_back(first);
  for (int n = 1;; ++n) {
    const std::string next = run_dir + "/ledger-" + std::to_string(n) + ".mcap";
    if (!std::filesystem::exists(next)) return out;
    out.push_back(next);
  }
}

}  // namespace groundcell::ledger
