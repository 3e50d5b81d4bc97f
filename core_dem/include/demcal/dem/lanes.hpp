// Lane-wise (SIMD) forms of the engine's vector algebra for the vectorised contact kernel
// (world.cpp, slot_chunk): std::experimental::simd at the machine's native width, a Vec3 per
// lane as three lanes-wide components, per-lane selects and element gathers, and the shear
// rotation. Each operation is the scalar one lane by lane, in the same order, so with
// -ffp-contract=off a lane's result has the scalar form's bits (ShearRotation.LaneForm*).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__GNUC__) && !defined(__clang__)
// GCC 12 reports its own AVX-512 intrinsics' placeholder operands as maybe-uninitialized
// (a false positive inside the header): silenced for that header only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <experimental/simd>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include "demcal/dem/vec3.hpp"

namespace demcal::dem::lanewise {

// The lanes: the machine's native width (8 doubles with AVX-512, 4 with AVX2, 2 with SSE2).
// Lanes are independent, so the width changes speed only, never a value.
using VD = std::experimental::native_simd<double>;
constexpr std::size_t kLanes = VD::size();
using VM = VD::mask_type;

// Three lanes-wide components: a Vec3 per lane.
struct V3 {
  VD x, y, z;
};
[[gnu::always_inline]] inline V3 operator+(const V3& a, const V3& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
[[gnu::always_inline]] inline V3 operator-(const V3& a, const V3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
[[gnu::always_inline]] inline V3 operator*(const V3& a, const VD& s) {
  return {a.x * s, a.y * s, a.z * s};
}
[[gnu::always_inline]] inline VD dot(const V3& a, const V3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
[[gnu::always_inline]] inline V3 cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
// c ? a : b per lane.
[[gnu::always_inline]] inline VD select(const VM& c, const VD& a, const VD& b) {
  VD r = b;
  std::experimental::where(c, r) = a;
  return r;
}
[[gnu::always_inline]] inline V3 select(const VM& c, const V3& a, const V3& b) {
  return {select(c, a.x, b.x), select(c, a.y, b.y), select(c, a.z, b.z)};
}
template <class F>
[[gnu::always_inline]] inline VD lanes(F&& f) {
  return VD([&](auto k) { return f(static_cast<std::size_t>(k)); });
}
// v[idx[k] * stride] per lane, for a lane index array. (AVX-512 hardware gathers here were
// measured within noise of these element loads: 12.50 against 12.29 M ball-steps/s.)
[[gnu::always_inline]] inline VD gather(const double* v, const std::uint32_t* idx,
                                        std::size_t stride = 1) {
  return lanes([&](std::size_t k) { return v[static_cast<std::size_t>(idx[k]) * stride]; });
}
[[gnu::always_inline]] inline V3 gather3(const Vec3* v, const std::uint32_t* idx) {
  const double* p = &v[0].x;
  return {gather(p, idx, 3), gather(p + 1, idx, 3), gather(p + 2, idx, 3)};
}

// rotate_into_plane_d lane by lane, every arm computed (the exact formula only where a
// lane needs it).
[[gnu::always_inline]] inline V3 rotate_lanes(const V3& v, const V3& d, const VD& inv_d2,
                                              const VD& spin_d) {
  const VD zero = 0.0, one = 1.0;
  const VD mag2 = dot(v, v);
  const VM has = mag2 != zero;
  const VD inv_mag2 = one / select(has, mag2, one);
  V3 t = v - d * (dot(v, d) * inv_d2);
  t = t + cross(d, t) * (spin_d * inv_d2);
  const VD t2 = dot(t, t);
  const VD e = (mag2 - t2) * inv_mag2;
  const VD series = 1.0 + e * (0.5 + e * (0.375 + e * 0.3125));
  const VM small = std::experimental::abs(e) < 1e-4;
  VD factor = series;
  if (!std::experimental::all_of(small || !has)) {
    const VM t_pos = t2 > zero;
    const VD exact = select(t_pos, std::experimental::sqrt(mag2 / select(t_pos, t2, one)), zero);
    factor = select(small, series, exact);
  }
  // The scalar form returns +0 for t = 0 (e is then 1, the exact arm); t * 0 could be -0.
  const VM t_zero = !small && t2 == zero;
  return select(has, select(t_zero, V3{zero, zero, zero}, t * factor), v);
}

template <class T>
[[gnu::always_inline]] inline VD gather_from(const std::vector<T>& v, const std::uint32_t* idx) {
  return lanes([&](std::size_t k) { return static_cast<double>(v[idx[k]]); });
}

}  // namespace demcal::dem::lanewise
