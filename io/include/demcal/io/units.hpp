#pragma once
// Physical units in config text: parsing "0.8 MPa" into SI doubles and printing SI values back.
// Owns the unit table and its dimensions; knows nothing of YAML (see config_node.hpp).
#include <optional>
#include <string>
#include <string_view>

namespace demcal::io {

// The physical dimension a config value must have. Dimensionless values take no unit.
enum class Dim {
  Dimensionless,
  Length,
  Pressure,
  Density,
  Rate,
  Velocity,
  Time,
  Stiffness,
  Force,
  Mass,
  Angle
};

// A parsed value in SI units (Pa, m, kg/m3, 1/s, m/s, s, N/m, N, kg, rad).
struct ParsedQuantity {
  double si;
};

// Parses "<number> <unit>" (the space is optional: "0.8MPa" == "0.8 MPa") and returns the value
// in SI units. The unit must belong to `dim`; a dimensioned value without a unit is an error,
// never silently SI (DESIGN.md §3). Dimensionless values must be a bare number. On failure
// returns nullopt and, if `why` is non-null, stores a sentence such as
//   expected a pressure like "400 MPa", got "400"
// Accepted units:
//   Length m, cm, mm, um (also µm), nm        Pressure Pa, kPa, MPa, GPa
//   Density kg/m3 (kg/m^3), g/cm3 (g/cm^3)    Rate /s, 1/s, s^-1, /min, 1/min
//   Velocity m/s, cm/s, mm/s, m/min, mm/min   Time s, ms, us (µs), min, h
//   Stiffness N/m, kN/m, MN/m, GN/m           Force N, mN, kN, MN
//   Mass kg, g, mg                            Angle rad, deg (SI is rad)
std::optional<double> parse_quantity(std::string_view text, Dim dim, std::string* why);

// Parses a bare finite number ("-1.5e3", "+2"); no unit allowed. nullopt on anything else.
std::optional<double> parse_number(std::string_view text);

// "a pressure", "a length", "a plain number" ... for messages.
std::string dim_name(Dim dim);

// A typical value with its unit for messages: "400 MPa", "0.5 mm", "2650 kg/m3".
std::string example_for(Dim dim);

// The unit symbols accepted for `dim`, comma separated: "Pa, kPa, MPa, GPa".
std::string units_for(Dim dim);

// Prints an SI value with a readable unit of its dimension and 6 significant digits, e.g.
// 8e5 Pa -> "0.8 MPa", 4e8 -> "400 MPa", 5e-4 m -> "0.5 mm", 0 -> "0 Pa". The result parses
// back with parse_quantity (to 6 digits).
std::string format_quantity(double si, Dim dim);

}  // namespace demcal::io
