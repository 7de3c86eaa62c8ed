#include "groundcell/units.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace groundcell {
namespace {

TEST(ParseQuantityText, NumberWithUnit) {
  auto q = ParseQuantityText("15 mm");
  ASSERT_TRUE(q.has_value());
  EXPECT_DOUBLE_EQ(q->value, 15.0);
  EXPECT_EQ(q->unit, UNIT_MILLIMETRE);

  q = ParseQuantityText("15mm");
  ASSERT_TRUE(q.has_value());
  EXPECT_DOUBLE_EQ(q->value, 15.0);
  EXPECT_EQ(q->unit, UNIT_MILLIMETRE);

  q = ParseQuantityText("0.5 s");
  ASSERT_TRUE(q.has_value());
  EXPECT_DOUBLE_EQ(q->value, 0.5);
  EXPECT_EQ(q->unit, UNIT_SECOND);

  q = ParseQuantityText("  -2.5 deg  ");
  ASSERT_TRUE(q.has_value());
  EXPECT_DOUBLE_EQ(q->value, -2.5);
  EXPECT_EQ(q->unit, UNIT_DEGREE);
}

TEST(ParseQuantityText, MillisecondsBecomeSeconds) {
  auto q = ParseQuantityText("500 ms");
  ASSERT_TRUE(q.has_value());
  EXPECT_DOUBLE_EQ(q->value, 0.5);
  EXPECT_EQ(q->unit, UNIT_SECOND);

  q = ParseQuantityText("250ms");
  ASSERT_TRUE(q.has_value());
  EXPECT_DOUBLE_EQ(q->value, 0.25);
  EXPECT_EQ(q->unit, UNIT_SECOND);
}

TEST(ParseQuantityText, BareNumberHasNoUnit) {
  auto q = ParseQuantityText("15");
  ASSERT_TRUE(q.has_value());
  EXPECT_DOUBLE_EQ(q->value, 15.0);
  EXPECT_EQ(q->unit, UNIT_NONE);
}

TEST(ParseQuantityText, RejectsUnknownUnitsAndNonNumbers) {
  EXPECT_FALSE(ParseQuantityText("15 furlongs").has_value());
  EXPECT_FALSE(ParseQuantityText("abc").has_value());
  EXPECT_FALSE(ParseQuantityText("").has_value());
  EXPECT_FALSE(ParseQuantityText("mm").has_value());
  EXPECT_FALSE(ParseQuantityText("15 mm extra").has_value());
  EXPECT_FALSE(ParseQuantityText("inf m").has_value());
  EXPECT_FALSE(ParseQuantityText("nan").has_value());
}

TEST(ParseUnitWord, SymbolsAndWords) {
  EXPECT_EQ(ParseUnitWord("mm"), UNIT_MILLIMETRE);
  EXPECT_EQ(ParseUnitWord("millimetre"), UNIT_MILLIMETRE);
  EXPECT_EQ(ParseUnitWord("millimetres"), UNIT_MILLIMETRE);
  EXPECT_EQ(ParseUnitWord("millimeters"), UNIT_MILLIMETRE);
  EXPECT_EQ(ParseUnitWord("MM"), UNIT_MILLIMETRE);
  EXPECT_EQ(ParseUnitWord("cm"), UNIT_CENTIMETRE);
  EXPECT_EQ(ParseUnitWord("centimeters"), UNIT_CENTIMETRE);
  EXPECT_EQ(ParseUnitWord("m"), UNIT_METRE);
  EXPECT_EQ(ParseUnitWord("metres"), UNIT_METRE);
  EXPECT_EQ(ParseUnitWord("Meter"), UNIT_METRE);
  EXPECT_EQ(ParseUnitWord("in"), UNIT_INCH);
  EXPECT_EQ(ParseUnitWord("inch"), UNIT_INCH);
  EXPECT_EQ(ParseUnitWord("inches"), UNIT_INCH);
  EXPECT_EQ(ParseUnitWord("deg"), UNIT_DEGREE);
  EXPECT_EQ(ParseUnitWord("degrees"), UNIT_DEGREE);
  EXPECT_EQ(ParseUnitWord("rad"), UNIT_RADIAN);
  EXPECT_EQ(ParseUnitWord("s"), UNIT_SECOND);
  EXPECT_EQ(ParseUnitWord("seconds"), UNIT_SECOND);
  EXPECT_EQ(ParseUnitWord("N"), UNIT_NEWTON);
  EXPECT_EQ(ParseUnitWord("newtons"), UNIT_NEWTON);
  EXPECT_FALSE(ParseUnitWord("furlongs").has_value());
  EXPECT_FALSE(ParseUnitWord("").has_value());
}

TEST(Units, DimensionsFactorsAndSymbols) {
  EXPECT_EQ(DimensionOf(UNIT_MILLIMETRE), Dimension::kLength);
  EXPECT_EQ(DimensionOf(UNIT_DEGREE), Dimension::kAngle);
  EXPECT_EQ(DimensionOf(UNIT_SECOND), Dimension::kTime);
  EXPECT_EQ(DimensionOf(UNIT_NEWTON), Dimension::kForce);
  EXPECT_EQ(DimensionOf(UNIT_NONE), Dimension::kNone);
  EXPECT_DOUBLE_EQ(SiFactor(UNIT_INCH), 0.0254);
  EXPECT_DOUBLE_EQ(SiFactor(UNIT_NONE), 0.0);
  EXPECT_EQ(UnitSymbol(UNIT_MILLIMETRE), "mm");
  EXPECT_EQ(UnitSymbol(UNIT_DEGREE), "deg");
  EXPECT_EQ(UnitSymbol(UNIT_SECOND), "s");
}

TEST(ToSi, ConvertsWithinADimension) {
  EXPECT_DOUBLE_EQ(*ToSi(15.0, UNIT_MILLIMETRE, Dimension::kLength), 0.015);
  EXPECT_DOUBLE_EQ(*ToSi(2.0, UNIT_CENTIMETRE, Dimension::kLength), 0.02);
  EXPECT_DOUBLE_EQ(*ToSi(1.0, UNIT_INCH, Dimension::kLength), 0.0254);
  EXPECT_DOUBLE_EQ(*ToSi(180.0, UNIT_DEGREE, Dimension::kAngle), kPi);
  EXPECT_DOUBLE_EQ(*ToSi(0.3, UNIT_SECOND, Dimension::kTime), 0.3);
}

TEST(ToSi, DimensionMismatchIsNullopt) {
  EXPECT_FALSE(ToSi(5.0, UNIT_SECOND, Dimension::kLength).has_value());
  EXPECT_FALSE(ToSi(5.0, UNIT_MILLIMETRE, Dimension::kAngle).has_value());
  EXPECT_FALSE(ToSi(5.0, UNIT_NONE, Dimension::kLength).has_value());
  EXPECT_FALSE(ToSi(5.0, UNIT_NONE, Dimension::kNone).has_value());
}

TEST(Measure, Conversions) {
  static_assert(ToMetres(Millimetres(1500.0)).value() == 1.5);
  EXPECT_DOUBLE_EQ(ToMetres(Millimetres(15.0)).value(), 0.015);
  EXPECT_DOUBLE_EQ(ToMillimetres(Metres(0.25)).value(), 250.0);
  EXPECT_DOUBLE_EQ(ToRadians(Degrees(90.0)).value(), kPi / 2.0);
  EXPECT_DOUBLE_EQ(ToDegrees(Radians(kPi)).value(), 180.0);
  EXPECT_DOUBLE_EQ((Metres(1.0) + Metres(0.5)).value(), 1.5);
  EXPECT_DOUBLE_EQ((Metres(1.0) - Metres(0.25)).value(), 0.75);
  EXPECT_DOUBLE_EQ((Metres(2.0) * 3.0).value(), 6.0);
  EXPECT_LT(Metres(1.0), Metres(2.0));
}

}  // namespace
}  // namespace groundcell
