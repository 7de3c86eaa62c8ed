#include "groundcell/units.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

namespace groundcell {

namespace {

struct UnitRow {
  Unit unit;
  Dimension dim;
  double si;
  std::string_view symbol;
};

constexpr UnitRow kUnits[] = {
    {UNIT_NONE, Dimension::kNone, 0.0, ""},
    {UNIT_METRE, Dimension::kLength, 1.0, "m"},
    {UNIT_CENTIMETRE, Dimension::kLength, 0.01, "cm"},
    {UNIT_MILLIMETRE, Dimension::kLength, 0.001, "mm"},
    {UNIT_INCH, Dimension::kLength, 0.0254, "in"},
    {UNIT_DEGREE, Dimension::kAngle, kPi / 180.0, "deg"},
    {UNIT_RADIAN, Dimension::kAngle, 1.0, "rad"},
    {UNIT_SECOND, Dimension::kTime, 1.0, "s"},
    {UNIT_NEWTON, Dimension::kForce, 1.0, "N"},
    {UNIT_COUNT, Dimension::kCount, 1.0, "count"},
};

const UnitRow& Row(Unit u) {
  for (const UnitRow& r : kUnits) {
    if (r.unit == u) return r;
  }
  return kUnits[0];
}

std::string Lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

Dimension DimensionOf(Unit unit) { return Row(unit).dim; }
double SiFactor(Unit unit) { return Row(unit).si; }
std::string_view UnitSymbol(Unit unit) { return Row(unit).symbol; }

namespace {

const std::pair<std::string_view, Unit> kWords[] = {
      {"m", UNIT_METRE},           {"metre", UNIT_METRE},           {"metres", UNIT_METRE},
      {"meter", UNIT_METRE},       {"meters", UNIT_METRE},          {"cm", UNIT_CENTIMETRE},
      {"centimetre", UNIT_CENTIMETRE}, {"centimetres", UNIT_CENTIMETRE}, {"centimeter", UNIT_CENTIMETRE},
      {"centimeters", UNIT_CENTIMETRE}, {"mm", UNIT_MILLIMETRE},     {"millimetre", UNIT_MILLIMETRE},
      {"millimetres", UNIT_MILLIMETRE}, {"millimeter", UNIT_MILLIMETRE}, {"millimeters", UNIT_MILLIMETRE},
      {"mms", UNIT_MILLIMETRE},    {"cms", UNIT_CENTIMETRE},
      {"in", UNIT_INCH},           {"inch", UNIT_INCH},             {"inches", UNIT_INCH},
      {"deg", UNIT_DEGREE},        {"degree", UNIT_DEGREE},         {"degrees", UNIT_DEGREE},
      {"rad", UNIT_RADIAN},        {"radian", UNIT_RADIAN},         {"radians", UNIT_RADIAN},
      {"s", UNIT_SECOND},          {"sec", UNIT_SECOND},            {"second", UNIT_SECOND},
      {"seconds", UNIT_SECOND},    {"n", UNIT_NEWTON},              {"newton", UNIT_NEWTON},
      {"newtons", UNIT_NEWTON},
};

}  // namespace

std::vector<std::string> UnitWords() {
  std::vector<std::string> out;
  for (const auto& [text, unit] : kWords) out.emplace_back(text);
  return out;
}

std::optional<Unit> ParseUnitWord(std::string_view word) {
  const std::string w = Lower(word);
  for (const auto& [text, unit] : kWords) {
    if (w == text) return unit;
  }
  if (w == "ms") return std::nullopt;  // handled by ParseQuantityText (scaled to seconds)
  return std::nullopt;
}

std::optional<ParsedQuantity> ParseQuantityText(std::string_view text) {
  size_t i = 0;
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  size_t j = text.size();
  while (j > i && std::isspace(static_cast<unsigned char>(text[j - 1]))) --j;
  const std::string_view t = text.substr(i, j - i);
  double value = 0.0;
  const char* begin = t.data();
  const char* end = t.data() + t.size();
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || !std::isfinite(value)) return std::nullopt;
  std::string_view rest(ptr, static_cast<size_t>(end - ptr));
  while (!rest.empty() && std::isspace(static_cast<unsigned char>(rest.front()))) rest.remove_prefix(1);
  if (rest.empty()) return ParsedQuantity{value, UNIT_NONE};
  if (Lower(rest) == "ms") return ParsedQuantity{value / 1000.0, UNIT_SECOND};
  auto unit = ParseUnitWord(rest);
  if (!unit) return std::nullopt;
  return ParsedQuantity{value, *unit};
}

std::optional<double> ToSi(double value, Unit unit, Dimension want) {
  const UnitRow& r = Row(unit);
  if (r.dim != want || r.dim == Dimension::kNone) return std::nullopt;
  return value * r.si;
}

}  // namespace groundcell
