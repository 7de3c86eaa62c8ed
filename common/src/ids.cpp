#include "groundcell/ids.hpp"

#include <openssl/evp.h>

#include <cstdio>

#include "groundcell/error.hpp"

namespace groundcell {

std::string HexU64(uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

uint64_t ParseHexU64(std::string_view text) {
  std::string_view t = text;
  if (t.size() > 2 && t[0] == '0' && (t[1] == 'x' || t[1] == 'X')) t.remove_prefix(2);
  // exactly 16 digits, as HexU64 writes them: a truncated ID must not parse as another one
  if (t.size() != 16) throw Error("not a 64-bit hex ID (16 hex digits): '" + std::string(text) + "'");
  uint64_t v = 0;
  for (char c : t) {
    int d = 0;
    if (c >= '0' && c <= '9') {
      d = c - '0';
    } else if (c >= 'a' && c <= 'f') {
      d = c - 'a' + 10;
    } else if (c >= 'A' && c <= 'F') {
      d = c - 'A' + 10;
    } else {
      throw Error("not a 64-bit hex ID: '" + std::string(text) + "'");
    }
    v = (v << 4) | static_cast<uint64_t>(d);
  }
  return v;
}

uint64_t DeriveRecordId(std::string_view kind, uint64_t parent, std::string_view content) {
  std::string buf(kind);
  buf.push_back('\0');
  for (int i = 0; i < 8; ++i) buf.push_back(static_cast<char>(parent >> (8 * i)));
  buf.append(content);
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(buf.data(), buf.size(), digest, &len, EVP_sha256(), nullptr);
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | digest[i];
  return v == 0 ? 1 : v;
}

ServiceKey ServiceKeyOf(std::string_view service) {
  uint64_t h = 14695981039346656037ULL;  // FNV-1a 64 offset basis (0xcbf29ce484222325)
  for (unsigned char c : service) h = (h ^ c) * 1099511628211ULL;
  return ServiceKey(h == 0 ? 1 : h);
}

}  // namespace groundcell
