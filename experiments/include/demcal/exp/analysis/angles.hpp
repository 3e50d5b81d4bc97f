// Angle unit helpers for the macro analysis: angles are radians inside the code; degrees are
// for reports and for the paper's figures (beta in degrees, phi in Table 2).
#pragma once

#include <numbers>

namespace demcal::exp::analysis {

constexpr double deg_from_rad(double rad) {
  return rad * 180.0 / std::numbers::pi;
}
constexpr double rad_from_deg(double deg) {
  return deg * std::numbers::pi / 180.0;
}

}  // namespace demcal::exp::analysis
