#include "ledger_core.hpp"

#include <filesystem>

#include "groundcell/error.hpp"

namespace groundcell::ledger {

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

LedgerCore::LedgerCore(const std::string& path) {
  const auto dir = std::filesystem::path(path).parent_path();
  if (!dir.empty()) {
    std::error_code ec;  // not filesystem_error: the contract is groundcell::Error
    std::filesystem::create_directories(dir, ec);
    if (ec) throw Error(path + ": cannot create the ledger directory (" + ec.message() + ")");
  }
  file_ = std::fopen(path.c_str(), "a");
  if (file_ == nullptr) throw Error(path + ": cannot open the ledger for appending");
}

LedgerCore::~LedgerCore() {
  if (file_ != nullptr) std::fclose(file_);
}

void LedgerCore::Record(std::string_view topic, const idl::RecordTypeInfo& type, const void* sample,
                        int64_t received_wall_ns) {
  const std::string line = LedgerLine(topic, type, sample, received_wall_ns);
  std::fputs(line.c_str(), file_);
  std::fputc('\n', file_);
  std::fflush(file_);
  hasher_.Add(topic, CanonicalRecordHash(type, sample));
}

}  // namespace groundcell::ledger
