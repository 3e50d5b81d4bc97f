// Parameters of the contact laws (PFC3D 5.0 linear and linear parallel bond) and the
// stiffness rules that turn them into springs. Parameters are immutable during a run;
// per-contact history lives in BallContacts / WallContacts.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace demcal::dem {

// Linear model: Fn = kn * overlap (no tension), incremental shear capped at mu * Fn, optional
// dashpots with critical damping ratios beta_n, beta_s. Stiffness either from the
// deformability method (kn = A E* / L, ks = kn / kappa*) or given directly.
struct LinearLaw {
  bool direct_stiffness = false;   // true: kn_direct/ks_direct; false: deformability method
  double effective_modulus = 0.0;  // E*, Pa
  double kappa = 1.0;              // kappa* = kn / ks
  double kn_direct = 0.0;          // N/m
  double ks_direct = 0.0;          // N/m
  double friction = 0.0;           // mu
  double beta_n = 0.0;             // normal dashpot ratio
  double beta_s = 0.0;             // shear dashpot ratio (inactive while sliding)
};

// Parallel bond in parallel with the linear model (ball-ball only).
struct ParallelBondLaw {
  double effective_modulus = 0.0;  // bond E*, Pa
  double kappa = 1.0;              // bond kappa*
  double tensile_strength = 0.0;   // pb_ten, Pa
  double cohesion = 0.0;           // pb_coh, Pa
  double friction_angle = 0.0;     // pb_fa, rad
  double radius_multiplier = 1.0;  // lambda: Rb = lambda * min(Ri, Rj)
  double moment_factor = 1.0;      // beta in the stress formulas
};

struct Springs {
  double kn = 0.0;
  double ks = 0.0;
};

// Ball-ball: A = pi r^2, r = min(Ri, Rj), L = Ri + Rj (DESIGN.md §4).
// Always inlined, so inside the contact kernel it is compiled under world.cpp's
// -ffp-contract=off (a copy made in another file could fuse a product). kn is divided by L,
// not multiplied by 1 / L: that rounding moved the sanitizer build's trajectory of
// Assembly.FrictionlessUndampedConservesEnergy from 0.08 % to 5.6 % drift (see there).
[[gnu::always_inline]] inline Springs ball_ball_springs(const LinearLaw& law, double ri,
                                                        double rj) {
  if (law.direct_stiffness) return {law.kn_direct, law.ks_direct};
  const double r = std::min(ri, rj);
  const double kn = std::numbers::pi * r * r * law.effective_modulus / (ri + rj);
  return {kn, kn / law.kappa};
}

// Ball-facet: r = R, L = R, so kn = pi R E*.
inline Springs ball_wall_springs(const LinearLaw& law, double r) {
  if (law.direct_stiffness) return {law.kn_direct, law.ks_direct};
  const double kn = std::numbers::pi * r * law.effective_modulus;
  return {kn, kn / law.kappa};
}

// Bond geometry and stiffness for a pair: kn_b = Eb* / L per unit area, ks_b = kn_b / kappa_b.
// The reciprocals are what the stress formulas divide by, formed from one division 1 / Rb.
struct BondGeometry {
  double radius = 0.0;          // Rb
  double area = 0.0;            // A = pi Rb^2
  double inertia = 0.0;         // I = pi Rb^4 / 4
  double polar = 0.0;           // J = 2 I
  double inv_area = 0.0;        // 1 / A
  double radius_by_i = 0.0;     // Rb / I = 4 / (pi Rb^3)
  double radius_by_j = 0.0;     // Rb / J = 2 / (pi Rb^3)
  double kn = 0.0;              // per unit area, Pa/m
  double ks = 0.0;
};

[[gnu::always_inline]] inline BondGeometry bond_geometry(const ParallelBondLaw& law, double ri,
                                                         double rj, double inv_len) {
  BondGeometry g;
  g.radius = law.radius_multiplier * std::min(ri, rj);
  g.area = std::numbers::pi * g.radius * g.radius;
  g.inertia = 0.25 * std::numbers::pi * g.radius * g.radius * g.radius * g.radius;
  g.polar = 2.0 * g.inertia;
  const double inv_r = 1.0 / g.radius;
  const double inv_r3_pi = inv_r * inv_r * inv_r * std::numbers::inv_pi;
  g.inv_area = inv_r * inv_r * std::numbers::inv_pi;
  g.radius_by_i = 4.0 * inv_r3_pi;
  g.radius_by_j = 2.0 * inv_r3_pi;
  g.kn = law.effective_modulus * inv_len;
  g.ks = g.kn * (1.0 / law.kappa);
  return g;
}
inline BondGeometry bond_geometry(const ParallelBondLaw& law, double ri, double rj) {
  return bond_geometry(law, ri, rj, 1.0 / (ri + rj));
}

// The bond's failure test (PFC3D's linear parallel bond, DESIGN.md §4): it breaks when
//   sigma = Fn / A + beta |Mb| Rb / I >= tensile_strength, or
//   tau = |Fs| / A + beta |Mt| Rb / J >= cohesion - (Fn / A) tan(phi_b),
// with Fn the tension. Both are tested without a square root: a |v| >= R is R <= 0 or
// a^2 |v|^2 >= R^2 (a >= 0), the same decision but where rounding ties it.
[[gnu::always_inline]] inline bool bond_fails(const ParallelBondLaw& law, double tan_fa,
                                              const BondGeometry& g, double fn, double fs2,
                                              double mt, double mb2) {
  const double sigma_n = fn * g.inv_area;
  const double r_t = law.tensile_strength - sigma_n;  // what the bending may add
  const double a_t = law.moment_factor * g.radius_by_i;
  if (r_t <= 0.0 || a_t * a_t * mb2 >= r_t * r_t) return true;
  const double r_s =
      law.cohesion - sigma_n * tan_fa - law.moment_factor * std::abs(mt) * g.radius_by_j;
  return r_s <= 0.0 || g.inv_area * g.inv_area * fs2 >= r_s * r_s;
}

}  // namespace demcal::dem
