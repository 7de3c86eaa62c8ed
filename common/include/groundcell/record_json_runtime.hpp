// Helpers used by the code that tools/codegen/gcidl.py generates from idl/: strict JSON reading,
// enum names and the deterministic test-value filler shared by the Fast DDS and Cyclone mappings.
#pragma once

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

namespace groundcell::idl {

/** Thrown when JSON does not match a record type; what() names the field path. */
class RecordJsonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <size_t N>
std::string_view EnumName(const std::array<std::string_view, N>& names, uint32_t v) {
  return v < N ? names[v] : std::string_view("invalid");
}

inline void RequireObject(const nlohmann::json& j, const std::string& path,
                          const std::vector<std::string_view>& fields) {
  if (!j.is_object()) throw RecordJsonError(path + ": expected an object");
  for (const auto& [key, value] : j.items()) {
    bool known = false;
    for (std::string_view f : fields) known = known || key == f;
    if (!known) throw RecordJsonError(path + ": unknown field '" + key + "'");
  }
  for (std::string_view f : fields) {
    if (!j.contains(std::string(f))) throw RecordJsonError(path + ": missing field '" + std::string(f) + "'");
  }
}

inline void RequireArray(const nlohmann::json& j, const std::string& path, size_t bound, bool exact) {
  if (!j.is_array()) throw RecordJsonError(path + ": expected an array");
  if (exact ? j.size() != bound : j.size() > bound) {
    throw RecordJsonError(path + ": " + std::to_string(j.size()) + " elements, " + (exact ? "expected " : "bound is ") +
                          std::to_string(bound));
  }
}

template <class T>
T ReadPrim(const nlohmann::json& j, const std::string& path) {
  if constexpr (std::is_same_v<T, bool>) {
    if (!j.is_boolean()) throw RecordJsonError(path + ": expected true or false");
    return j.get<bool>();
  } else if constexpr (std::is_floating_point_v<T>) {
    if (j.is_null()) return std::numeric_limits<T>::quiet_NaN();  // JSON has no NaN; ToJson writes null
    if (!j.is_number()) throw RecordJsonError(path + ": expected a number");
    return j.get<T>();
  } else {
    if (!j.is_number_integer()) throw RecordJsonError(path + ": expected an integer");
    if (j.is_number_unsigned()) {
      const auto v = j.get<uint64_t>();
      if (v > static_cast<uint64_t>(std::numeric_limits<T>::max())) throw RecordJsonError(path + ": out of range");
      return static_cast<T>(v);
    }
    const auto v = j.get<int64_t>();
    if (v < static_cast<int64_t>(std::numeric_limits<T>::min()) ||
        (v > 0 && static_cast<uint64_t>(v) > static_cast<uint64_t>(std::numeric_limits<T>::max()))) {
      throw RecordJsonError(path + ": out of range");
    }
    return static_cast<T>(v);
  }
}

inline std::string ReadString(const nlohmann::json& j, const std::string& path, size_t bound) {
  if (!j.is_string()) throw RecordJsonError(path + ": expected a string");
  std::string s = j.get<std::string>();
  if (bound > 0 && s.size() > bound) {
    throw RecordJsonError(path + ": " + std::to_string(s.size()) + " bytes, bound is " + std::to_string(bound));
  }
  return s;
}

template <size_t N>
uint32_t ReadEnum(const nlohmann::json& j, const std::string& path, const std::array<std::string_view, N>& names) {
  if (!j.is_string()) throw RecordJsonError(path + ": expected an enumerator name");
  const std::string s = j.get<std::string>();
  for (size_t i = 0; i < N; ++i) {
    if (names[i] == s) return static_cast<uint32_t>(i);
  }
  throw RecordJsonError(path + ": unknown value '" + s + "'");
}

// ---- deterministic filler: a value per (field path, seed), the same in both vendor mappings

inline uint64_t Mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

inline uint64_t PathHash(const std::string& path, uint64_t seed) {
  uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : path) h = (h ^ c) * 1099511628211ULL;
  return Mix64(h ^ Mix64(seed));
}

template <class T>
T FillPrim(const std::string& path, uint64_t seed) {
  const uint64_t h = PathHash(path, seed);
  if constexpr (std::is_same_v<T, bool>) {
    return (h & 1U) != 0;
  } else if constexpr (std::is_floating_point_v<T>) {
    // exactly representable in float and double
    return static_cast<T>(static_cast<int64_t>(h % 200001) - 100000) / static_cast<T>(64);
  } else if constexpr (std::is_signed_v<T>) {
    const auto span = static_cast<uint64_t>(std::numeric_limits<T>::max());
    return static_cast<T>(static_cast<int64_t>(h % span) - static_cast<int64_t>(span / 2));
  } else {
    return static_cast<T>(h);
  }
}

inline std::string FillString(const std::string& path, uint64_t seed, size_t bound) {
  static constexpr std::string_view kAlphabet = "abcdefghijklmnopqrstuvwxyz0123456789-_.";
  uint64_t h = PathHash(path, seed);
  const size_t len = 1 + static_cast<size_t>(h % (bound < 24 ? bound : 24));
  std::string s;
  for (size_t i = 0; i < len; ++i) {
    h = Mix64(h);
    s.push_back(kAlphabet[h % kAlphabet.size()]);
  }
  return s;
}

inline uint32_t FillIndex(const std::string& path, uint64_t seed, uint32_t count) {
  return static_cast<uint32_t>(PathHash(path, seed) % count);
}

inline uint32_t FillLength(const std::string& path, uint64_t seed, uint32_t bound) {
  return 1 + static_cast<uint32_t>(PathHash(path, seed) % (bound < 3 ? bound : 3));
}

inline constexpr uint64_t kKeySeed = 1469598103934665603ULL;
inline uint64_t KeyMix(uint64_t h, uint64_t v) { return Mix64(h ^ v); }

// --- compact JSON written directly (AppendJson): the bytes nlohmann::json's dump() gives for
// ToJson's value (sorted keys, no spaces, invalid UTF-8 replaced), without building that value

inline void AppendJsonKey(std::string& out, bool& first, std::string_view key) {
  if (!first) out += ',';
  first = false;
  out += '"';
  out += key;
  out += "\":";
}

inline void AppendJsonString(std::string& out, std::string_view s) {
  bool plain = true;
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c > 0x7e || c == '"' || c == '\\') {
      plain = false;
      break;
    }
  }
  if (plain) {
    out += '"';
    out += s;
    out += '"';
    return;
  }
  // escapes, UTF-8 and its replacement exactly as dump() writes them
  out += nlohmann::json(std::string(s)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}
inline void AppendJsonString(std::string& out, const std::string& s) { AppendJsonString(out, std::string_view(s)); }
template <class S>
void AppendJsonString(std::string& out, const S& fixed) {  // eprosima::fastrtps::fixed_string<N>
  AppendJsonString(out, std::string_view(fixed.c_str(), fixed.size()));
}

template <class T>
void AppendJsonPrim(std::string& out, T v) {
  if constexpr (std::is_same_v<T, bool>) {
    out += v ? "true" : "false";
  } else if constexpr (std::is_floating_point_v<T>) {
    const double d = static_cast<double>(v);
    if (!std::isfinite(d)) {
      out += "null";
      return;
    }
    char buf[64];
    char* end = nlohmann::detail::to_chars(buf, buf + sizeof(buf), d);
    out.append(buf, static_cast<size_t>(end - buf));
  } else {
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof(buf), v);
    out.append(buf, static_cast<size_t>(r.ptr - buf));
  }
}

}  // namespace groundcell::idl
