// Linear contact law against closed-form answers: the undamped and damped linear oscillator
// (contact duration pi sqrt(m_eff/kn), restitution exp(-beta pi / sqrt(1 - beta^2))), rigid
// body impact mechanics for oblique sliding impact, and sliding-to-rolling transition of a
// sphere on a plane (classical result t = 2 u0 / (7 mu g), v = 5 u0 / 7).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "demcal/dem/world.hpp"

namespace demcal::dem {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double R = 0.01, RHO = 2500.0, E_STAR = 1e8;

LinearLaw law_with(double mu, double beta_n) {
  LinearLaw l;
  l.effective_modulus = E_STAR;
  l.kappa = 1.0;
  l.friction = mu;
  l.beta_n = beta_n;
  return l;
}

struct ImpactResult {
  double duration = 0.0;
  double restitution = 0.0;
};

// Two equal spheres approach head-on at +-v0; duration counted over steps with overlap.
ImpactResult head_on_pair(double beta_n, double dt) {
  World w;
  w.settings.local_damping = 0.0;
  w.settings.fixed_dt = dt;
  w.ball_law = law_with(0.0, beta_n);
  const double v0 = 0.5;
  w.bodies.add_sphere({-R - 1e-5, 0, 0}, R, RHO, {v0, 0, 0});
  w.bodies.add_sphere({R + 1e-5, 0, 0}, R, RHO, {-v0, 0, 0});
  long in_contact = 0;
  bool touched = false;
  for (long s = 0; s < 2000000; ++s) {
    w.step();
    const bool c = norm(w.bodies.pos[1] - w.bodies.pos[0]) < 2 * R;
    if (c) {
      ++in_contact;
      touched = true;
    } else if (touched) {
      break;
    }
  }
  const double v_rel = w.bodies.vel[1].x - w.bodies.vel[0].x;
  return {static_cast<double>(in_contact) * dt, v_rel / (2 * v0)};
}

ImpactResult sphere_on_plane(double beta_n, double dt) {
  World w;
  w.settings.local_damping = 0.0;
  w.settings.fixed_dt = dt;
  PlaneWall p;
  p.normal = {0, 0, 1};
  p.law = law_with(0.0, beta_n);
  w.planes.push_back(p);
  const double v0 = 0.5;
  w.bodies.add_sphere({0, 0, R + 1e-5}, R, RHO, {0, 0, -v0});
  long in_contact = 0;
  bool touched = false;
  for (long s = 0; s < 2000000; ++s) {
    w.step();
    const bool c = w.bodies.pos[0].z < R;
    if (c) {
      ++in_contact;
      touched = true;
    } else if (touched) {
      break;
    }
  }
  return {static_cast<double>(in_contact) * dt, w.bodies.vel[0].z / v0};
}

double sphere_mass() {
  return RHO * 4.0 / 3.0 * kPi * R * R * R;
}

TEST(LinearContact, HeadOnDurationAndElasticRestitution) {
  // Reference: undamped linear oscillator, half period pi sqrt(m_eff / kn), m_eff = m / 2,
  // kn = pi r^2 E* / (2R) (deformability method, DESIGN.md §4).
  const double kn = kPi * R * R * E_STAR / (2 * R);
  const double t_c = kPi * std::sqrt(0.5 * sphere_mass() / kn);
  const ImpactResult r = head_on_pair(0.0, t_c / 4000);
  EXPECT_NEAR(r.duration / t_c, 1.0, 5e-3);
  EXPECT_NEAR(r.restitution, 1.0, 1e-3);
}

TEST(LinearContact, HeadOnDashpotRestitution) {
  // Reference: damped linear oscillator, e = exp(-beta pi / sqrt(1 - beta^2)).
  const double kn = kPi * R * R * E_STAR / (2 * R);
  const double t_c = kPi * std::sqrt(0.5 * sphere_mass() / kn);
  for (double beta : {0.05, 0.2, 0.5}) {
    const ImpactResult r = head_on_pair(beta, t_c / 4000);
    const double e = std::exp(-beta * kPi / std::sqrt(1 - beta * beta));
    EXPECT_NEAR(r.restitution / e, 1.0, 1e-2) << "beta " << beta;
  }
}

TEST(LinearContact, SphereOnPlaneFacetStiffness) {
  // Reference: oscillator with the facet stiffness kn = pi R E* and m_eff = m.
  const double kn = kPi * R * E_STAR;
  const double t_c = kPi * std::sqrt(sphere_mass() / kn);
  const ImpactResult r = sphere_on_plane(0.0, t_c / 4000);
  EXPECT_NEAR(r.duration / t_c, 1.0, 5e-3);
  EXPECT_NEAR(r.restitution, 1.0, 1e-3);
  const double beta = 0.3;
  const ImpactResult d = sphere_on_plane(beta, t_c / 4000);
  EXPECT_NEAR(d.restitution / std::exp(-beta * kPi / std::sqrt(1 - beta * beta)), 1.0, 1e-2);
}

TEST(LinearContact, ObliqueSlidingImpactOnPlane) {
  // Reference: rigid-body impulse theory with Coulomb friction in gross sliding:
  // v_t' = v_t - mu (1+e) v_n, omega' = (5/2) mu (1+e) v_n / R (e = 1, no dashpot).
  const double mu = 0.3, vn = 1.0, vt = 5.0;
  World w;
  w.settings.local_damping = 0.0;
  const double kn = kPi * R * E_STAR;
  w.settings.fixed_dt = kPi * std::sqrt(sphere_mass() / kn) / 4000;
  PlaneWall p;
  p.normal = {0, 0, 1};
  p.law = law_with(mu, 0.0);
  w.planes.push_back(p);
  w.bodies.add_sphere({0, 0, R + 1e-5}, R, RHO, {vt, 0, -vn});
  bool touched = false;
  for (long s = 0; s < 1000000; ++s) {
    w.step();
    if (w.bodies.pos[0].z < R)
      touched = true;
    else if (touched)
      break;
  }
  const double e = w.bodies.vel[0].z / vn;
  EXPECT_NEAR(e, 1.0, 2e-3);
  const double vt_expected = vt - mu * (1 + e) * vn;
  const double w_expected = 2.5 * mu * (1 + e) * vn / R;
  EXPECT_NEAR(w.bodies.vel[0].x / vt_expected, 1.0, 0.02);
  // Sliding in +x on a floor turns the sphere about +y.
  EXPECT_NEAR(w.bodies.omega[0].y / w_expected, 1.0, 0.02);
}

TEST(LinearContact, SlidingSphereStartsRolling) {
  // Reference: a sphere launched sliding (u0, no spin) on a plane under gravity rolls without
  // slip from t = 2 u0 / (7 mu g) on, at speed 5 u0 / 7.
  const double mu = 0.3, g = 9.81, u0 = 1.0;
  World w;
  w.settings.local_damping = 0.0;
  w.settings.gravity = {0, 0, -g};
  w.settings.fixed_dt = 2e-6;
  PlaneWall p;
  p.normal = {0, 0, 1};
  p.law = law_with(mu, 0.7);  // a normal dashpot settles the bounce of the resting contact
  w.planes.push_back(p);
  const double m = sphere_mass();
  const double kn = kPi * R * E_STAR;
  w.bodies.add_sphere({0, 0, R - m * g / kn}, R, RHO, {u0, 0, 0});
  const double t_roll = 2 * u0 / (7 * mu * g);
  double t_found = -1.0;
  while (w.time() < 2 * t_roll) {
    w.step();
    const double slip = w.bodies.vel[0].x - w.bodies.omega[0].y * R;
    if (t_found < 0 && slip < 1e-3 * u0) t_found = w.time();
  }
  EXPECT_NEAR(t_found / t_roll, 1.0, 0.01);
  EXPECT_NEAR(w.bodies.vel[0].x / (5.0 * u0 / 7.0), 1.0, 0.01);
}


// History is reset when a contact opens (PFC deletes the contact): after an oblique impact the
// pair's shear force must be zero in the first step it is apart, even when that step starts
// with a neighbour rebuild (here every step does). Before the rebuild carried fn over, such
// a pair kept its last shear, and a later contact of the two started from it. Both kernels.
TEST(LinearContact, ShearHistoryIsClearedWhenAPairSeparatesInARebuildStep) {
  for (bool reference : {false, true}) {
    World w;
    w.settings.local_damping = 0.0;
    w.settings.fixed_dt = 2e-6;
    w.settings.reference_kernel = reference;
    w.ball_law = law_with(0.5, 0.0);
    w.bodies.add_sphere({-R - 1e-5, 0, 0}, R, RHO, {0.5, 0.2, 0});
    w.bodies.add_sphere({R + 1e-5, 0, 0}, R, RHO, {-0.5, -0.2, 0});
    bool touched = false, checked = false;
    double shear_in_contact = 0.0;
    for (long s = 0; s < 200000 && !checked; ++s) {
      // Whether the step's force pass sees the pair touching: the positions it starts from.
      const bool in = norm(w.bodies.pos[1] - w.bodies.pos[0]) < 2 * R;
      w.invalidate();  // a rebuild at the start of every step
      w.step();
      const BallContacts& c = w.contacts();
      ASSERT_EQ(c.size(), 1u);
      if (in) {
        touched = true;
        shear_in_contact = std::max(shear_in_contact, norm(c.shear[0]));
      } else if (touched) {
        EXPECT_EQ(norm2(c.shear[0]), 0.0) << (reference ? "reference" : "vector") << " kernel";
        EXPECT_EQ(c.fn[0], 0.0);
        checked = true;
      }
    }
    EXPECT_TRUE(checked);
    EXPECT_GT(shear_in_contact, 0.0);  // the impact did load the shear spring
  }
}

}  // namespace
}  // namespace demcal::dem
