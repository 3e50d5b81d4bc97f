// Rigid clumps: mass properties of overlapping spheres against the exact lens integrals and a
// seeded Monte Carlo; torque-free flight against Euler's equations integrated by RK4 (and the
// conserved angular momentum and energy); a clump at rest on a plane under gravity; momentum
// exchange with a free sphere; no contact inside a clump; thread-count independence.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <numbers>
#include <random>

#include "demcal/dem/world.hpp"

namespace demcal::dem {
namespace {

constexpr double kPi = std::numbers::pi;

// Exact integral of a polynomial of degree <= 5 on [a, b] (3-point Gauss-Legendre).
template <class F>
double gauss3(F f, double a, double b) {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a), x = std::sqrt(0.6);
  return h * (5.0 / 9.0 * f(c - h * x) + 8.0 / 9.0 * f(c) + 5.0 / 9.0 * f(c + h * x));
}

struct Exact {
  double volume, axial, transverse;  // per unit density, about the union's centroid
};

// Two spheres of radius r, centres d apart: union = 2 spheres - lens. The lens is two caps
// back to back (|z| <= r - d/2, disc radius^2 = r^2 - (|z| + d/2)^2); its volume and moments
// are polynomial disc integrals, integrated exactly. Volume also from the closed form.
Exact two_sphere_union(double r, double d) {
  const double vs = 4.0 / 3.0 * kPi * r * r * r;
  const double h = r - 0.5 * d;
  auto rho2 = [&](double z) { return r * r - (z + 0.5 * d) * (z + 0.5 * d); };
  const double v_lens = 2.0 * gauss3([&](double z) { return kPi * rho2(z); }, 0.0, h);
  const double v_closed = kPi * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12.0;
  EXPECT_NEAR(v_lens, v_closed, 1e-12 * vs);
  const double ia_lens =
      2.0 * gauss3([&](double z) { return 0.5 * kPi * rho2(z) * rho2(z); }, 0.0, h);
  const double it_lens =
      2.0 * gauss3([&](double z) { return 0.25 * kPi * rho2(z) * rho2(z) + kPi * rho2(z) * z * z; },
                   0.0, h);
  const double is = 0.4 * vs * r * r;
  return {2 * vs - v_lens, 2 * is - ia_lens, 2 * (is + vs * 0.25 * d * d) - it_lens};
}

TEST(ClumpProperties, TwoOverlappingSpheresMatchExactLensIntegrals) {
  // Reference: inclusion-exclusion with the lens integrals above. The shape is turned and
  // shifted so the principal frame has to be found, not read off the axes.
  const double r = 0.01, d = 0.012;
  const Exact ex = two_sphere_union(r, d);
  const Vec3 axis = Vec3{1.0, 2.0, -0.5} * (1.0 / norm(Vec3{1.0, 2.0, -0.5}));
  const Vec3 shift{0.3, -0.1, 0.05};
  ClumpShape s;
  s.centre = {shift - axis * (0.5 * d), shift + axis * (0.5 * d)};
  s.radius = {r, r};
  const UnionProperties p = union_properties(s);
  // Measured relative errors at 800 columns: volume 3e-7, moments 1.7e-6 to 3.7e-6 (the
  // silhouette edge); 2e-5 leaves room and still fails a lens counted twice (1.5 % of V).
  EXPECT_NEAR(p.volume, ex.volume, 2e-5 * ex.volume);
  EXPECT_NEAR(norm(p.centroid - shift), 0.0, 1e-6 * r);
  // Ascending moments: the axial one is the smallest for an elongated shape.
  EXPECT_NEAR(p.principal.x, ex.axial, 2e-5 * ex.axial);
  EXPECT_NEAR(p.principal.y, ex.transverse, 2e-5 * ex.transverse);
  EXPECT_NEAR(p.principal.z, ex.transverse, 2e-5 * ex.transverse);
  // The first principal axis is the line of centres.
  EXPECT_NEAR(std::abs(dot(rotate(p.axes, Vec3{1, 0, 0}), axis)), 1.0, 1e-9);
}

TEST(ClumpProperties, ThreeUnequalSpheresMatchMonteCarlo) {
  // Reference: a seeded 4e6-point Monte Carlo of the same union (independent code path).
  ClumpShape s;
  s.centre = {{0, 0, 0}, {0.008, 0.002, 0}, {0.003, 0.007, 0.004}};
  s.radius = {0.006, 0.005, 0.0045};
  const UnionProperties p = union_properties(s);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(-0.006, 0.013), uy(-0.006, 0.0115), uz(-0.006, 0.0085);
  const double box = 0.019 * 0.0175 * 0.0145;
  const long n = 4000000;
  double m0 = 0;
  std::array<double, 3> m1{};
  std::array<double, 6> m2{};
  for (long k = 0; k < n; ++k) {
    const Vec3 x{ux(rng), uy(rng), uz(rng)};
    bool in = false;
    for (int c = 0; c < 3 && !in; ++c) in = norm2(x - s.centre[c]) < s.radius[c] * s.radius[c];
    if (!in) continue;
    m0 += 1;
    m1 = {m1[0] + x.x, m1[1] + x.y, m1[2] + x.z};
    m2 = {m2[0] + x.x * x.x, m2[1] + x.y * x.y, m2[2] + x.z * x.z,
          m2[3] + x.x * x.y, m2[4] + x.x * x.z, m2[5] + x.y * x.z};
  }
  const double v = box * m0 / n;
  // 1-sigma of the hit fraction f = 0.26 at 4e6 points: sqrt((1 - f) / (f n)) = 8.4e-4.
  EXPECT_NEAR(p.volume, v, 4 * 8.4e-4 * v);
  const Vec3 c{m1[0] / m0, m1[1] / m0, m1[2] / m0};
  // MC centroid scatter: sigma_x / sqrt(hits) = 4e-6 m per axis; measured 6.8e-6 m (norm).
  EXPECT_NEAR(norm(p.centroid - c), 0.0, 2e-5);
  // Inertia about the centroid along the principal axes found: I_k = e^T I e.
  auto inertia_along = [&](const Vec3& e) {
    const double xx = m2[0] / m0 - c.x * c.x, yy = m2[1] / m0 - c.y * c.y,
                 zz = m2[2] / m0 - c.z * c.z;
    const double xy = m2[3] / m0 - c.x * c.y, xz = m2[4] / m0 - c.x * c.z,
                 yz = m2[5] / m0 - c.y * c.z;
    const Vec3 Ie{(yy + zz) * e.x - xy * e.y - xz * e.z, -xy * e.x + (xx + zz) * e.y - yz * e.z,
                  -xz * e.x - yz * e.y + (xx + yy) * e.z};
    return v * dot(e, Ie);
  };
  const Vec3 pm = p.principal;
  const double mc[3] = {inertia_along(rotate(p.axes, {1, 0, 0})),
                        inertia_along(rotate(p.axes, {0, 1, 0})),
                        inertia_along(rotate(p.axes, {0, 0, 1}))};
  // Measured MC scatter of the moments over seeds 7..11: at most 0.11 %, about 0.08 % (1
  // sigma); 0.5 % is 6 sigma.
  EXPECT_NEAR(pm.x, mc[0], 5e-3 * pm.x);
  EXPECT_NEAR(pm.y, mc[1], 5e-3 * pm.y);
  EXPECT_NEAR(pm.z, mc[2], 5e-3 * pm.z);
  EXPECT_LT(pm.x, pm.y);  // asymmetric
  EXPECT_LT(pm.y, pm.z);
}

ClumpShape asymmetric_shape() {
  ClumpShape s;
  s.centre = {{0, 0, 0}, {0.009, 0, 0}, {0.002, 0.006, 0}};
  s.radius = {0.005, 0.004, 0.003};
  return s;
}

TEST(ClumpDynamics, TorqueFreeAsymmetricTopFollowsEulerEquations) {
  // Reference: Euler's equations I dw/dt = -w x (I w) in the principal frame, integrated by
  // RK4 at dt/20; and the invariants |L| (world) and kinetic energy.
  const ClumpShape s = asymmetric_shape();
  const UnionProperties p = union_properties(s);
  World w;
  w.settings.local_damping = 0.0;
  w.settings.fixed_dt = 2e-5;
  const Vec3 v0{0.1, -0.05, 0.02};
  const Vec3 w0{3.0, 40.0, 2.0};  // near the intermediate axis: strongly non-trivial motion
  const Quat q0 = normalized(Quat{0.9, 0.1, -0.3, 0.2});
  w.add_clump(s, p, 2500.0, {0, 0, 0}, q0, v0, w0);
  const Clumps& C = w.clumps;
  const Vec3 L0 = C.ang_mom[0];
  const Energies e0 = w.energies();
  const long steps = 25000;  // 0.5 s, about 3 turns
  w.step(steps);
  EXPECT_EQ(w.contacts().size(), 0u) << "members of one clump must not be paired";
  // No torque: L is conserved to rounding.
  EXPECT_NEAR(norm(C.ang_mom[0] - L0), 0.0, 1e-12 * norm(L0));
  // The centroid moves uniformly.
  const double t = w.time();
  EXPECT_NEAR(norm(C.pos[0] - v0 * t), 0.0, 1e-12);
  // Energy: the scheme's error is bounded and O(dt^2); measured 3.2e-7 relative here.
  const Energies e1 = w.energies();
  EXPECT_NEAR(e1.kinetic, e0.kinetic, 3e-6 * e0.kinetic);

  // RK4 in the body frame from the body-frame angular velocity at t = 0 (add_clump sets L
  // from w0 in the orientation q0); the engine's body-frame velocity at t is I^-1 R^T L.
  const Vec3 I = C.inertia[0];
  auto rhs = [&](const Vec3& om) {
    return Vec3{(I.y - I.z) * om.y * om.z / I.x, (I.z - I.x) * om.z * om.x / I.y,
                (I.x - I.y) * om.x * om.y / I.z};
  };
  Vec3 om = rotate_inverse(normalized(q0 * p.axes), w0);
  const double h = t / (20.0 * steps);
  for (long k = 0; k < 20 * steps; ++k) {
    const Vec3 k1 = rhs(om), k2 = rhs(om + k1 * (0.5 * h)), k3 = rhs(om + k2 * (0.5 * h)),
               k4 = rhs(om + k3 * h);
    om += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
  }
  const Vec3 Lb = rotate_inverse(C.orient[0], C.ang_mom[0]);
  const Vec3 om_dem{Lb.x / I.x, Lb.y / I.y, Lb.z / I.z};
  // Measured difference 1.5e-7 of |w| after 0.5 s (phase error of the O(dt^2) scheme).
  EXPECT_NEAR(norm(om_dem - om), 0.0, 1e-5 * norm(om));
  // The motion must really have left its start (an intermediate-axis spin flips): measured
  // |w(t) - w(0)| = 0.77 |w(0)|, so a scheme without the gyroscopic term fails above.
  EXPECT_GT(norm(om - rotate_inverse(normalized(q0 * p.axes), w0)), 0.1 * norm(w0));
}

TEST(ClumpDynamics, ClumpRestsOnPlaneWithoutDrift) {
  // Reference: static equilibrium. Three equal spheres in a flat triangle dropped onto a plane
  // under gravity with local damping: afterwards the plane carries the weight m g, the
  // centroid sits at r - m g / (3 kn), and it neither slides nor turns.
  ClumpShape s;
  s.centre = {{0, 0, 0}, {0.008, 0, 0}, {0.004, 0.007, 0}};
  s.radius = {0.005, 0.005, 0.005};
  const UnionProperties p = union_properties(s);
  World w;
  w.settings.gravity = {0, 0, -9.81};
  w.settings.local_damping = 0.7;
  PlaneWall floor;
  floor.normal = {0, 0, 1};
  floor.law.effective_modulus = 1e8;
  floor.law.friction = 0.5;
  floor.area = 1.0;
  w.planes.push_back(floor);
  // Slightly tilted and above the plane, so it has to land and settle.
  w.add_clump(s, p, 2650.0, {0.1, 0.2, 0.0058}, rotation_quat({0.02, -0.03, 0.4}));
  w.step(40000);
  const Clumps& C = w.clumps;
  const double mg = C.mass[0] * 9.81;
  EXPECT_NEAR(w.planes[0].normal_force, mg, 1e-6 * mg);
  const double kn = kPi * 0.005 * floor.law.effective_modulus;  // ball-facet kn = pi R E*
  const double z_eq = 0.005 - mg / (3 * kn);
  EXPECT_NEAR(C.pos[0].z, z_eq, 1e-9);
  const Vec3 x1 = C.pos[0];
  const Quat q1 = C.orient[0];
  w.step(20000);
  EXPECT_LT(norm(C.pos[0] - x1), 1e-12) << "a resting clump must not creep";
  const Quat q2 = C.orient[0];
  EXPECT_NEAR(std::abs(q1.w * q2.w + q1.x * q2.x + q1.y * q2.y + q1.z * q2.z), 1.0, 1e-12);
}

TEST(ClumpDynamics, CollisionWithSphereConservesMomentum) {
  // Reference: conservation of linear and angular momentum (about the origin) in an
  // undamped frictional collision between a clump and a free sphere, off-centre so the clump
  // is set spinning through its member's contact torque.
  const ClumpShape s = asymmetric_shape();
  const UnionProperties p = union_properties(s);
  World w;
  w.settings.local_damping = 0.0;
  w.ball_law.effective_modulus = 1e7;
  w.ball_law.friction = 0.4;
  w.add_clump(s, p, 2500.0, {0, 0, 0}, Quat{}, {0, 0, 0}, {0, 0, 0});
  const std::size_t ball =
      w.bodies.add_sphere({0.03, 0.004, 0.001}, 0.004, 2500.0, {-1.0, 0.0, 0.1}, {0, 0, 5.0});
  auto momenta = [&](Vec3& P, Vec3& L) {
    const Clumps& C = w.clumps;
    // Velocities live at half steps; a fixed-dt leapfrog keeps P exact at any instant.
    P = C.vel[0] * C.mass[0] + w.bodies.vel[ball] * w.bodies.mass[ball];
    const double rb = w.bodies.radius[ball];
    L = C.ang_mom[0] + cross(C.pos[0], C.vel[0] * C.mass[0]) +
        cross(w.bodies.pos[ball], w.bodies.vel[ball] * w.bodies.mass[ball]) +
        w.bodies.omega[ball] * (0.4 * w.bodies.mass[ball] * rb * rb);
  };
  w.settings.fixed_dt = 1e-6;
  Vec3 P0, L0, P1, L1;
  w.step(1);
  momenta(P0, L0);
  w.step(30000);  // through the contact and apart
  momenta(P1, L1);
  EXPECT_GT(norm(w.clumps.vel[0]), 0.05) << "the sphere must have hit the clump";
  EXPECT_GT(norm(w.clumps.omega[0]), 1.0) << "an off-centre hit must spin the clump";
  EXPECT_NEAR(norm(P1 - P0), 0.0, 1e-12 * norm(P0));
  // Angular momentum about the origin: positions and velocities are half a step apart in a
  // leapfrog, so L is conserved only to O(dt) per contact; measured 5e-13 relative.
  EXPECT_NEAR(norm(L1 - L0), 0.0, 1e-10 * norm(L0));
}

TEST(ClumpDynamics, SameResultAtOneAndTwoThreads) {
  // Reference: bitwise equality (fixed-order sums). A heap of clumps and spheres in a box.
  const ClumpShape s = asymmetric_shape();
  const UnionProperties p = union_properties(s);
  auto run = [&](int threads) {
    World w;
    w.settings.threads = threads;
    w.settings.gravity = {0, 0, -9.81};
    w.ball_law.effective_modulus = 1e7;
    w.ball_law.friction = 0.5;
    LinearLaw wall;
    wall.effective_modulus = 1e7;
    const Vec3 normals[5] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
    for (const Vec3& n : normals) {
      PlaneWall pw;
      pw.normal = n;
      pw.point = Vec3{n.x < 0 ? 0.1 : 0.0, n.y < 0 ? 0.1 : 0.0, 0.0};
      pw.law = wall;
      pw.area = 0.01;
      w.planes.push_back(pw);
    }
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < 60; ++k) {
      const Vec3 x{0.015 + 0.07 * u(rng), 0.015 + 0.07 * u(rng), 0.02 + 0.3 * u(rng)};
      if (k % 3 == 0)
        w.bodies.add_sphere(x, 0.004, 2500.0);
      else
        w.add_clump(s, p, 2500.0, x, rotation_quat({u(rng), u(rng), u(rng)}));
    }
    w.settings.max_overlap_fraction = 1e9;  // random placement starts with overlaps
    w.step(3000);
    return w;
  };
  const World a = run(1), b = run(2);
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  EXPECT_EQ(0,
            std::memcmp(a.bodies.pos.data(), b.bodies.pos.data(), a.bodies.size() * sizeof(Vec3)));
  EXPECT_EQ(0, std::memcmp(a.clumps.orient.data(), b.clumps.orient.data(),
                           a.clumps.size() * sizeof(Quat)));
}

}  // namespace
}  // namespace demcal::dem
