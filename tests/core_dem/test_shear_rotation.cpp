// The rotation of stored tangential vectors into the new contact plane. References: the
// exact formula (project onto the plane, twist, rescale by sqrt(|v|^2 / |t|^2) with a unit
// normal) and its invariants (the result lies in the plane and keeps the stored magnitude).
// Also the lane-wise loads and listing of the contact kernel (lanes.hpp), against element-by-
// element reads.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <cstring>
#include <vector>

#include "demcal/dem/lanes.hpp"
#include "demcal/dem/shear_rotation.hpp"

namespace demcal::dem {
namespace {

// A stored shear vector lying in the plane of an old normal, and a new normal tilted from it
// by `tilt` rad; d is the new centre-to-centre vector (length `len`).
Vec3 normalized(const Vec3& a) { return a * (1.0 / norm(a)); }

struct Case {
  Vec3 v, d;
  double spin_d;
};

Case make_case(std::mt19937_64& rng, double tilt, double twist) {
  std::normal_distribution<double> g(0.0, 1.0);
  const Vec3 n_old = normalized(Vec3{g(rng), g(rng), g(rng)});
  Vec3 s = Vec3{g(rng), g(rng), g(rng)};
  s = normalized(s - n_old * dot(s, n_old));  // in the old plane
  Vec3 a = Vec3{g(rng), g(rng), g(rng)};
  a = normalized(a - n_old * dot(a, n_old));  // tilt direction
  const Vec3 n_new = normalized(n_old * std::cos(tilt) + a * std::sin(tilt));
  const double len = 2e-3 + 8e-3 * std::uniform_real_distribution<double>(0, 1)(rng);
  const double mag = std::pow(10.0, std::uniform_real_distribution<double>(-3, 3)(rng));
  return {s * mag, n_new * len, twist * len};
}

TEST(ShearRotation, MatchesTheExactFormulaFromTinyToLargeTilts) {
  std::mt19937_64 rng(7);
  double worst_small = 0.0, worst_large = 0.0;
  for (double tilt : {1e-9, 1e-6, 1e-4, 3e-3, 1e-2, 0.1, 0.5}) {
    for (double twist : {0.0, 1e-6, 1e-3}) {
      for (int k = 0; k < 2000; ++k) {
        const Case c = make_case(rng, tilt, twist);
        const double len2 = norm2(c.d), len = std::sqrt(len2);
        const Vec3 exact = rotate_into_plane(c.v, c.d * (1.0 / len), c.spin_d / len);
        const Vec3 fast = rotate_into_plane_d(c.v, c.d, 1.0 / len2, c.spin_d);
        const double rel = norm(fast - exact) / norm(exact);
        double& worst = tilt < 3e-3 && twist < 3e-3 ? worst_small : worst_large;
        worst = std::max(worst, rel);
        // Invariants: in the new plane, and the stored magnitude kept.
        EXPECT_LT(std::abs(dot(fast, c.d)) / (norm(fast) * len), 1e-14);
        EXPECT_NEAR(norm(fast) / norm(c.v), 1.0, 1e-14) << "tilt " << tilt << " twist " << twist;
      }
    }
  }
  // Both branches (series below e = 1e-4, the exact formula above) agree with the exact
  // rotation to rounding: the series' dropped terms are below 3e-17 relative.
  EXPECT_LT(worst_small, 1e-14);
  EXPECT_LT(worst_large, 1e-14);
}

TEST(ShearRotation, ZeroStaysZeroAndAVectorAlongTheNormalVanishes) {
  const Vec3 d{0.0, 0.0, 3e-3};
  EXPECT_EQ(norm2(rotate_into_plane_d(Vec3{}, d, 1.0 / norm2(d), 1e-9)), 0.0);
  // A stored vector along the new normal has no in-plane part to keep.
  EXPECT_EQ(norm2(rotate_into_plane_d(Vec3{0.0, 0.0, 5.0}, d, 1.0 / norm2(d), 0.0)), 0.0);
}


// The contact kernel's lane form of the rotation (lanewise::rotate_lanes) against the scalar
// rotate_into_plane_d, bit for bit, on the cases above (both branches), a zero vector and a
// vector along the normal (t = 0). This file is compiled with -ffp-contract=off, as world.cpp.
TEST(ShearRotation, LaneFormMatchesTheScalarBitwise) {
  using namespace lanewise;
  std::mt19937_64 rng(11);
  std::vector<Case> cases;
  for (double tilt : {1e-9, 1e-4, 1e-2, 0.5})
    for (double twist : {0.0, 1e-3})
      for (int k = 0; k < 500; ++k) cases.push_back(make_case(rng, tilt, twist));
  cases.push_back({Vec3{}, Vec3{0, 0, 3e-3}, 1e-9});
  cases.push_back({Vec3{0, 0, -5.0}, Vec3{0, 0, 3e-3}, 0.0});
  cases.push_back({Vec3{-0.0, 0.0, 5.0}, Vec3{0, 0, -3e-3}, 2e-9});
  int exact_branch = 0;
  for (std::size_t c0 = 0; c0 < cases.size(); c0 += kLanes) {
    auto lane = [&](std::size_t k) { return cases[std::min(c0 + k, cases.size() - 1)]; };
    const V3 v{lanewise::lanes([&](std::size_t k) { return lane(k).v.x; }),
               lanewise::lanes([&](std::size_t k) { return lane(k).v.y; }),
               lanewise::lanes([&](std::size_t k) { return lane(k).v.z; })};
    const V3 d{lanewise::lanes([&](std::size_t k) { return lane(k).d.x; }),
               lanewise::lanes([&](std::size_t k) { return lane(k).d.y; }),
               lanewise::lanes([&](std::size_t k) { return lane(k).d.z; })};
    const VD inv_d2 = lanewise::lanes([&](std::size_t k) { return 1.0 / norm2(lane(k).d); });
    const VD spin_d = lanewise::lanes([&](std::size_t k) { return lane(k).spin_d; });
    const V3 r = rotate_lanes(v, d, inv_d2, spin_d);
    for (std::size_t k = 0; k < kLanes && c0 + k < cases.size(); ++k) {
      const Case& c = cases[c0 + k];
      const Vec3 want = rotate_into_plane_d(c.v, c.d, 1.0 / norm2(c.d), c.spin_d);
      const Vec3 got{r.x[k], r.y[k], r.z[k]};
      EXPECT_EQ(std::memcmp(&want, &got, sizeof(Vec3)), 0)
          << "case " << c0 + k << ": " << got.x << " " << got.y << " " << got.z << " against "
          << want.x << " " << want.y << " " << want.z;
      const Vec3 t = c.v - c.d * (dot(c.v, c.d) / norm2(c.d));
      if (norm2(c.v) > 0 && std::abs(norm2(c.v) - norm2(t)) >= 1e-4 * norm2(c.v)) ++exact_branch;
    }
  }
  EXPECT_GT(exact_branch, 500);  // the exact formula's arm is exercised, not only the series
}

// Reference: the records read element by element. gather_rows8 gives elements 0-2 and 4-6 of
// each lane's 8-double row (the kernel's velocity records), whatever the row order.
TEST(LaneLoads, RowGatherEqualsElementReads) {
  using namespace lanewise;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> rows(8 * 64);
  for (double& x : rows) x = u(rng);
  std::uniform_int_distribution<std::uint32_t> pick(0, 63);
  for (int trial = 0; trial < 200; ++trial) {
    std::uint32_t idx[kLanes];
    for (std::size_t k = 0; k < kLanes; ++k) idx[k] = pick(rng);
    VD out[6];
    gather_rows8(rows.data(), idx, out[0], out[1], out[2], out[3], out[4], out[5]);
    for (std::size_t k = 0; k < kLanes; ++k)
      for (std::size_t e = 0; e < 6; ++e)
        EXPECT_EQ(out[e][k], rows[8 * idx[k] + (e < 3 ? e : e + 1)]) << "lane " << k << " output " << e;
  }
}

// Reference: the lane-by-lane listing it replaces. For every mask of a full lane group,
// store_listed puts the set lanes' slot numbers first, in order, and a 0/1 flag per lane.
TEST(LaneLoads, ListingOfAFullGroupEqualsTheLaneByLaneListing) {
  using namespace lanewise;
  for (unsigned mask = 0; mask < (1u << kLanes); ++mask) {
    std::uint32_t act[kLanes], want_act[kLanes];
    std::uint8_t listed[kLanes], want_listed[kLanes];
    std::size_t n = 0;
    for (std::size_t k = 0; k < kLanes; ++k) {
      want_listed[k] = static_cast<std::uint8_t>(mask >> k & 1u);
      if (mask >> k & 1u) want_act[n++] = 1000 + static_cast<std::uint32_t>(k);
    }
    store_listed(mask, 1000, act, listed);
    for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(act[k], want_act[k]) << "mask " << mask;
    for (std::size_t k = 0; k < kLanes; ++k) EXPECT_EQ(listed[k], want_listed[k]) << "mask " << mask;
    EXPECT_EQ(static_cast<std::size_t>(__builtin_popcount(mask)), n);
  }
}

}  // namespace
}  // namespace demcal::dem
