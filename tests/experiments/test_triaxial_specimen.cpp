// The generated triaxial specimen, its bonds and the ball counts of the fidelity levels.
// References: brute-force geometry recomputed here from the specimen's positions and radii
// (porosity, containment, pairs within the bond gap), and the paper's 194,232 balls at full
// scale (Weng et al. 2013, DESIGN.md §5).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "demcal/dem/world.hpp"
#include "test_triaxial_helpers.hpp"

namespace demcal::exp {
namespace {

constexpr double kPi = std::numbers::pi;

long brute_force_bond_pairs(const std::vector<dem::Vec3>& pos, const std::vector<double>& radius,
                            double gap) {
  long n = 0;
  for (std::size_t i = 0; i < pos.size(); ++i)
    for (std::size_t j = i + 1; j < pos.size(); ++j)
      if (dem::norm(pos[j] - pos[i]) - radius[i] - radius[j] <= gap) ++n;
  return n;
}

// The specimen in a world with the scene's laws and the specimen's platens and cylinder (the
// walls as run_triaxial builds them).
dem::World specimen_world(const Scene& scene, const Specimen& spec, bool walls) {
  dem::World w;
  w.settings.local_damping = scene.numerics.local_damping;
  w.settings.dt_safety = scene.numerics.timestep_safety;
  w.ball_law = scene.materials.ball_ball;
  w.bond_law = scene.materials.bond;
  if (walls) add_triaxial_walls(w, spec.cylinder_radius, spec.height, scene.materials.ball_facet);
  for (std::size_t b = 0; b < spec.pos.size(); ++b)
    w.bodies.add_sphere(spec.pos[b], spec.radius[b], scene.materials.density);
  return w;
}

// Reference: O(N^2) count of ball pairs with gap <= bond gap in the generated specimen.
TEST(TriaxialSpecimen, BondCountEqualsBruteForcePairsWithinBondGap) {
  const Scene scene = testing::group_b();
  ASSERT_TRUE(scene.materials.bonded);
  const auto spec = testing::cached_specimen(scene);
  const double gap = scene.materials.bond_gap;
  dem::World w = specimen_world(scene, *spec, false);
  const long installed = w.install_bonds(gap);
  const long expected = brute_force_bond_pairs(spec->pos, spec->radius, gap);
  EXPECT_GT(expected, 0);
  EXPECT_EQ(installed, expected);
  EXPECT_EQ(w.bonds_intact(), expected);
  // A larger gap than the neighbour skin (0.4 x the smallest radius by default) must still
  // find every pair: install_bonds searches again then.
  dem::World wide = specimen_world(scene, *spec, false);
  const double wide_gap = 4e-3;
  EXPECT_EQ(wide.install_bonds(wide_gap),
            brute_force_bond_pairs(spec->pos, spec->radius, wide_gap));
}

// Reference: the same brute-force count, but after the world has stepped (neighbour lists
// built earlier and bodies moved since), as in the protocol where bonds are installed after
// equilibration with the test's laws.
TEST(TriaxialSpecimen, BondCountAfterSteppingEqualsBruteForce) {
  const Scene scene = testing::group_b();
  const auto spec = testing::cached_specimen(scene);
  const double gap = scene.materials.bond_gap;
  dem::World w = specimen_world(scene, *spec, true);
  w.step(1000);
  const long installed = w.install_bonds(gap);
  EXPECT_EQ(installed, brute_force_bond_pairs(w.bodies.pos, w.bodies.radius, gap));
}

// Reference: bonds exist after the protocol's installation stage for the bonded group B.
TEST(TriaxialSpecimen, GroupBRunInstallsBonds) {
  const Scene scene = testing::group_b({{"protocol.max_axial_strain", "0.002"}});
  const TriaxialResult res =
      run_triaxial(scene, {.sigma_3 = 0.8e6}, testing::cached_specimen(scene));
  ASSERT_TRUE(res.ok) << res.failure;
  EXPECT_GT(res.summary.bonds_installed, 0);
  std::printf("group B ci: %ld balls, %ld bonds installed\n", res.summary.balls,
              res.summary.bonds_installed);
}

// Reference: PFC porosity 1 - sum(4/3 pi r^3) / (pi R^2 H) recomputed from the positions and
// radii with the level's cylinder size, against exp::level_porosity; and the geometry of the
// cylinder and platens (every ball inside, up to a small wall overlap).
TEST(TriaxialSpecimen, PorosityWithinHalfAPercentAndBallsInsideTheCylinder) {
  const Scene scene = testing::group_b();
  const auto spec = testing::cached_specimen(scene);
  const Fidelity& level = scene.specimen.fidelity;
  const double R = 0.5 * level.specimen_diameter, H = level.specimen_height;
  ASSERT_EQ(spec->pos.size(), spec->radius.size());
  ASSERT_GT(spec->pos.size(), 100u);
  double v_balls = 0.0;
  for (double r : spec->radius) v_balls += 4.0 / 3.0 * kPi * r * r * r;
  const double porosity = 1.0 - v_balls / (kPi * R * R * H);
  const double target = level_porosity(level, scene.specimen.porosity);
  EXPECT_NEAR(porosity, target, 0.005);
  EXPECT_NEAR(spec->porosity, porosity, 1e-12);  // the specimen reports the same measure

  // Containment: the walls are soft (linear law, 100 MPa generation modulus), so a ball may
  // press into a wall: at ci the packing needs a mean ball-ball overlap near 10 % of the radius
  // (the generation warns), and the largest wall penetration is of that order; allow 20 %.
  const double tol = 0.20;
  double worst = 0.0;  // largest wall penetration / radius
  for (std::size_t b = 0; b < spec->pos.size(); ++b) {
    const dem::Vec3 x = spec->pos[b];
    const double r = spec->radius[b];
    const double rho = std::hypot(x.x, x.y);
    const double pen = std::max({rho + r - R, r - x.z, x.z + r - H}) / r;
    worst = std::max(worst, pen);
    EXPECT_LE(rho + r, R + tol * r) << "ball " << b << " outside the cylinder";
    EXPECT_GE(x.z - r, -tol * r) << "ball " << b << " below the bottom platen";
    EXPECT_LE(x.z + r, H + tol * r) << "ball " << b << " above the top platen";
  }
  std::printf(
      "ci specimen: %zu balls, porosity %.4f (target %.4f), largest wall penetration "
      "%.1f %% of the radius, mean ball-ball overlap %.1f %%\n",
      spec->pos.size(), porosity, target, 100 * worst, 100 * spec->mean_overlap_ratio);
}

// Reference: the paper's full-scale specimen, 194,232 balls at porosity 0.20 (DESIGN.md §5),
// from the grading alone (no DEM run). Prints every level's sampled and expected count.
TEST(TriaxialSpecimen, FullScaleGradingGivesThePapersBallCount) {
  const Scene scene = testing::group_b();
  const Grading& g = scene.specimen.grading;
  const auto full = sample_diameters(g, fidelity_level("full"), 0.2, 1);
  EXPECT_NEAR(static_cast<double>(full.size()), 194232.0, 0.10 * 194232.0);
  EXPECT_EQ(sample_diameters(g, fidelity_level("full"), 0.2, 1), full);  // seeded
  std::printf("%-9s %10s %10s %10s\n", "level", "porosity", "sampled", "expected");
  for (const std::string& name : fidelity_names()) {
    const Fidelity level = fidelity_level(name);
    const double n = level_porosity(level, 0.2);
    const auto d = sample_diameters(g, level, n, 1);
    const double expected = expected_ball_count(g, level, n);
    std::printf("%-9s %10.4f %10zu %10.0f\n", name.c_str(), n, d.size(), expected);
    EXPECT_NEAR(static_cast<double>(d.size()), expected, 0.05 * expected + 5) << name;
  }
}

}  // namespace
}  // namespace demcal::exp
