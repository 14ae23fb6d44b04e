// SPDX-License-Identifier: MIT
// The unit parser: prefixes, compound units, powers, parentheses, plain SI numbers, and clear
// failures for unknown units and malformed text.
#include <gtest/gtest.h>

#include <numbers>

#include "app/case/units.hpp"

using namespace hemosph::app;

namespace {
Quantity parse(const std::string& s) {
  std::string err;
  const auto q = parse_quantity(s, &err);
  EXPECT_TRUE(q.has_value()) << s << ": " << err;
  return q.value_or(Quantity{});
}
std::string error_of(const std::string& s) {
  std::string err;
  EXPECT_FALSE(parse_quantity(s, &err).has_value()) << s;
  return err;
}
}  // namespace

TEST(Units, PlainNumbersAreSI) {
  const auto q = parse("2.5e-4");
  EXPECT_DOUBLE_EQ(q.value, 2.5e-4);
  EXPECT_TRUE(q.dimension.dimensionless());
  EXPECT_DOUBLE_EQ(parse("-3").value, -3.0);
  EXPECT_DOUBLE_EQ(parse("+3").value, 3.0);
}

TEST(Units, LengthsWithPrefixes) {
  EXPECT_DOUBLE_EQ(parse("0.5 um").value, 0.5e-6);
  EXPECT_DOUBLE_EQ(parse("0.5 \xC2\xB5m").value, 0.5e-6);  // micro sign
  EXPECT_DOUBLE_EQ(parse("0.5 \xCE\xBCm").value, 0.5e-6);  // Greek mu
  EXPECT_DOUBLE_EQ(parse("2 mm").value, 2e-3);
  EXPECT_DOUBLE_EQ(parse("3 cm").value, 3e-2);
  EXPECT_DOUBLE_EQ(parse("7 nm").value, 7e-9);
  EXPECT_EQ(parse("2 mm").dimension, dim::length);
}

TEST(Units, CompoundUnits) {
  EXPECT_DOUBLE_EQ(parse("1.0e-6 m^2/s").value, 1.0e-6);
  EXPECT_EQ(parse("1.0e-6 m^2/s").dimension, dim::kinematic_viscosity);
  EXPECT_DOUBLE_EQ(parse("1.2 mPa*s").value, 1.2e-3);
  EXPECT_EQ(parse("1.2 mPa*s").dimension, dim::dynamic_viscosity);
  EXPECT_DOUBLE_EQ(parse("1.2 cP").value, 1.2e-3);  // centipoise = mPa s
  EXPECT_EQ(parse("1.2 cP").dimension, dim::dynamic_viscosity);
  EXPECT_DOUBLE_EQ(parse("2.0e-4 m/s^2").value, 2.0e-4);
  EXPECT_EQ(parse("2.0e-4 m/s^2").dimension, dim::acceleration);
  EXPECT_DOUBLE_EQ(parse("1060 kg/m^3").value, 1060.0);
  EXPECT_DOUBLE_EQ(parse("1.06 g/cm^3").value, 1060.0);
  EXPECT_EQ(parse("1.06 g/cm^3").dimension, dim::density);
  EXPECT_DOUBLE_EQ(parse("5 uN/m").value, 5e-6);
  EXPECT_EQ(parse("5 uN/m").dimension, (Dimension{{0, 1, -2, 0, 0}}));
  EXPECT_DOUBLE_EQ(parse("42.67 mol/m^3").value, 42.67);
  EXPECT_DOUBLE_EQ(parse("1 kg/(m*s)").value, 1.0);
  EXPECT_EQ(parse("1 kg/(m*s)").dimension, dim::dynamic_viscosity);
  EXPECT_EQ(parse("3 m*s^-1").dimension, dim::velocity);
}

TEST(Units, TimesPressuresAngles) {
  EXPECT_DOUBLE_EQ(parse("0.8 s").value, 0.8);
  EXPECT_DOUBLE_EQ(parse("250 ms").value, 0.25);
  EXPECT_DOUBLE_EQ(parse("2 min").value, 120.0);
  EXPECT_DOUBLE_EQ(parse("1 h").value, 3600.0);
  EXPECT_NEAR(parse("120 mmHg").value, 15998.7, 0.1);
  EXPECT_EQ(parse("120 mmHg").dimension, dim::pressure);
  EXPECT_DOUBLE_EQ(parse("2 kPa").value, 2000.0);
  EXPECT_NEAR(parse("90 deg").value, std::numbers::pi / 2, 1e-15);
  EXPECT_TRUE(parse("90 deg").dimension.dimensionless());
  EXPECT_DOUBLE_EQ(parse("25 %").value, 0.25);
}

TEST(Units, Failures) {
  EXPECT_NE(error_of("fast").find("number"), std::string::npos);
  EXPECT_NE(error_of("3 furlongs").find("unknown unit 'furlongs'"), std::string::npos);
  EXPECT_NE(error_of("3 m^").find("exponent"), std::string::npos);
  EXPECT_NE(error_of("3 m/").find("unit expected"), std::string::npos);
  EXPECT_NE(error_of("3 kg/(m*s").find("')'"), std::string::npos);
  EXPECT_NE(error_of("nan").find("finite"), std::string::npos);
  EXPECT_NE(error_of("1e999 m").find("range"), std::string::npos);
  EXPECT_NE(error_of("3 mdeg").find("unknown unit"), std::string::npos);  // no prefixes on angles
}

TEST(Units, DimensionText) {
  EXPECT_EQ(dim::kinematic_viscosity.to_string(), "m^2/s");
  EXPECT_EQ(dim::dynamic_viscosity.to_string(), "kg/(m*s)");
  EXPECT_EQ(dim::pressure.to_string(), "kg/(m*s^2)");
  EXPECT_EQ(dim::density.to_string(), "kg/m^3");
}
