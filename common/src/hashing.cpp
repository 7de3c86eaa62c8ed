#include "groundcell/hashing.hpp"

#include <openssl/evp.h>

#include <cstdio>

namespace groundcell {

std::string Sha256Hex(std::string_view bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(bytes.data(), bytes.size(), digest, &len, EVP_sha256(), nullptr);
  std::string out;
  out.reserve(2 * len);
  char buf[3];
  for (unsigned int i = 0; i < len; ++i) {
    std::snprintf(buf, sizeof buf, "%02x", digest[i]);
    out += buf;
  }
  return out;
}

std::string CanonicalDump(const nlohmann::json& j) {
  // nlohmann::json objects are std::map-backed: keys come out sorted.
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string CanonicalRecordHash(const idl::RecordTypeInfo& type, const void* record) {
  return Sha256Hex(CanonicalDump(type.to_json(record, true)));
}

void ReplayHasher::Add(std::string_view topic, std::string_view record_hash) {
  std::string buf = state_;
  buf += '\n';
  buf += topic;
  buf += '\n';
  buf += record_hash;
  state_ = Sha256Hex(buf);
  ++count_;
}

std::string ReplayHasher::Hex() const { return state_; }

}  // namespace groundcell
