#pragma once
// An allowed interval for a config value, and the sentence that explains a violation.
// Used by ConfigNode; the bounds are in SI units like the values they check.
#include <limits>
#include <string>

#include "demcal/io/units.hpp"

namespace demcal::io {

// [lo, hi] by default; an open end excludes its bound. Infinite bounds mean "no limit".
// Write Range{.lo = 0, .lo_open = true} or use the helpers below.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Range positive() { return Range{.lo = 0.0, .lo_open = true}; }            // > 0
  static Range non_negative() { return Range{.lo = 0.0}; }                         // >= 0
  static Range closed(double lo, double hi) { return Range{.lo = lo, .hi = hi}; }  // [lo, hi]
  static Range at_least(double lo) { return Range{.lo = lo}; }                     // >= lo

  bool contains(double v) const;
  // The rule in words with bounds printed in `dim`: "> 0 Pa", "in [0, 1]", "<= 90 deg".
  // Empty if the range has no limits.
  std::string describe(Dim dim) const;
};

}  // namespace demcal::io
