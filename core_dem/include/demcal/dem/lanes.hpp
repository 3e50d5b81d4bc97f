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
// GCC 12 reports its own AVX-512 intrinsics' placeholder operands as maybe-uninitialized, or
// (the unpacks of gather_rows8 inlined into a test) uninitialized: false positives inside the
// headers, silenced for those headers only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
#include <experimental/simd>
#if defined(__AVX__)
#include <immintrin.h>
#endif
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
#if defined(__AVX__) && !defined(__AVX512F__)  // 4 lanes only (AVX-512 has 8)
  if constexpr (kLanes == 4) {
    // x, y of each element by a 128-bit load (elements 0 with 2, 1 with 3), then unpacks; z
    // element by element. (A 256-bit load would read past the last element.)
    auto xy = [&](std::size_t k) {
      return _mm_loadu_pd(p + 3 * static_cast<std::size_t>(idx[k]));
    };
    const __m256d a = _mm256_insertf128_pd(_mm256_castpd128_pd256(xy(0)), xy(2), 1);
    const __m256d b = _mm256_insertf128_pd(_mm256_castpd128_pd256(xy(1)), xy(3), 1);
    return {VD(_mm256_unpacklo_pd(a, b)), VD(_mm256_unpackhi_pd(a, b)), gather(p + 2, idx, 3)};
  }
#endif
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


// Four consecutive doubles per lane at base + stride * idx[k] (a packed record such as x, y,
// z, r), transposed into four lane vectors. With AVX-512 (8 lanes) by eight 256-bit loads
// and twelve shuffles instead of 32 element loads; with AVX2 (4 lanes) by eight 128-bit
// loads and four unpacks instead of 16 (callgrind, `high`, 1 thread: the bonded contact
// pass 1,202.5 M -> 1,138.8 M instructions); otherwise element by element. Loads only: the
// same values either way.
// Each form is chosen by the preprocessor, not by `if constexpr` alone: outside a template
// both arms of an `if constexpr` are compiled, and the 4-lane form does not compile for 8
// lanes (sessions 12-15 built on AVX2 hosts only; session 16's AVX-512 host failed).
[[gnu::always_inline]] inline void gather4(const double* base, const std::uint32_t* idx,
                                           std::size_t stride, VD& a, VD& b, VD& c, VD& d) {
#if defined(__AVX512F__)
  if constexpr (kLanes == 8) {
    auto row = [&](std::size_t k) {
      return _mm256_loadu_pd(base + stride * static_cast<std::size_t>(idx[k]));
    };
    const __m512d z0 = _mm512_insertf64x4(_mm512_castpd256_pd512(row(0)), row(4), 1);
    const __m512d z1 = _mm512_insertf64x4(_mm512_castpd256_pd512(row(1)), row(5), 1);
    const __m512d z2 = _mm512_insertf64x4(_mm512_castpd256_pd512(row(2)), row(6), 1);
    const __m512d z3 = _mm512_insertf64x4(_mm512_castpd256_pd512(row(3)), row(7), 1);
    // t0 = x0 x1 z0 z1 | x4 x5 z4 z5, t1 = y0 y1 d0 d1 | ..., t2, t3 the same for 2, 3, 6, 7.
    const __m512d t0 = _mm512_unpacklo_pd(z0, z1), t1 = _mm512_unpackhi_pd(z0, z1);
    const __m512d t2 = _mm512_unpacklo_pd(z2, z3), t3 = _mm512_unpackhi_pd(z2, z3);
    const __m512i lo = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0);
    const __m512i hi = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);
    a = VD(_mm512_permutex2var_pd(t0, lo, t2));
    b = VD(_mm512_permutex2var_pd(t1, lo, t3));
    c = VD(_mm512_permutex2var_pd(t0, hi, t2));
    d = VD(_mm512_permutex2var_pd(t1, hi, t3));
    return;
  }
#endif
#if defined(__AVX__) && !defined(__AVX512F__)  // 4 lanes (8 with AVX-512, above)
  if constexpr (kLanes == 4) {
    // Each record's halves (x, y) and (z, r) by 128-bit loads, two records per register
    // (0 with 2, 1 with 3), then one unpack per output.
    auto half = [&](std::size_t k, std::size_t h) {
      return _mm_loadu_pd(base + stride * static_cast<std::size_t>(idx[k]) + 2 * h);
    };
    auto pair = [&](std::size_t k, std::size_t h) {
      return _mm256_insertf128_pd(_mm256_castpd128_pd256(half(k, h)), half(k + 2, h), 1);
    };
    const __m256d lo0 = pair(0, 0), lo1 = pair(1, 0);  // x0 y0 | x2 y2, x1 y1 | x3 y3
    const __m256d hi0 = pair(0, 1), hi1 = pair(1, 1);  // z0 r0 | z2 r2, z1 r1 | z3 r3
    a = VD(_mm256_unpacklo_pd(lo0, lo1));
    b = VD(_mm256_unpackhi_pd(lo0, lo1));
    c = VD(_mm256_unpacklo_pd(hi0, hi1));
    d = VD(_mm256_unpackhi_pd(hi0, hi1));
    return;
  }
#endif
  a = gather(base, idx, stride);
  b = gather(base + 1, idx, stride);
  c = gather(base + 2, idx, stride);
  d = gather(base + 3, idx, stride);
}

// Two records of four per 8-double row (the velocity records: v, pad, omega, pad): a, b, c
// from elements 0-2 and d, e, f from 4-6 of each lane's row. With AVX-512 one 64-byte load
// per row and an 8 x 8 transpose without the pads' outputs (20 shuffles), instead of two
// gather4 (16 half-row loads and 24 shuffles); otherwise two gather4. Loads only: the same
// values either way.
[[gnu::always_inline]] inline void gather_rows8(const double* base, const std::uint32_t* idx,
                                                VD& a, VD& b, VD& c, VD& d, VD& e, VD& f) {
#if defined(__AVX512F__)
  if constexpr (kLanes == 8) {
    auto row = [&](std::size_t k) {
      return _mm512_loadu_pd(base + 8 * static_cast<std::size_t>(idx[k]));
    };
    const __m512d r0 = row(0), r1 = row(1), r2 = row(2), r3 = row(3);
    const __m512d r4 = row(4), r5 = row(5), r6 = row(6), r7 = row(7);
    // t0 = r0[0] r1[0] r0[2] r1[2] r0[4] r1[4] r0[6] r1[6], t1 the odd elements; and so on.
    const __m512d t0 = _mm512_unpacklo_pd(r0, r1), t1 = _mm512_unpackhi_pd(r0, r1);
    const __m512d t2 = _mm512_unpacklo_pd(r2, r3), t3 = _mm512_unpackhi_pd(r2, r3);
    const __m512d t4 = _mm512_unpacklo_pd(r4, r5), t5 = _mm512_unpackhi_pd(r4, r5);
    const __m512d t6 = _mm512_unpacklo_pd(r6, r7), t7 = _mm512_unpackhi_pd(r6, r7);
    // u0 = elements 0 and 4 of rows 0-3, u1 elements 2 and 6, u2 elements 1 and 5 (the
    // odd 3 and 7 are the pads); u4-u6 the same for rows 4-7.
    const __m512d u0 = _mm512_shuffle_f64x2(t0, t2, 0x88), u1 = _mm512_shuffle_f64x2(t0, t2, 0xDD);
    const __m512d u2 = _mm512_shuffle_f64x2(t1, t3, 0x88);
    const __m512d u4 = _mm512_shuffle_f64x2(t4, t6, 0x88), u5 = _mm512_shuffle_f64x2(t4, t6, 0xDD);
    const __m512d u6 = _mm512_shuffle_f64x2(t5, t7, 0x88);
    a = VD(_mm512_shuffle_f64x2(u0, u4, 0x88));
    d = VD(_mm512_shuffle_f64x2(u0, u4, 0xDD));
    b = VD(_mm512_shuffle_f64x2(u2, u6, 0x88));
    e = VD(_mm512_shuffle_f64x2(u2, u6, 0xDD));
    c = VD(_mm512_shuffle_f64x2(u1, u5, 0x88));
    f = VD(_mm512_shuffle_f64x2(u1, u5, 0xDD));
    return;
  }
#endif
  VD pad;
  gather4(base, idx, 8, a, b, c, pad);
  gather4(base + 4, idx, 8, d, e, f, pad);
}

// A full lane group's listing: the slots c + k whose bit k is set in mask, in order, at
// act[0, popcount(mask)), and listed[k] = bit k for k < kLanes. Writes kLanes entries of act
// and of listed. With AVX-512 a compress of the slot numbers and a byte spread of the mask;
// otherwise lane by lane.
[[gnu::always_inline]] inline void store_listed(unsigned mask, std::uint32_t c, std::uint32_t* act,
                                                std::uint8_t* listed) {
#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__BMI2__)
  if constexpr (kLanes == 8) {
    const __m256i slots = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(c)),
                                           _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(act),
                        _mm256_maskz_compress_epi32(static_cast<__mmask8>(mask), slots));
    const unsigned long long bytes = _pdep_u64(mask, 0x0101010101010101ULL);
    __builtin_memcpy(listed, &bytes, 8);
    return;
  }
#endif
  std::size_t na = 0;
  for (std::size_t k = 0; k < kLanes; ++k) {
    const unsigned bit = mask >> k & 1u;
    listed[k] = static_cast<std::uint8_t>(bit);
    act[na] = c + static_cast<std::uint32_t>(k);
    na += bit;
  }
}

template <class T>
[[gnu::always_inline]] inline VD gather_from(const std::vector<T>& v, const std::uint32_t* idx) {
  return lanes([&](std::size_t k) { return static_cast<double>(v[idx[k]]); });
}

}  // namespace demcal::dem::lanewise
