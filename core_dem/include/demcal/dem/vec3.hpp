// A plain 3-vector of doubles for the engine's inner loops: trivially copyable, no alignment
// requirement, so arrays of it are compact field arrays (structure of arrays for bodies).
#pragma once

#include <cmath>

namespace demcal::dem {

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;

  constexpr Vec3() = default;
  constexpr Vec3(double x_, double y_, double z_) : x(x_), y(y_), z(z_) {}

  constexpr Vec3& operator+=(const Vec3& o) {
    x += o.x;
    y += o.y;
    z += o.z;
    return *this;
  }
  constexpr Vec3& operator-=(const Vec3& o) {
    x -= o.x;
    y -= o.y;
    z -= o.z;
    return *this;
  }
  constexpr Vec3& operator*=(double s) {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
  constexpr double operator[](int k) const { return k == 0 ? x : (k == 1 ? y : z); }
};

// The binary operators build their result from components (the same operations as the
// compound ones, so the same bits): returning `a += b` made GCC 12 copy the vector through
// the stack with two 8-byte stores and a 16-byte load, a store-forwarding stall that took
// 30 % of the body update's samples (perf annotate, session 8).
constexpr Vec3 operator+(const Vec3& a, const Vec3& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
constexpr Vec3 operator-(const Vec3& a, const Vec3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
constexpr Vec3 operator-(const Vec3& a) {
  return {-a.x, -a.y, -a.z};
}
constexpr Vec3 operator*(const Vec3& a, double s) {
  return {a.x * s, a.y * s, a.z * s};
}
constexpr Vec3 operator*(double s, const Vec3& a) {
  return {a.x * s, a.y * s, a.z * s};
}
constexpr double dot(const Vec3& a, const Vec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
constexpr double norm2(const Vec3& a) {
  return dot(a, a);
}
inline double norm(const Vec3& a) {
  return std::sqrt(dot(a, a));
}
// Component by component into an array element: in the body update, `arr[b] = v` was lowered
// through a stack copy (two 8-byte stores read back as one 16-byte load, a store-forwarding
// stall: 21 % of the update's samples in perf annotate, session 8).
inline void store(Vec3& dst, const Vec3& v) {
  dst.x = v.x;
  dst.y = v.y;
  dst.z = v.z;
}
inline bool is_finite(const Vec3& a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

}  // namespace demcal::dem
