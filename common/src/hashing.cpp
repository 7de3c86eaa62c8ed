#include "groundcell/hashing.hpp"

#include <openssl/evp.h>

#include <cstdio>

namespace groundcell {

std::string Sha256Hex(std::string_view bytes) {
  // fetched once: an implicit fetch by name on every digest costs as much as hashing a kilobyte
  static EVP_MD* const kSha256 = EVP_MD_fetch(nullptr, "SHA256", nullptr);
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(bytes.data(), bytes.size(), digest, &len, kSha256 != nullptr ? kSha256 : EVP_sha256(), nullptr);
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out(2 * len, '0');
  for (unsigned int i = 0; i < len; ++i) {
    out[2 * i] = kHex[digest[i] >> 4];
    out[2 * i + 1] = kHex[digest[i] & 0xf];
  }
  return out;
}

std::string CanonicalDump(const nlohmann::json& j) {
  // nlohmann::json objects are std::map-backed: keys come out sorted.
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string CanonicalRecordHash(const idl::RecordTypeInfo& type, const void* record) {
  std::string json;
  type.append_json(record, /*canonical=*/true, json);
  return Sha256Hex(json);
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
