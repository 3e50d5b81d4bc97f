// Parallel bond against its definition (PFC3D 5.0 linear parallel bond, DESIGN.md §4): a
// kinematically driven pair breaks in tension at pb_ten, in shear at pb_coh - sigma tan(pb_fa),
// in bending through the moment term; afterwards it acts as a linear contact. And objectivity:
// a rigid rotation of a loaded bonded pair leaves every force magnitude unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "demcal/dem/world.hpp"

namespace demcal::dem {
namespace {

constexpr double R = 0.005, RHO = 2150.0;
constexpr std::uint8_t kKinematic = kFixTranslation | kFixRotation;

World bonded_pair(double gap) {
  World w;
  w.settings.local_damping = 0.0;
  w.settings.fixed_dt = 1e-6;
  w.ball_law.effective_modulus = 1e8;
  w.ball_law.friction = 0.5;
  ParallelBondLaw b;
  b.effective_modulus = 1e8;
  b.kappa = 1.0;
  b.tensile_strength = 1e6;
  b.cohesion = 1e6;
  b.friction_angle = 30.0 * std::numbers::pi / 180.0;
  w.bond_law = b;
  w.bodies.add_sphere({0, 0, 0}, R, RHO, {}, {}, kKinematic);
  w.bodies.add_sphere({2 * R + gap, 0, 0}, R, RHO, {}, {}, kKinematic);
  EXPECT_EQ(w.install_bonds(1e-4), 1);
  return w;
}

struct BreakRecord {
  double sigma = 0, tau = 0, sigma_n = 0;
  bool broke = false;
};

// Steps until the bond breaks; returns the bond stresses of the last intact step.
BreakRecord run_to_break(World& w, long max_steps) {
  const BondGeometry g = bond_geometry(*w.bond_law, R, R);
  BreakRecord last;
  for (long s = 0; s < max_steps; ++s) {
    w.step();
    const BallContacts& c = w.contacts();
    if (!c.bonded[0]) {
      last.broke = true;
      return last;
    }
    last.sigma_n = c.bond_fn[0] / g.area;
    last.sigma = last.sigma_n + norm(c.bond_mb[0]) * g.radius / g.inertia;
    last.tau = norm(c.bond_fs[0]) / g.area + std::abs(c.bond_mt[0]) * g.radius / g.polar;
  }
  return last;
}

TEST(ParallelBond, InstallsWithZeroForceAndBreaksInTension) {
  World w = bonded_pair(0.0);
  w.step();
  EXPECT_EQ(norm(w.contacts().force[0]), 0.0);  // no force jump at installation
  w.bodies.vel[1] = {1e-3, 0, 0};
  const BreakRecord r = run_to_break(w, 1000000);
  ASSERT_TRUE(r.broke);
  EXPECT_NEAR(r.sigma / w.bond_law->tensile_strength, 1.0, 0.01);
  EXPECT_EQ(w.bonds_broken(), 1);
}

TEST(ParallelBond, BreaksInShearAtCoulombStrength) {
  World w = bonded_pair(0.0);
  const BondGeometry g = bond_geometry(*w.bond_law, R, R);
  // Preload in tension to 0.3 pb_ten, then shear.
  const double target = 0.3 * w.bond_law->tensile_strength;
  const double dx = target / g.kn;
  w.bodies.vel[1] = {1e-3, 0, 0};
  w.step(static_cast<long>(std::round(dx / (1e-3 * 1e-6))));
  w.bodies.vel[1] = {0, 1e-3, 0};
  const BreakRecord r = run_to_break(w, 1000000);
  ASSERT_TRUE(r.broke);
  // Shearing j by s also separates the pair by s^2 / (2 d): measured +1.1 % of the preload at
  // break here, so the preload is checked to 2 %; the strength uses the actual sigma_n.
  EXPECT_NEAR(r.sigma_n / target, 1.0, 0.02);
  const double strength = w.bond_law->cohesion - r.sigma_n * std::tan(w.bond_law->friction_angle);
  EXPECT_NEAR(r.tau / strength, 1.0, 0.01);
}

TEST(ParallelBond, BendingMomentBreaksTheBond) {
  World w = bonded_pair(0.0);
  ParallelBondLaw b = *w.bond_law;
  b.cohesion = 1e8;  // shear strength out of reach: the moment term must break it
  w.bond_law = b;
  w.bodies.omega[1] = {0, 0, 0.2};
  const BreakRecord r = run_to_break(w, 2000000);
  ASSERT_TRUE(r.broke);
  EXPECT_NEAR(r.sigma / b.tensile_strength, 1.0, 0.01);
  EXPECT_LT(std::abs(r.sigma_n), 0.05 * b.tensile_strength);  // it was the moment, not Fn
}

TEST(ParallelBond, AfterBreakingActsAsLinearContact) {
  World w = bonded_pair(0.0);
  w.bodies.vel[1] = {1e-2, 0, 0};
  ASSERT_TRUE(run_to_break(w, 1000000).broke);
  w.step(100);
  EXPECT_EQ(norm(w.contacts().force[0]), 0.0);  // separated: no tension left
  // Push into overlap: the force is the linear kn * overlap.
  w.bodies.pos[1] = {2 * R - 1e-5, 0, 0};
  w.bodies.vel[1] = {};
  w.step();
  const Springs s = ball_ball_springs(w.ball_law, R, R);
  EXPECT_NEAR(w.contacts().force[0].x / (s.kn * 1e-5), 1.0, 1e-9);
}

TEST(ParallelBond, RigidRotationIsObjective) {
  // Load a bonded, overlapping pair in compression, shear and bending, then rotate the pair
  // rigidly (exact positions, consistent rigid velocities and spins).
  World w = bonded_pair(0.0);
  w.bodies.vel[1] = {-1e-3, 2e-3, 1e-3};
  w.bodies.omega[1] = {0.3, -0.2, 0.5};
  w.step(2000);
  w.bodies.vel[1] = {};
  w.bodies.omega[1] = {};
  w.step();
  const BallContacts& c = w.contacts();
  ASSERT_TRUE(c.bonded[0]);
  const double f0 = norm(c.force[0]), s0 = norm(c.shear[0]), b0 = norm(c.bond_fs[0]);
  const double mb0 = norm(c.bond_mb[0]), mt0 = std::abs(c.bond_mt[0]), fn0 = c.bond_fn[0];
  ASSERT_GT(s0, 0.0);
  ASSERT_GT(mb0, 0.0);
  const Vec3 axis = Vec3{1, 2, 3} * (1.0 / std::sqrt(14.0));
  const double rate = 2.0;  // rad/s
  const Vec3 center = (w.bodies.pos[0] + w.bodies.pos[1]) * 0.5;
  Vec3 rel[2] = {w.bodies.pos[0] - center, w.bodies.pos[1] - center};
  const long steps = 5000;
  const double dt = w.settings.fixed_dt;
  for (long s = 1; s <= steps; ++s) {
    for (int k = 0; k < 2; ++k) {
      w.bodies.vel[k] = cross(axis * rate, w.bodies.pos[k] - center);
      w.bodies.omega[k] = axis * rate;
    }
    w.step();
    // Exact rigid rotation by angle rate * t (Rodrigues), overriding the integrated position.
    const double a = rate * dt * static_cast<double>(s);
    for (int k = 0; k < 2; ++k) {
      const Vec3 v = rel[k];
      w.bodies.pos[k] = center + v * std::cos(a) + cross(axis, v) * std::sin(a) +
                        axis * (dot(axis, v) * (1 - std::cos(a)));
    }
  }
  EXPECT_NEAR(norm(c.force[0]) / f0, 1.0, 1e-9);
  EXPECT_NEAR(norm(c.shear[0]) / s0, 1.0, 1e-9);
  EXPECT_NEAR(norm(c.bond_fs[0]) / b0, 1.0, 1e-9);
  EXPECT_NEAR(norm(c.bond_mb[0]) / mb0, 1.0, 1e-9);
  EXPECT_NEAR(std::abs(c.bond_mt[0]) / std::max(mt0, 1e-300), mt0 > 0 ? 1.0 : 0.0, 1e-9);
  EXPECT_NEAR(c.bond_fn[0] / fn0, 1.0, 1e-9);
}


// The kernel's square-root-free failure test against the stress formulas as written
// (DESIGN.md §4: sigma = Fn/A + beta |Mb| Rb/I >= pb_ten, tau = |Fs|/A + beta |Mt| Rb/J >=
// pb_coh - (Fn/A) tan(pb_fa)), and the geometry's reciprocals against A, I and J. Cases
// within 1e-9 of a threshold are skipped: there the two forms may round either way.
TEST(ParallelBond, SquareRootFreeFailureTestMatchesTheStressFormulas) {
  ParallelBondLaw law;
  law.tensile_strength = 2e6;
  law.cohesion = 3e6;
  law.friction_angle = 25.0 * std::numbers::pi / 180.0;
  law.radius_multiplier = 0.8;
  law.moment_factor = 0.7;
  const double tan_fa = std::tan(law.friction_angle);
  unsigned long long state = 12345;
  auto uniform = [&](double lo, double hi) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  int broke = 0, held = 0;
  for (int k = 0; k < 20000; ++k) {
    const double ri = uniform(1e-3, 1e-2), rj = uniform(1e-3, 1e-2);
    const BondGeometry g = bond_geometry(law, ri, rj);
    ASSERT_NEAR(g.inv_area * g.area, 1.0, 1e-15);
    ASSERT_NEAR(g.radius_by_i * g.inertia / g.radius, 1.0, 1e-15);
    ASSERT_NEAR(g.radius_by_j * g.polar / g.radius, 1.0, 1e-15);
    const double scale = g.area * law.tensile_strength;  // a force at the strength
    const double fn = uniform(-1.5, 1.5) * scale;
    const Vec3 fs{uniform(-1, 1) * scale, uniform(-1, 1) * scale, uniform(-1, 1) * scale};
    const double mt = uniform(-1, 1) * scale * g.radius;
    const Vec3 mb{uniform(-1, 1) * scale * g.radius, uniform(-1, 1) * scale * g.radius, 0.0};
    const double sigma = fn / g.area + law.moment_factor * norm(mb) * g.radius / g.inertia;
    const double tau = norm(fs) / g.area + law.moment_factor * std::abs(mt) * g.radius / g.polar;
    const double strength_s = law.cohesion - (fn / g.area) * tan_fa;
    if (std::abs(sigma - law.tensile_strength) < 1e-9 * law.tensile_strength ||
        std::abs(tau - strength_s) < 1e-9 * law.cohesion)
      continue;
    const bool expect = sigma >= law.tensile_strength || tau >= strength_s;
    EXPECT_EQ(bond_fails(law, tan_fa, g, fn, norm2(fs), mt, norm2(mb)), expect) << "case " << k;
    (expect ? broke : held) += 1;
  }
  EXPECT_GT(broke, 1000);  // both outcomes are exercised
  EXPECT_GT(held, 1000);
}

}  // namespace
}  // namespace demcal::dem
