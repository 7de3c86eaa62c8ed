#include "groundcell/yaml_config.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace groundcell {

namespace {

int LineOfNode(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

const char* KindName(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "null";
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    default: return "nothing";
  }
}

struct Suffix {
  std::string_view suffix;
  Unit unit;
  double scale;  // to the unit
};
constexpr Suffix kSuffixes[] = {
    {"_mm", UNIT_MILLIMETRE, 1.0}, {"_cm", UNIT_CENTIMETRE, 1.0}, {"_ms", UNIT_SECOND, 0.001},
    {"_m", UNIT_METRE, 1.0},       {"_s", UNIT_SECOND, 1.0},      {"_deg", UNIT_DEGREE, 1.0},
    {"_rad", UNIT_RADIAN, 1.0},    {"_n", UNIT_NEWTON, 1.0},
};

const Suffix* SuffixOf(std::string_view key) {
  for (const Suffix& s : kSuffixes) {
    if (key.size() > s.suffix.size() && key.substr(key.size() - s.suffix.size()) == s.suffix) return &s;
  }
  return nullptr;
}

const char* DimensionName(Dimension d) {
  switch (d) {
    case Dimension::kLength: return "a length";
    case Dimension::kAngle: return "an angle";
    case Dimension::kTime: return "a time";
    case Dimension::kForce: return "a force";
    case Dimension::kCount: return "a count";
    default: return "a quantity";
  }
}

const char* ExampleOf(Dimension d) {
  switch (d) {
    case Dimension::kLength: return "'0.015 m' or '15 mm'";
    case Dimension::kAngle: return "'5 deg'";
    case Dimension::kTime: return "'0.5 s' or '500 ms'";
    case Dimension::kForce: return "'20 N'";
    default: return "'<number> <unit>'";
  }
}

}  // namespace

YAML::Node LoadYamlFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot read file");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    YAML::Node n = YAML::Load(ss.str());
    if (!n.IsDefined() || n.IsNull()) throw ConfigError(path, 1, "", "the file is empty");
    return n;
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "YAML syntax error: " + e.msg);
  }
}

YamlMap::YamlMap(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    throw ConfigError(file_, LineOfNode(node_), path_, std::string("expected a mapping, found ") + KindName(node_));
  }
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) throw ConfigError(file_, LineOfNode(kv.first), path_, "keys must be plain words");
    const std::string k = kv.first.Scalar();
    if (!seen.insert(k).second) throw ConfigError(file_, LineOfNode(kv.first), KeyPath(k), "duplicate key");
  }
}

std::string YamlMap::KeyPath(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

int YamlMap::Line() const { return LineOfNode(node_); }

int YamlMap::LineOf(std::string_view key) const {
  for (const auto& kv : node_) {
    if (kv.first.Scalar() == key) return LineOfNode(kv.first);
  }
  return Line();
}

void YamlMap::Fail(std::string_view key, const std::string& message) const {
  throw ConfigError(file_, LineOf(key), key.empty() ? path_ : KeyPath(key), message);
}

bool YamlMap::Has(std::string_view key) const {
  for (const auto& kv : node_) {
    if (kv.first.Scalar() == key) return true;
  }
  return false;
}

bool YamlMap::IsNull(std::string_view key) {
  YAML::Node n = Get(key, false);
  return n.IsDefined() && n.IsNull();
}

YAML::Node YamlMap::Get(std::string_view key, bool required) {
  read_.insert(std::string(key));
  for (const auto& kv : node_) {
    if (kv.first.Scalar() == key) return kv.second;
  }
  if (required) throw ConfigError(file_, Line(), KeyPath(key), "required key is missing");
  return YAML::Node(YAML::NodeType::Undefined);
}

std::optional<std::string> YamlMap::OptString(std::string_view key) {
  YAML::Node n = Get(key, false);
  if (!n.IsDefined()) return std::nullopt;
  if (!n.IsScalar()) Fail(key, std::string("expected a string, found ") + KindName(n));
  return n.Scalar();
}

std::string YamlMap::String(std::string_view key) {
  Get(key, true);
  return *OptString(key);
}

std::optional<double> YamlMap::OptNumber(std::string_view key) {
  YAML::Node n = Get(key, false);
  if (!n.IsDefined()) return std::nullopt;
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || n.Tag() == "!") {
    Fail(key, "expected a number, found " + (n.IsScalar() ? "'" + n.Scalar() + "'" : std::string(KindName(n))));
  }
  return v;
}

double YamlMap::Number(std::string_view key) {
  Get(key, true);
  return *OptNumber(key);
}

std::optional<int64_t> YamlMap::OptInt(std::string_view key) {
  YAML::Node n = Get(key, false);
  if (!n.IsDefined()) return std::nullopt;
  int64_t v = 0;
  if (!n.IsScalar() || !YAML::convert<int64_t>::decode(n, v)) {
    Fail(key, "expected an integer, found " + (n.IsScalar() ? "'" + n.Scalar() + "'" : std::string(KindName(n))));
  }
  return v;
}

int64_t YamlMap::Int(std::string_view key) {
  Get(key, true);
  return *OptInt(key);
}

std::optional<bool> YamlMap::OptBool(std::string_view key) {
  YAML::Node n = Get(key, false);
  if (!n.IsDefined()) return std::nullopt;
  if (!n.IsScalar() || (n.Scalar() != "true" && n.Scalar() != "false")) {
    Fail(key, "expected true or false, found " + (n.IsScalar() ? "'" + n.Scalar() + "'" : std::string(KindName(n))));
  }
  return n.Scalar() == "true";
}

bool YamlMap::Bool(std::string_view key) {
  Get(key, true);
  return *OptBool(key);
}

std::vector<std::string> YamlMap::StringList(std::string_view key) {
  YAML::Node n = Get(key, true);
  if (!n.IsSequence()) Fail(key, std::string("expected a list, found ") + KindName(n));
  std::vector<std::string> out;
  for (size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) {
      throw ConfigError(file_, LineOfNode(n[i]), KeyPath(key) + "[" + std::to_string(i) + "]", "expected a string");
    }
    out.push_back(n[i].Scalar());
  }
  return out;
}

std::vector<double> YamlMap::NumberList(std::string_view key) {
  YAML::Node n = Get(key, true);
  if (!n.IsSequence()) Fail(key, std::string("expected a list of numbers, found ") + KindName(n));
  std::vector<double> out;
  for (size_t i = 0; i < n.size(); ++i) {
    double v = 0;
    if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], v)) {
      throw ConfigError(file_, LineOfNode(n[i]), KeyPath(key) + "[" + std::to_string(i) + "]", "expected a number");
    }
    out.push_back(v);
  }
  return out;
}

std::optional<double> YamlMap::OptQuantity(std::string_view key, Dimension dim, std::optional<Unit> bare_unit) {
  YAML::Node n = Get(key, false);
  if (!n.IsDefined()) return std::nullopt;
  if (!n.IsScalar()) Fail(key, std::string("expected ") + DimensionName(dim) + ", found " + KindName(n));
  const Suffix* suffix = SuffixOf(key);
  double bare = 0;
  if (YAML::convert<double>::decode(n, bare)) {
    // YAML's .inf and .nan: a NaN would slip through every range check after this
    if (!std::isfinite(bare)) {
      Fail(key, "expected " + std::string(DimensionName(dim)) + ", found '" + n.Scalar() + "' (not a finite number)");
    }
    if (suffix != nullptr) {
      if (DimensionOf(suffix->unit) != dim) Fail(key, "the key's unit suffix does not name " + std::string(DimensionName(dim)));
      return *ToSi(bare * suffix->scale, suffix->unit, dim);
    }
    if (bare_unit) return *ToSi(bare, *bare_unit, dim);
    Fail(key, "missing unit: write " + std::string(ExampleOf(dim)));
  }
  auto q = ParseQuantityText(n.Scalar());
  if (!q) Fail(key, "expected " + std::string(DimensionName(dim)) + " such as " + ExampleOf(dim) + ", found '" + n.Scalar() + "'");
  if (q->unit == UNIT_NONE) Fail(key, "missing unit: write " + std::string(ExampleOf(dim)));
  auto si = ToSi(q->value, q->unit, dim);
  if (!si) Fail(key, "'" + n.Scalar() + "' is not " + DimensionName(dim));
  return *si;
}

double YamlMap::Quantity(std::string_view key, Dimension dim, std::optional<Unit> bare_unit) {
  Get(key, true);
  return *OptQuantity(key, dim, bare_unit);
}

double YamlMap::PositiveQuantity(std::string_view key, Dimension dim, std::optional<Unit> bare_unit) {
  const double v = Quantity(key, dim, bare_unit);
  if (!(v > 0)) Fail(key, "must be greater than zero");
  return v;
}

YamlMap YamlMap::Map(std::string_view key) {
  YAML::Node n = Get(key, true);
  if (!n.IsMap()) Fail(key, std::string("expected a mapping, found ") + KindName(n));
  return YamlMap(n, file_, KeyPath(key));
}

std::optional<YamlMap> YamlMap::OptMap(std::string_view key) {
  if (!Has(key)) {
    read_.insert(std::string(key));
    return std::nullopt;
  }
  return Map(key);
}

std::vector<YamlMap> YamlMap::MapList(std::string_view key) {
  YAML::Node n = Get(key, true);
  if (!n.IsSequence()) Fail(key, std::string("expected a list, found ") + KindName(n));
  std::vector<YamlMap> out;
  for (size_t i = 0; i < n.size(); ++i) out.emplace_back(n[i], file_, KeyPath(key) + "[" + std::to_string(i) + "]");
  return out;
}

std::vector<std::string> YamlMap::Keys() const {
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(kv.first.Scalar());
  return out;
}

void YamlMap::Finish() const {
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (read_.find(k) == read_.end()) throw ConfigError(file_, LineOfNode(kv.first), KeyPath(k), "unknown key");
  }
}

}  // namespace groundcell
