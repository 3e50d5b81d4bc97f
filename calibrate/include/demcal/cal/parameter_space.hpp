// The free parameters of a calibration: named scene paths with bounds, a start and a linear or
// log scale, mapped to and from the unit cube the optimizers work in. Fixed parameters are not
// in the space at all; applying a point to a scene is the objective's business.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "demcal/io/units.hpp"

namespace demcal::cal {

enum class Scale { linear, log };

struct Parameter {
  std::string path;  // scene path, "materials.ball_ball.friction"
  std::string name;  // short label for tables ("mu"); defaults to the last path segment
  io::Dim dim = io::Dim::Dimensionless;
  double lower = 0;    // SI
  double upper = 1;    // SI
  double start = 0.5;  // SI
  Scale scale = Scale::linear;
};

// A point of the space: one physical (SI) value per parameter, in the space's order.
using Point = std::vector<double>;

class ParameterSpace {
 public:
  ParameterSpace() = default;
  // Throws std::invalid_argument unless lower < upper, start in [lower, upper], lower > 0 for
  // log scale, and paths are unique.
  explicit ParameterSpace(std::vector<Parameter> parameters);

  std::size_t size() const { return parameters_.size(); }
  const std::vector<Parameter>& parameters() const { return parameters_; }
  const Parameter& operator[](std::size_t i) const { return parameters_[i]; }
  std::vector<std::string> names() const;

  // Physical <-> unit cube. Both clip to the bounds first, so no point outside them escapes.
  std::vector<double> to_unit(const Point& physical) const;
  Point from_unit(const std::vector<double>& unit) const;
  // to_unit, made exact where it can be: per coordinate, to_unit's value if from_unit maps it
  // back to the point's own bits, else the first such value found stepping one double at a
  // time up and down from it (up first), at most 64 steps each way, else to_unit's value. A
  // point that came out of from_unit then goes back to unit coordinates it comes out of again
  // (to_unit alone misses 16-19 % of them): the point one stage found, handed to the next,
  // is one evaluation, not two.
  std::vector<double> to_unit_exact(const Point& physical) const;
  Point clip(const Point& physical) const;
  Point start() const;

  // d(physical)/d(unit) at a physical point, per parameter (for covariances).
  std::vector<double> unit_jacobian(const Point& physical) const;

  // The text a scene file takes for parameter i at value v: full precision in SI units with
  // the SI unit symbol ("2.0000000000000000e+08 Pa"), so the scene sees the exact double.
  std::string scene_text(std::size_t i, double value) const;

 private:
  double from_unit_at(std::size_t i, double unit) const;  // from_unit of one coordinate
  std::vector<Parameter> parameters_;
};

// The SI unit symbol of a dimension ("Pa", "m", "" for dimensionless).
std::string si_unit(io::Dim dim);

// Infers the dimension of a config value from its unit ("200 MPa" -> Pressure, "0.5" ->
// Dimensionless); nullopt if no dimension accepts it.
std::optional<io::Dim> infer_dim(const std::string& text);

}  // namespace demcal::cal
