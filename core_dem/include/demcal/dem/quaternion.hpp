// Unit quaternions for rigid-body orientation (clumps): rotation of vectors, composition and
// the exponential update by an angular velocity. Spheres never use them.
#pragma once

#include <cmath>

#include "demcal/dem/vec3.hpp"

namespace demcal::dem {

// q = (w, x, y, z), |q| = 1, maps body-frame vectors to the world frame.
struct Quat {
  double w = 1.0, x = 0.0, y = 0.0, z = 0.0;
};

constexpr Quat operator*(const Quat& a, const Quat& b) {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

inline Quat normalized(const Quat& q) {
  const double s = 1.0 / std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w * s, q.x * s, q.y * s, q.z * s};
}

// R(q) v (body -> world).
constexpr Vec3 rotate(const Quat& q, const Vec3& v) {
  const Vec3 u{q.x, q.y, q.z};
  const Vec3 t = cross(u, v) * 2.0;
  return v + t * q.w + cross(u, t);
}

// R(q)^T v (world -> body).
constexpr Vec3 rotate_inverse(const Quat& q, const Vec3& v) {
  return rotate(Quat{q.w, -q.x, -q.y, -q.z}, v);
}

// The rotation by angle |phi| about phi / |phi| (world frame), as a quaternion.
inline Quat rotation_quat(const Vec3& phi) {
  const double a = norm(phi);
  if (a < 1e-12) return normalized(Quat{1.0, 0.5 * phi.x, 0.5 * phi.y, 0.5 * phi.z});
  const double s = std::sin(0.5 * a) / a;
  return {std::cos(0.5 * a), phi.x * s, phi.y * s, phi.z * s};
}

}  // namespace demcal::dem
