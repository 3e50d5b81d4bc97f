// Unit-cube scaling and clipping of calibration parameters (parameter_space.hpp).
#include "demcal/cal/parameter_space.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <stdexcept>

namespace demcal::cal {

ParameterSpace::ParameterSpace(std::vector<Parameter> parameters)
    : parameters_(std::move(parameters)) {
  std::set<std::string> paths;
  for (auto& p : parameters_) {
    if (!(p.lower < p.upper))
      throw std::invalid_argument(p.path + ": lower bound must be below upper bound");
    if (!(p.start >= p.lower && p.start <= p.upper))
      throw std::invalid_argument(p.path + ": start must lie within [lower, upper]");
    if (p.scale == Scale::log && !(p.lower > 0))
      throw std::invalid_argument(p.path + ": log scale needs a positive lower bound");
    if (!paths.insert(p.path).second)
      throw std::invalid_argument(p.path + ": parameter listed twice");
    if (p.name.empty()) p.name = p.path.substr(p.path.find_last_of('.') + 1);
  }
}

std::vector<std::string> ParameterSpace::names() const {
  std::vector<std::string> out;
  for (const auto& p : parameters_) out.push_back(p.name);
  return out;
}

Point ParameterSpace::clip(const Point& physical) const {
  Point out(physical.size());
  for (std::size_t i = 0; i < physical.size(); ++i) {
    const auto& p = parameters_.at(i);
    double v = physical[i];
    if (!std::isfinite(v)) v = p.start;
    out[i] = std::clamp(v, p.lower, p.upper);
  }
  return out;
}

std::vector<double> ParameterSpace::to_unit(const Point& physical) const {
  const Point x = clip(physical);
  std::vector<double> u(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto& p = parameters_[i];
    u[i] = p.scale == Scale::linear ? (x[i] - p.lower) / (p.upper - p.lower)
                                    : std::log(x[i] / p.lower) / std::log(p.upper / p.lower);
    u[i] = std::clamp(u[i], 0.0, 1.0);
  }
  return u;
}

double ParameterSpace::from_unit_at(std::size_t i, double unit) const {
  const auto& p = parameters_.at(i);
  const double u = std::isfinite(unit) ? std::clamp(unit, 0.0, 1.0) : 0.5;
  const double x = p.scale == Scale::linear ? p.lower + u * (p.upper - p.lower)
                                            : p.lower * std::exp(u * std::log(p.upper / p.lower));
  if (!std::isfinite(x)) return p.start;  // as clip(): only bounds that overflow give one
  return std::clamp(x, p.lower, p.upper);
}

Point ParameterSpace::from_unit(const std::vector<double>& unit) const {
  Point x(unit.size());
  for (std::size_t i = 0; i < unit.size(); ++i) x[i] = from_unit_at(i, unit[i]);
  return x;
}

std::vector<double> ParameterSpace::to_unit_exact(const Point& physical) const {
  const Point x = clip(physical);
  std::vector<double> u = to_unit(x);
  for (std::size_t i = 0; i < u.size(); ++i) {
    if (from_unit_at(i, u[i]) == x[i]) continue;
    double up = u[i], down = u[i];
    for (int k = 0; k < 64; ++k) {
      up = std::nextafter(up, 2.0);
      down = std::nextafter(down, -1.0);
      if (up <= 1.0 && from_unit_at(i, up) == x[i]) {
        u[i] = up;
        break;
      }
      if (down >= 0.0 && from_unit_at(i, down) == x[i]) {
        u[i] = down;
        break;
      }
    }
  }
  return u;
}

Point ParameterSpace::start() const {
  Point x;
  for (const auto& p : parameters_) x.push_back(p.start);
  return x;
}

std::vector<double> ParameterSpace::unit_jacobian(const Point& physical) const {
  const Point x = clip(physical);
  std::vector<double> d(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto& p = parameters_[i];
    d[i] = p.scale == Scale::linear ? p.upper - p.lower : x[i] * std::log(p.upper / p.lower);
  }
  return d;
}

std::string si_unit(io::Dim dim) {
  switch (dim) {
    case io::Dim::Dimensionless:
      return "";
    case io::Dim::Length:
      return "m";
    case io::Dim::Pressure:
      return "Pa";
    case io::Dim::Density:
      return "kg/m3";
    case io::Dim::Rate:
      return "1/s";
    case io::Dim::Velocity:
      return "m/s";
    case io::Dim::Time:
      return "s";
    case io::Dim::Stiffness:
      return "N/m";
    case io::Dim::Force:
      return "N";
    case io::Dim::Mass:
      return "kg";
    case io::Dim::Angle:
      return "rad";
  }
  return "";
}

std::string ParameterSpace::scene_text(std::size_t i, double value) const {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  const std::string unit = si_unit(parameters_.at(i).dim);
  return unit.empty() ? std::string(buf) : std::string(buf) + " " + unit;
}

std::optional<io::Dim> infer_dim(const std::string& text) {
  using io::Dim;
  for (Dim d : {Dim::Dimensionless, Dim::Pressure, Dim::Length, Dim::Density, Dim::Rate,
                Dim::Velocity, Dim::Time, Dim::Stiffness, Dim::Force, Dim::Mass, Dim::Angle}) {
    if (io::parse_quantity(text, d, nullptr)) return d;
  }
  return std::nullopt;
}

}  // namespace demcal::cal
