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
inline Springs ball_ball_springs(const LinearLaw& law, double ri, double rj) {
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
struct BondGeometry {
  double radius = 0.0;   // Rb
  double area = 0.0;     // A = pi Rb^2
  double inertia = 0.0;  // I = pi Rb^4 / 4
  double polar = 0.0;    // J = 2 I
  double kn = 0.0;       // per unit area, Pa/m
  double ks = 0.0;
};

inline BondGeometry bond_geometry(const ParallelBondLaw& law, double ri, double rj) {
  BondGeometry g;
  g.radius = law.radius_multiplier * std::min(ri, rj);
  g.area = std::numbers::pi * g.radius * g.radius;
  g.inertia = 0.25 * std::numbers::pi * g.radius * g.radius * g.radius * g.radius;
  g.polar = 2.0 * g.inertia;
  g.kn = law.effective_modulus / (ri + rj);
  g.ks = g.kn / law.kappa;
  return g;
}

}  // namespace demcal::dem
