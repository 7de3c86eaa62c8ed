// Units: strong types for values inside the code, and the IDL Unit enum for values on the wire.
// A number whose unit is missing stays unit-less (UNIT_NONE); nothing here guesses one.
#pragma once

#include <compare>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gcidl_fast/types.h"

namespace groundcell {

/** A double that knows its unit: Metres and Millimetres do not mix without a conversion. */
template <class Tag>
class Measure {
 public:
  constexpr Measure() = default;
  constexpr explicit Measure(double value) : value_(value) {}
  constexpr double value() const { return value_; }
  constexpr auto operator<=>(const Measure&) const = default;
  constexpr Measure operator+(Measure o) const { return Measure(value_ + o.value_); }
  constexpr Measure operator-(Measure o) const { return Measure(value_ - o.value_); }
  constexpr Measure operator*(double k) const { return Measure(value_ * k); }

 private:
  double value_ = 0.0;
};

using Metres = Measure<struct MetresTag>;
using Millimetres = Measure<struct MillimetresTag>;
using Seconds = Measure<struct SecondsTag>;
using Degrees = Measure<struct DegreesTag>;
using Radians = Measure<struct RadiansTag>;

constexpr Metres ToMetres(Millimetres mm) { return Metres(mm.value() / 1000.0); }
constexpr Millimetres ToMillimetres(Metres m) { return Millimetres(m.value() * 1000.0); }
constexpr double kPi = 3.14159265358979323846;
constexpr Radians ToRadians(Degrees d) { return Radians(d.value() * kPi / 180.0); }
constexpr Degrees ToDegrees(Radians r) { return Degrees(r.value() * 180.0 / kPi); }

/** What a unit measures. */
enum class Dimension { kNone, kLength, kAngle, kTime, kForce, kCount };

Dimension DimensionOf(Unit unit);
/** Factor to the SI unit of its dimension (metre, radian, second, newton); 0 for UNIT_NONE. */
double SiFactor(Unit unit);
/** Symbol as written in files and reports ("mm", "deg", "s"). */
std::string_view UnitSymbol(Unit unit);
/** Accepts symbols and words: mm, millimetre(s), millimeter(s), cm, m, metre(s), in, inch(es), deg, s... */
std::optional<Unit> ParseUnitWord(std::string_view word);
/** Every word ParseUnitWord reads ("mm", "millimetres", "inch", ...). */
std::vector<std::string> UnitWords();

/** A number with a unit read from text such as "15 mm" or "0.3 s". */
struct ParsedQuantity {
  double value = 0.0;
  Unit unit = UNIT_NONE;
};
/**
 * Parses "<number> <unit>" (space optional). A bare number gives unit UNIT_NONE. Returns nullopt
 * when the text is not a number followed by an optional known unit.
 */
std::optional<ParsedQuantity> ParseQuantityText(std::string_view text);

/** Converts a value in `unit` to the SI unit of `want`; nullopt when the dimensions differ. */
std::optional<double> ToSi(double value, Unit unit, Dimension want);

}  // namespace groundcell
