// PFC-style local damping of a force or moment: each component is reduced by alpha times its
// magnitude against the sign of the matching velocity component (Cundall 1987).
#pragma once

#include <cmath>

#include "demcal/dem/vec3.hpp"

namespace demcal::dem {

inline double sgn(double v) {
  return (v > 0.0) - (v < 0.0);
}

// f - alpha |f| sgn(v), component by component; f itself when alpha is 0.
inline Vec3 locally_damped(const Vec3& f, const Vec3& v, double alpha) {
  Vec3 fd = f;
  if (alpha > 0.0) {
    fd.x -= alpha * std::abs(f.x) * sgn(v.x);
    fd.y -= alpha * std::abs(f.y) * sgn(v.y);
    fd.z -= alpha * std::abs(f.z) * sgn(v.z);
  }
  return fd;
}

}  // namespace demcal::dem
