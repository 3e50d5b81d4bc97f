// parse_quantity/format_quantity against hand-computed SI values for every unit and dimension,
// and against the documented error messages for missing, wrong and unknown units.
#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "demcal/io/units.hpp"

namespace demcal::io {
namespace {

struct Case {
  const char* text;
  Dim dim;
  double si;
};

// Every accepted unit, checked against its definition (relative 1e-12).
TEST(Units, EveryUnitConvertsToSi) {
  const double deg = std::numbers::pi / 180.0;
  const Case cases[] = {
      {"2 m", Dim::Length, 2.0},
      {"3 cm", Dim::Length, 0.03},
      {"0.5 mm", Dim::Length, 5e-4},
      {"250 um", Dim::Length, 250e-6},
      {"250 \xC2\xB5m", Dim::Length, 250e-6},
      {"100 nm", Dim::Length, 1e-7},
      {"101325 Pa", Dim::Pressure, 101325.0},
      {"100 kPa", Dim::Pressure, 1e5},
      {"0.8 MPa", Dim::Pressure, 8e5},
      {"70 GPa", Dim::Pressure, 7e10},
      {"2650 kg/m3", Dim::Density, 2650.0},
      {"2650 kg/m^3", Dim::Density, 2650.0},
      {"2.65 g/cm3", Dim::Density, 2650.0},
      {"2.65 g/cm^3", Dim::Density, 2650.0},
      {"1e-3 /s", Dim::Rate, 1e-3},
      {"0.5 1/s", Dim::Rate, 0.5},
      {"2 s^-1", Dim::Rate, 2.0},
      {"6 /min", Dim::Rate, 0.1},
      {"6 1/min", Dim::Rate, 0.1},
      {"0.1 m/s", Dim::Velocity, 0.1},
      {"5 cm/s", Dim::Velocity, 0.05},
      {"2 mm/s", Dim::Velocity, 2e-3},
      {"6 m/min", Dim::Velocity, 0.1},
      {"1.2 mm/min", Dim::Velocity, 2e-5},
      {"3 s", Dim::Time, 3.0},
      {"5 ms", Dim::Time, 5e-3},
      {"7 us", Dim::Time, 7e-6},
      {"7 \xC2\xB5s", Dim::Time, 7e-6},
      {"4 ns", Dim::Time, 4e-9},
      {"2 min", Dim::Time, 120.0},
      {"1.5 h", Dim::Time, 5400.0},
      {"1e6 N/m", Dim::Stiffness, 1e6},
      {"5 kN/m", Dim::Stiffness, 5e3},
      {"3 MN/m", Dim::Stiffness, 3e6},
      {"2 GN/m", Dim::Stiffness, 2e9},
      {"10 N", Dim::Force, 10.0},
      {"3 mN", Dim::Force, 3e-3},
      {"2 kN", Dim::Force, 2e3},
      {"1 MN", Dim::Force, 1e6},
      {"2 kg", Dim::Mass, 2.0},
      {"3 g", Dim::Mass, 3e-3},
      {"4 mg", Dim::Mass, 4e-6},
      {"30 deg", Dim::Angle, 30 * deg},
      {"1.2 rad", Dim::Angle, 1.2},
      {"0.25", Dim::Dimensionless, 0.25},
  };
  for (const Case& c : cases) {
    std::string why;
    auto v = parse_quantity(c.text, c.dim, &why);
    ASSERT_TRUE(v.has_value()) << c.text << ": " << why;
    EXPECT_NEAR(*v, c.si, 1e-12 * std::abs(c.si)) << c.text;
  }
}

// Spacing, signs and exponents: the number grammar, independent of the unit.
TEST(Units, NumberForms) {
  EXPECT_DOUBLE_EQ(*parse_quantity("0.8MPa", Dim::Pressure, nullptr), 8e5);
  EXPECT_DOUBLE_EQ(*parse_quantity("0.8 MPa", Dim::Pressure, nullptr), 8e5);
  EXPECT_DOUBLE_EQ(*parse_quantity("  0.8   MPa ", Dim::Pressure, nullptr), 8e5);
  EXPECT_DOUBLE_EQ(*parse_quantity("1e-3 /s", Dim::Rate, nullptr), 1e-3);
  EXPECT_DOUBLE_EQ(*parse_quantity("1e-3/s", Dim::Rate, nullptr), 1e-3);
  EXPECT_DOUBLE_EQ(*parse_quantity("-3 MPa", Dim::Pressure, nullptr), -3e6);
  EXPECT_DOUBLE_EQ(*parse_quantity("+2.5E2 kPa", Dim::Pressure, nullptr), 2.5e5);
  EXPECT_DOUBLE_EQ(*parse_quantity(".5 mm", Dim::Length, nullptr), 5e-4);
  EXPECT_DOUBLE_EQ(*parse_quantity("-1.5e-2", Dim::Dimensionless, nullptr), -0.015);
  EXPECT_DOUBLE_EQ(*parse_quantity("5min", Dim::Time, nullptr), 300.0);
}

// A dimensioned value without a unit is an error with the exact documented sentence.
TEST(Units, MissingUnitIsAnError) {
  std::string why;
  EXPECT_FALSE(parse_quantity("400", Dim::Pressure, &why));
  EXPECT_EQ(why, "expected a pressure like \"400 MPa\", got \"400\"");
  EXPECT_FALSE(parse_quantity("0.5", Dim::Length, &why));
  EXPECT_EQ(why, "expected a length like \"0.5 mm\", got \"0.5\"");
}

// A unit of another dimension names the dimension it has.
TEST(Units, WrongDimensionIsAnError) {
  std::string why;
  EXPECT_FALSE(parse_quantity("0.5 mm", Dim::Pressure, &why));
  EXPECT_EQ(why, "expected a pressure like \"400 MPa\", got \"0.5 mm\" (a length)");
  EXPECT_FALSE(parse_quantity("3 s", Dim::Rate, &why));
  EXPECT_NE(why.find("(a time)"), std::string::npos) << why;
  EXPECT_FALSE(parse_quantity("3 mm", Dim::Dimensionless, &why));
  EXPECT_EQ(why, "expected a plain number like \"0.5\", got \"3 mm\" (a length)");
}

// Unknown units list the accepted ones; garbage and non-finite numbers are rejected.
TEST(Units, GarbageIsAnError) {
  std::string why;
  EXPECT_FALSE(parse_quantity("400 MPascal", Dim::Pressure, &why));
  EXPECT_EQ(why,
            "expected a pressure like \"400 MPa\", got \"400 MPascal\" (unknown unit "
            "\"MPascal\"; pressure units: GPa, MPa, kPa, Pa)");
  for (const char* bad : {"", "abc", "MPa", "1..2 MPa", "inf MPa", "nan", "- 3 MPa", "1e MPa",
                          "1,5 MPa", "0x10 Pa"}) {
    EXPECT_FALSE(parse_quantity(bad, Dim::Pressure, &why)) << bad;
  }
  EXPECT_FALSE(parse_quantity("1 2", Dim::Dimensionless, nullptr));
  EXPECT_FALSE(parse_number("3 mm"));
  EXPECT_DOUBLE_EQ(*parse_number(" -4e1 "), -40.0);
}

// Names and examples used in messages, and that every example parses in its own dimension.
TEST(Units, NamesAndExamples) {
  EXPECT_EQ(dim_name(Dim::Pressure), "a pressure");
  EXPECT_EQ(dim_name(Dim::Angle), "an angle");
  EXPECT_EQ(example_for(Dim::Pressure), "400 MPa");
  for (Dim d : {Dim::Dimensionless, Dim::Length, Dim::Pressure, Dim::Density, Dim::Rate,
                Dim::Velocity, Dim::Time, Dim::Stiffness, Dim::Force, Dim::Mass, Dim::Angle}) {
    std::string why;
    EXPECT_TRUE(parse_quantity(example_for(d), d, &why)) << example_for(d) << ": " << why;
  }
}

// format_quantity picks a readable unit, and its output parses back to the same value.
TEST(Units, FormatRoundTrips) {
  EXPECT_EQ(format_quantity(8e5, Dim::Pressure), "0.8 MPa");
  EXPECT_EQ(format_quantity(4e8, Dim::Pressure), "400 MPa");
  EXPECT_EQ(format_quantity(1e5, Dim::Pressure), "100 kPa");
  EXPECT_EQ(format_quantity(0.0, Dim::Pressure), "0 Pa");
  EXPECT_EQ(format_quantity(-3e6, Dim::Pressure), "-3 MPa");
  EXPECT_EQ(format_quantity(5e-4, Dim::Length), "0.5 mm");
  EXPECT_EQ(format_quantity(2650, Dim::Density), "2650 kg/m3");
  EXPECT_EQ(format_quantity(1e-3, Dim::Rate), "0.001 /s");
  EXPECT_EQ(format_quantity(0.42, Dim::Dimensionless), "0.42");
  EXPECT_EQ(format_quantity(std::numbers::pi / 6, Dim::Angle), "30 deg");
  for (Dim d : {Dim::Length, Dim::Pressure, Dim::Density, Dim::Rate, Dim::Velocity, Dim::Time,
                Dim::Stiffness, Dim::Force, Dim::Mass, Dim::Angle}) {
    for (double v : {1.234e-9, 3.5e-5, 0.75, 12.0, 4.2e4, 7.7e10}) {
      auto back = parse_quantity(format_quantity(v, d), d, nullptr);
      ASSERT_TRUE(back) << format_quantity(v, d);
      EXPECT_NEAR(*back, v, 1e-5 * v) << format_quantity(v, d);
    }
  }
}

}  // namespace
}  // namespace demcal::io
