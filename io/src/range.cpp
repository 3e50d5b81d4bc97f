// Range membership and its description for validation messages.
#include "demcal/io/range.hpp"

#include <cmath>

namespace demcal::io {

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::describe(Dim dim) const {
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    return std::string("in ") + (lo_open ? "(" : "[") + format_quantity(lo, dim) + ", " +
           format_quantity(hi, dim) + (hi_open ? ")" : "]");
  }
  if (has_lo) return std::string(lo_open ? "> " : ">= ") + format_quantity(lo, dim);
  if (has_hi) return std::string(hi_open ? "< " : "<= ") + format_quantity(hi, dim);
  return "";
}

}  // namespace demcal::io
