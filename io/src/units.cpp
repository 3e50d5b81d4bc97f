// The unit table and the number/unit scanner behind parse_quantity and format_quantity.
#include "demcal/io/units.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace demcal::io {
namespace {

struct Unit {
  std::string_view symbol;
  Dim dim;
  double to_si;
  bool display;  // used by format_quantity; listed largest first within a dimension
};

constexpr double kDeg = std::numbers::pi / 180.0;

// Display units of a dimension appear largest first so format_quantity can pick the first fit.
constexpr std::array kUnits{
    Unit{"m", Dim::Length, 1.0, true},
    Unit{"cm", Dim::Length, 1e-2, false},
    Unit{"mm", Dim::Length, 1e-3, true},
    Unit{"um", Dim::Length, 1e-6, true},
    Unit{"\xC2\xB5m", Dim::Length, 1e-6, false},
    Unit{"nm", Dim::Length, 1e-9, true},
    Unit{"GPa", Dim::Pressure, 1e9, true},
    Unit{"MPa", Dim::Pressure, 1e6, true},
    Unit{"kPa", Dim::Pressure, 1e3, true},
    Unit{"Pa", Dim::Pressure, 1.0, true},
    Unit{"kg/m3", Dim::Density, 1.0, true},
    Unit{"kg/m^3", Dim::Density, 1.0, false},
    Unit{"g/cm3", Dim::Density, 1e3, false},
    Unit{"g/cm^3", Dim::Density, 1e3, false},
    Unit{"/s", Dim::Rate, 1.0, true},
    Unit{"1/s", Dim::Rate, 1.0, false},
    Unit{"s^-1", Dim::Rate, 1.0, false},
    Unit{"/min", Dim::Rate, 1.0 / 60.0, false},
    Unit{"1/min", Dim::Rate, 1.0 / 60.0, false},
    Unit{"m/s", Dim::Velocity, 1.0, true},
    Unit{"cm/s", Dim::Velocity, 1e-2, false},
    Unit{"mm/s", Dim::Velocity, 1e-3, true},
    Unit{"m/min", Dim::Velocity, 1.0 / 60.0, false},
    Unit{"mm/min", Dim::Velocity, 1e-3 / 60.0, false},
    Unit{"h", Dim::Time, 3600.0, false},
    Unit{"min", Dim::Time, 60.0, false},
    Unit{"s", Dim::Time, 1.0, true},
    Unit{"ms", Dim::Time, 1e-3, true},
    Unit{"us", Dim::Time, 1e-6, true},
    Unit{"\xC2\xB5s", Dim::Time, 1e-6, false},
    Unit{"ns", Dim::Time, 1e-9, true},
    Unit{"GN/m", Dim::Stiffness, 1e9, true},
    Unit{"MN/m", Dim::Stiffness, 1e6, true},
    Unit{"kN/m", Dim::Stiffness, 1e3, true},
    Unit{"N/m", Dim::Stiffness, 1.0, true},
    Unit{"MN", Dim::Force, 1e6, true},
    Unit{"kN", Dim::Force, 1e3, true},
    Unit{"N", Dim::Force, 1.0, true},
    Unit{"mN", Dim::Force, 1e-3, true},
    Unit{"kg", Dim::Mass, 1.0, true},
    Unit{"g", Dim::Mass, 1e-3, true},
    Unit{"mg", Dim::Mass, 1e-6, true},
    Unit{"deg", Dim::Angle, kDeg, true},
    Unit{"rad", Dim::Angle, 1.0, false},
};

const Unit* find_unit(std::string_view symbol) {
  for (const Unit& u : kUnits) {
    if (u.symbol == symbol) return &u;
  }
  return nullptr;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// Scans the longest number at the start of `s` (optional sign, digits, point, exponent).
// Returns the number of characters consumed, 0 if there is no number.
std::size_t scan_number(std::string_view s, double* value) {
  std::size_t start = 0;
  bool negative = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    negative = s[0] == '-';
    start = 1;
  }
  // from_chars accepts "inf"/"nan"; a config value must start with a digit or a point.
  if (start >= s.size() || !(std::isdigit(static_cast<unsigned char>(s[start])) || s[start] == '.'))
    return 0;
  double v = 0.0;
  auto [end, ec] = std::from_chars(s.data() + start, s.data() + s.size(), v);
  if (ec != std::errc{}) return 0;
  if (!std::isfinite(v)) return 0;
  *value = negative ? -v : v;
  return static_cast<std::size_t>(end - s.data());
}

std::string expected(Dim dim, std::string_view text) {
  return "expected " + dim_name(dim) + " like \"" + example_for(dim) + "\", got \"" +
         std::string(text) + "\"";
}

std::string dim_noun(Dim dim) {
  std::string n = dim_name(dim);
  return n.substr(n.find(' ') + 1);
}

}  // namespace

std::optional<double> parse_number(std::string_view text) {
  text = trim(text);
  double v = 0.0;
  std::size_t n = scan_number(text, &v);
  if (n == 0 || n != text.size()) return std::nullopt;
  return v;
}

std::optional<double> parse_quantity(std::string_view text, Dim dim, std::string* why) {
  auto fail = [&](std::string message) -> std::optional<double> {
    if (why) *why = std::move(message);
    return std::nullopt;
  };
  std::string_view t = trim(text);
  double value = 0.0;
  std::size_t n = scan_number(t, &value);
  if (n == 0) return fail(expected(dim, t));
  std::string_view symbol = trim(t.substr(n));
  if (dim == Dim::Dimensionless) {
    if (symbol.empty()) return value;
    const Unit* u = find_unit(symbol);
    if (u) return fail(expected(dim, t) + " (" + dim_name(u->dim) + ")");
    return fail(expected(dim, t));
  }
  if (symbol.empty()) return fail(expected(dim, t));
  const Unit* u = find_unit(symbol);
  if (!u) {
    return fail(expected(dim, t) + " (unknown unit \"" + std::string(symbol) + "\"; " +
                dim_noun(dim) + " units: " + units_for(dim) + ")");
  }
  if (u->dim != dim) return fail(expected(dim, t) + " (" + dim_name(u->dim) + ")");
  return value * u->to_si;
}

std::string dim_name(Dim dim) {
  switch (dim) {
    case Dim::Dimensionless:
      return "a plain number";
    case Dim::Length:
      return "a length";
    case Dim::Pressure:
      return "a pressure";
    case Dim::Density:
      return "a density";
    case Dim::Rate:
      return "a rate";
    case Dim::Velocity:
      return "a velocity";
    case Dim::Time:
      return "a time";
    case Dim::Stiffness:
      return "a stiffness";
    case Dim::Force:
      return "a force";
    case Dim::Mass:
      return "a mass";
    case Dim::Angle:
      return "an angle";
  }
  return "a value";
}

std::string example_for(Dim dim) {
  switch (dim) {
    case Dim::Dimensionless:
      return "0.5";
    case Dim::Length:
      return "0.5 mm";
    case Dim::Pressure:
      return "400 MPa";
    case Dim::Density:
      return "2650 kg/m3";
    case Dim::Rate:
      return "1e-3 /s";
    case Dim::Velocity:
      return "0.1 m/s";
    case Dim::Time:
      return "1 ms";
    case Dim::Stiffness:
      return "1e6 N/m";
    case Dim::Force:
      return "10 N";
    case Dim::Mass:
      return "1 g";
    case Dim::Angle:
      return "30 deg";
  }
  return "";
}

std::string units_for(Dim dim) {
  std::string out;
  for (const Unit& u : kUnits) {
    if (u.dim != dim) continue;
    if (!out.empty()) out += ", ";
    out += u.symbol;
  }
  return out.empty() ? "none (a bare number)" : out;
}

std::string format_quantity(double si, Dim dim) {
  char buf[64];
  if (dim == Dim::Dimensionless || !std::isfinite(si)) {
    std::snprintf(buf, sizeof buf, "%.6g", si);
    return buf;
  }
  // The largest display unit giving a magnitude of at least 0.5 reads naturally:
  // 8e5 Pa -> 0.8 MPa, 4e8 Pa -> 400 MPa (not 0.4 GPa).
  const Unit* chosen = nullptr;
  const Unit* smallest = nullptr;
  for (const Unit& u : kUnits) {
    if (u.dim != dim || !u.display) continue;
    smallest = &u;
    if (!chosen && si != 0.0 && std::abs(si) / u.to_si >= 0.5) chosen = &u;
  }
  if (!chosen) {
    chosen = smallest;
    if (si == 0.0) {  // zero prints in the SI unit
      for (const Unit& u : kUnits) {
        if (u.dim == dim && u.display && u.to_si == 1.0) chosen = &u;
      }
    }
  }
  std::snprintf(buf, sizeof buf, "%.6g %s", si / chosen->to_si,
                std::string(chosen->symbol).c_str());
  return buf;
}

}  // namespace demcal::io
