// Strict YAML loading into plain config structs: an unknown key, a duplicate key, a missing
// required key, a wrong type or a number without its unit is a ConfigError naming the file,
// the line and the key path. Nothing half-loaded escapes: loaders fill a local struct and
// return it only when every key was read and validated.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "groundcell/error.hpp"
#include "groundcell/units.hpp"

namespace groundcell {

/** Parses a YAML file; a syntax error is a ConfigError at its line. */
YAML::Node LoadYamlFile(const std::string& path);

/** One YAML mapping being read; remembers which keys were read so Finish() can reject the rest. */
class YamlMap {
 public:
  YamlMap(const YAML::Node& node, std::string file, std::string path);

  bool Has(std::string_view key) const;
  /** True when the key is present with the value null (`~` or `null`); marks it read. */
  bool IsNull(std::string_view key);
  std::string String(std::string_view key);
  std::optional<std::string> OptString(std::string_view key);
  double Number(std::string_view key);
  std::optional<double> OptNumber(std::string_view key);
  int64_t Int(std::string_view key);
  std::optional<int64_t> OptInt(std::string_view key);
  bool Bool(std::string_view key);
  std::optional<bool> OptBool(std::string_view key);
  std::vector<std::string> StringList(std::string_view key);
  std::vector<double> NumberList(std::string_view key);

  /**
   * A quantity of dimension `dim`, returned in SI units (metre, radian, second, newton).
   * Accepted: "15 mm" or "0.3 s" (any unit of the dimension); a bare number only when the key
   * names its unit by suffix (_m, _mm, _cm, _s, _ms, _deg, _rad, _n) or `bare_unit` is given.
   * Otherwise a bare number is "missing unit".
   */
  double Quantity(std::string_view key, Dimension dim, std::optional<Unit> bare_unit = std::nullopt);
  std::optional<double> OptQuantity(std::string_view key, Dimension dim, std::optional<Unit> bare_unit = std::nullopt);
  /** Quantity() that must also be greater than zero. */
  double PositiveQuantity(std::string_view key, Dimension dim, std::optional<Unit> bare_unit = std::nullopt);

  YamlMap Map(std::string_view key);
  std::optional<YamlMap> OptMap(std::string_view key);
  /** A list of mappings; each element's path is key[i]. */
  std::vector<YamlMap> MapList(std::string_view key);
  /** A mapping used as a dictionary (keys are names, not fields): its keys in file order. */
  std::vector<std::string> Keys() const;

  /** Rejects every key that was not read. Call once all fields are read. */
  void Finish() const;

  [[noreturn]] void Fail(std::string_view key, const std::string& message) const;
  int Line() const;
  int LineOf(std::string_view key) const;
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

 private:
  YAML::Node Get(std::string_view key, bool required);
  std::string KeyPath(std::string_view key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string, std::less<>> read_;
};

}  // namespace groundcell
