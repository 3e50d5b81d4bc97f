// Carrying a contact's stored tangential vectors (shear force, bond shear force and bending
// moment) from the last step's contact plane into this step's: remove the component along
// the new normal, turn by the twist about it, and restore the magnitude.
#pragma once

#include <cmath>

#include "demcal/dem/vec3.hpp"

namespace demcal::dem {

// Rotates a stored tangential vector into the plane normal to n and keeps its magnitude
// (the tilt of the contact plane), then turns it about n by the mean spin (the twist).
inline Vec3 rotate_into_plane(const Vec3& v, const Vec3& n, double twist_angle) {
  const double mag2 = norm2(v);
  if (mag2 == 0.0) return v;
  Vec3 t = v - n * dot(v, n);
  t += cross(n, t) * twist_angle;
  const double t2 = norm2(t);
  if (t2 == 0.0) return Vec3{};
  return t * std::sqrt(mag2 / t2);
}

// The same rotation for a ball-ball contact, written for a short dependency chain: the
// plane is given by the unnormalised d = x_j - x_i with inv_d2 = 1 / |d|^2 (a division that
// runs beside the sqrt of |d|^2, not after it), and spin_d = dt/2 (w_i + w_j).d, so the
// twist angle (w_i + w_j).n dt/2 is spin_d / |d|. The magnitude is restored by the series
// sqrt(mag2 / t2) = (1 - e)^(-1/2) = 1 + e/2 + 3e^2/8 + 5e^3/16 + O(e^4), with
// e = (mag2 - t2) / mag2, whose 1 / mag2 comes from the stored vector alone; for |e| below
// 1e-4 the dropped terms are under 3e-17 relative (e is about the squared tilt less the
// squared twist per step, and may be negative; about 1e-10 in a triaxial test), and larger
// |e| takes the exact formula. Measured (session 5): the
// sqrt-then-divide and divide-then-sqrt chains it replaces were ~20 % of the contact loop.
[[gnu::always_inline]] inline Vec3 rotate_into_plane_d(const Vec3& v, const Vec3& d,
                                                       double inv_d2, double spin_d) {
  const double mag2 = norm2(v);
  if (mag2 == 0.0) return v;
  const double inv_mag2 = 1.0 / mag2;
  Vec3 t = v - d * (dot(v, d) * inv_d2);
  t += cross(d, t) * (spin_d * inv_d2);
  const double t2 = norm2(t);
  const double e = (mag2 - t2) * inv_mag2;
  if (std::abs(e) < 1e-4) return t * (1.0 + e * (0.5 + e * (0.375 + e * 0.3125)));
  if (t2 == 0.0) return Vec3{};
  return t * std::sqrt(mag2 / t2);
}

}  // namespace demcal::dem
