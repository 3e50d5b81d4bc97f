// The generated triaxial specimen, its bonds and the ball counts of the fidelity levels.
// References: brute-force geometry recomputed here from the specimen's positions and radii
// (porosity, containment, pairs within the bond gap), and the paper's 194,232 balls at full
// scale (Weng et al. 2013, DESIGN.md §5).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <tuple>
#include <numbers>

#include "demcal/dem/neighbor_search.hpp"
#include "demcal/dem/world.hpp"
#include "demcal/exp/specimen_file.hpp"
#include "demcal/exp/triaxial_output.hpp"
#include "demcal/io/hdf5_file.hpp"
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
  if (walls) add_triaxial_walls(w, spec.cylinder_radius, spec.height, installed_wall_law(scene));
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

// Reference: the same run with the product gap given directly. A level's bond-gap scale
// multiplies the scene's gap before the bonds go in: calib (scale 3.5) with the scene's 0.5 mm
// installs exactly the bonds of scale 1 with 0.5 mm x 3.5, and more than scale 1 with 0.5 mm.
TEST(TriaxialSpecimen, LevelBondGapScaleWidensTheScenesGap) {
  const Scene calib = testing::group_b(
      {{"specimen.fidelity", "calib"}, {"protocol.max_axial_strain", "0.0005"}});
  // The factors session 28 picked against `full` (reports/fidelity/full_s28/README.md).
  ASSERT_EQ(calib.specimen.fidelity.bond_gap_scale, 3.5);
  ASSERT_EQ(calib.specimen.fidelity.solid_fraction_scale, 0.89375);
  ASSERT_EQ(calib.specimen.fidelity.wall_friction_scale, 1.1);
  ASSERT_EQ(calib.specimen.fidelity.shear_overlap_fraction, 1.0);
  const auto spec = testing::cached_specimen(calib);
  Scene direct = calib;
  direct.specimen.fidelity.bond_gap_scale = 1.0;
  direct.materials.bond_gap = calib.materials.bond_gap * 3.5;
  Scene unscaled = calib;
  unscaled.specimen.fidelity.bond_gap_scale = 1.0;
  const TriaxialResult a = run_triaxial(calib, {.sigma_3 = 0.8e6}, spec);
  const TriaxialResult b = run_triaxial(direct, {.sigma_3 = 0.8e6}, spec);
  const TriaxialResult c = run_triaxial(unscaled, {.sigma_3 = 0.8e6}, spec);
  ASSERT_TRUE(a.ok && b.ok && c.ok) << a.failure << b.failure << c.failure;
  EXPECT_EQ(a.summary.bonds_installed, b.summary.bonds_installed);
  EXPECT_GT(a.summary.bonds_installed, c.summary.bonds_installed);
  std::printf("calib: %ld balls, %ld bonds at the scaled gap, %ld at the scene's\n",
              a.summary.balls, a.summary.bonds_installed, c.summary.bonds_installed);
}

// Reference: the same run with the product friction given directly. A level's wall-friction
// scale multiplies the walls' friction (platens and cylinder) before consolidation: a scale s
// with the scene's 0.3 runs bit for bit as scale 1 with 0.3 s, and not as the scene's 0.3.
TEST(TriaxialSpecimen, LevelWallFrictionScaleMultipliesTheWallsFriction) {
  Scene scaled = testing::group_b({{"protocol.max_axial_strain", "0.002"}});
  ASSERT_EQ(scaled.specimen.fidelity.wall_friction_scale, 1.0);  // ci leaves it
  ASSERT_GT(scaled.materials.ball_facet.friction, 0.0);
  const auto spec = testing::cached_specimen(scaled);
  scaled.specimen.fidelity.wall_friction_scale = 0.5;
  Scene direct = scaled;
  direct.specimen.fidelity.wall_friction_scale = 1.0;
  direct.materials.ball_facet.friction = scaled.materials.ball_facet.friction * 0.5;
  Scene unscaled = scaled;
  unscaled.specimen.fidelity.wall_friction_scale = 1.0;
  EXPECT_EQ(installed_wall_law(scaled).friction, direct.materials.ball_facet.friction);
  EXPECT_EQ(installed_wall_law(scaled).effective_modulus,
            scaled.materials.ball_facet.effective_modulus);
  const TriaxialResult a = run_triaxial(scaled, {.sigma_3 = 0.8e6}, spec);
  const TriaxialResult b = run_triaxial(direct, {.sigma_3 = 0.8e6}, spec);
  const TriaxialResult c = run_triaxial(unscaled, {.sigma_3 = 0.8e6}, spec);
  ASSERT_TRUE(a.ok && b.ok && c.ok) << a.failure << b.failure << c.failure;
  ASSERT_GT(a.series.size(), 2u);
  EXPECT_EQ(a.series.sigma_1, b.series.sigma_1);
  EXPECT_EQ(a.series.eps_v, b.series.eps_v);
  EXPECT_EQ(a.summary.steps, b.summary.steps);
  EXPECT_NE(a.series.sigma_1, c.series.sigma_1);
  std::printf("wall friction x0.5: sigma_1 at the end %.6g Pa, at the scene's friction %.6g Pa\n",
              a.series.sigma_1.back(), c.series.sigma_1.back());
  // results.h5 names the friction the walls had, beside the scene's text.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("demcal_wall_law_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  // (The gap scale is set on the written scene only: ci's is 1, so the record is checked at 2.)
  Scene recorded = scaled;
  recorded.specimen.fidelity.bond_gap_scale = 2.0;
  write_triaxial_results(dir.string(), recorded, {a}, io::Provenance{});
  const io::H5Reader h5((dir / "results.h5").string());
  EXPECT_EQ(h5.read_attr_double("/", "wall_friction_installed"), direct.materials.ball_facet.friction);
  EXPECT_EQ(h5.read_attr_double("/", "bond_gap_installed"), 2.0 * scaled.materials.bond_gap);
  fs::remove_all(dir);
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

// Reference: the other seeds' packings at ci, whose mean ball-ball overlap is 3.5-4.0 % of the
// radius (45 of seeds 1-48, session 20). Seeds 10, 44 and 47 used to grow into a jammed
// packing (9.5-9.8 %, no pair deep enough for the frictionless cycles) that came out loose
// after consolidation and sheared without a peak to half the others' q_f at 1.6 MPa.
TEST(TriaxialSpecimen, NoCiSeedIsLeftJammedByTheGeneration) {
  for (const char* seed : {"10", "44", "47"}) {
    const Scene scene = testing::group_b({{"numerics.seed", seed}});
    const auto spec = generate_specimen(scene);
    EXPECT_LT(spec->mean_overlap_ratio, 0.05) << "seed " << seed;
    EXPECT_GT(spec->mean_overlap_ratio, 0.02) << "seed " << seed;  // still as dense as the rest
    std::printf("ci seed %s: mean ball-ball overlap %.2f %% of the radius\n", seed,
                100 * spec->mean_overlap_ratio);
  }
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


void expect_same_specimen(const Specimen& a, const Specimen& b) {
  ASSERT_EQ(a.pos.size(), b.pos.size());
  ASSERT_EQ(a.radius.size(), b.radius.size());
  EXPECT_EQ(std::memcmp(a.pos.data(), b.pos.data(), a.pos.size() * sizeof(dem::Vec3)), 0);
  EXPECT_EQ(std::memcmp(a.radius.data(), b.radius.data(), a.radius.size() * sizeof(double)), 0);
  ASSERT_EQ(a.clumps.size(), b.clumps.size());
  for (std::size_t c = 0; c < a.clumps.size(); ++c) {
    const SpecimenClump &x = a.clumps[c], &y = b.clumps[c];
    EXPECT_EQ(x.first_body, y.first_body);
    EXPECT_EQ(x.members, y.members);
    EXPECT_EQ(std::memcmp(&x.centroid, &y.centroid, sizeof(dem::Vec3)), 0);
    EXPECT_EQ(std::memcmp(&x.orient, &y.orient, sizeof(dem::Quat)), 0);
    EXPECT_EQ(x.volume, y.volume);
  }
  EXPECT_EQ(a.gravel_aspect_ratio, b.gravel_aspect_ratio);
  EXPECT_EQ(a.cylinder_radius, b.cylinder_radius);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.porosity, b.porosity);
  EXPECT_EQ(a.mean_overlap_ratio, b.mean_overlap_ratio);
  EXPECT_EQ(a.d50, b.d50);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.wall_seconds, b.wall_seconds);
  EXPECT_EQ(a.warnings, b.warnings);
}

// Reference: the generated specimen itself. A specimen written and read back is bit for bit
// the same (spheres, and clumps at L/S 1.5), a test run from it gives the same summary as from
// the generated one, and a file is refused for a scene with another specimen key, or when it
// is not a specimen file.
TEST(TriaxialSpecimen, FileRoundTripIsBitwiseAndTheKeyIsChecked) {
  const std::string dir = ::testing::TempDir();
  for (const char* ar : {"1.0", "1.5"}) {
    SCOPED_TRACE(std::string("gravel_aspect_ratio ") + ar);
    const Scene scene = testing::group_b({{"specimen.gravel_aspect_ratio", ar},
                                          {"protocol.max_axial_strain", "0.01"}});
    const auto spec = testing::cached_specimen(scene);
    if (std::string(ar) == "1.5") {
      ASSERT_FALSE(spec->clumps.empty());
    }
    const std::string path = dir + "/demcal_specimen_" + ar + ".h5";
    write_specimen_file(path, *spec, specimen_key(scene));
    const auto back = read_specimen_file(path, specimen_key(scene));
    expect_same_specimen(*spec, *back);
    const TriaxialResult r1 = run_triaxial(scene, {.sigma_3 = 0.8e6}, spec);
    const TriaxialResult r2 = run_triaxial(scene, {.sigma_3 = 0.8e6}, back);
    ASSERT_TRUE(r1.ok) << r1.failure;
    ASSERT_TRUE(r2.ok) << r2.failure;
    EXPECT_EQ(r1.summary.q_f, r2.summary.q_f);
    EXPECT_EQ(r1.summary.steps, r2.summary.steps);
    EXPECT_EQ(r1.series.sigma_1, r2.series.sigma_1);
    EXPECT_EQ(r1.series.eps_v, r2.series.eps_v);

    const Scene other = testing::group_b({{"specimen.gravel_aspect_ratio", ar},
                                          {"numerics.seed", "7"}});
    try {
      read_specimen_file(path, specimen_key(other));
      ADD_FAILURE() << "a specimen of another seed was accepted";
    } catch (const std::runtime_error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(specimen_key(scene)), std::string::npos) << m;
      EXPECT_NE(m.find(specimen_key(other)), std::string::npos) << m;
    }
    std::remove(path.c_str());
  }
  // An HDF5 file that is not a specimen (a results-like file with no format attribute).
  const std::string not_spec = dir + "/demcal_not_a_specimen.h5";
  {
    io::H5Writer h(not_spec);
    h.write_series("", "x", {1.0, 2.0});
    h.commit();
  }
  EXPECT_THROW(read_specimen_file(not_spec, "k"), std::runtime_error);
  std::remove(not_spec.c_str());
  EXPECT_THROW(read_specimen_file(dir + "/demcal_no_such_specimen.h5", "k"), std::runtime_error);
}

// Reference: generation with the factor given directly. numerics.generation_density_scaling
// is the factor the specimen is generated with and the one its key records; not given, it is
// numerics.density_scaling. So a test can shear with another factor than its saved specimen
// was made with: the specimen of (density 1, generation 2) is bit for bit that of (density 2),
// not that of no scaling, and its key is the one a (density 2) scene looks for.
TEST(TriaxialSpecimen, GenerationDensityScalingMakesAndKeysTheSpecimen) {
  const Scene plain = testing::group_b();
  const Scene scaled = testing::group_b({{"numerics.density_scaling", "2"}});
  const Scene gen_only = testing::group_b({{"numerics.generation_density_scaling", "2"}});
  const Scene test_only = testing::group_b({{"numerics.density_scaling", "8"},
                                            {"numerics.generation_density_scaling", "2"}});
  EXPECT_EQ(scaled.numerics.generation_density_scaling, 2.0);
  EXPECT_EQ(gen_only.numerics.density_scaling, 1.0);
  EXPECT_EQ(specimen_key(gen_only), specimen_key(scaled));
  EXPECT_EQ(specimen_key(test_only), specimen_key(scaled));
  EXPECT_NE(specimen_key(plain), specimen_key(scaled));
  EXPECT_EQ(test_only.numerics.density_scaling, 8.0);

  const auto a = testing::cached_specimen(scaled);
  const auto b = generate_specimen(gen_only);
  ASSERT_EQ(a->pos.size(), b->pos.size());
  EXPECT_EQ(std::memcmp(a->pos.data(), b->pos.data(), a->pos.size() * sizeof(a->pos[0])), 0);
  EXPECT_EQ(a->radius, b->radius);
  EXPECT_EQ(a->steps, b->steps);
  const auto p = testing::cached_specimen(plain);
  ASSERT_EQ(p->pos.size(), a->pos.size());
  EXPECT_NE(std::memcmp(p->pos.data(), a->pos.data(), p->pos.size() * sizeof(p->pos[0])), 0)
      << "scaling the generation changed no position: the test cannot tell the factors apart";
}

// Reference: generation at the safety given directly, as for the density scaling above.
// numerics.generation_timestep_safety makes and keys the specimen (not given: timestep_safety),
// so a test can step with a larger safety on the specimen of the default one: the specimen of
// (1.2, generation 0.8) is bit for bit that of the default scene, and its test takes fewer
// steps to the same strain.
TEST(TriaxialSpecimen, GenerationTimestepSafetyMakesAndKeysTheSpecimen) {
  const Scene plain = testing::group_b({{"protocol.max_axial_strain", "0.01"}});
  const Scene test_only = testing::group_b({{"protocol.max_axial_strain", "0.01"},
                                            {"numerics.timestep_safety", "1.2"},
                                            {"numerics.generation_timestep_safety", "0.8"}});
  const Scene faster = testing::group_b({{"numerics.timestep_safety", "1.2"}});
  EXPECT_EQ(specimen_key(test_only), specimen_key(plain));
  EXPECT_NE(specimen_key(faster), specimen_key(plain));

  const auto a = testing::cached_specimen(plain);
  const auto b = generate_specimen(test_only);
  ASSERT_EQ(a->pos.size(), b->pos.size());
  EXPECT_EQ(std::memcmp(a->pos.data(), b->pos.data(), a->pos.size() * sizeof(a->pos[0])), 0);
  EXPECT_EQ(a->steps, b->steps);
  const auto c = generate_specimen(faster);
  ASSERT_EQ(c->pos.size(), a->pos.size());
  EXPECT_NE(std::memcmp(c->pos.data(), a->pos.data(), a->pos.size() * sizeof(a->pos[0])), 0)
      << "the generation's safety changed no position: the test cannot tell them apart";

  const TriaxialResult r0 = run_triaxial(plain, {.sigma_3 = 0.8e6}, a);
  const TriaxialResult r1 = run_triaxial(test_only, {.sigma_3 = 0.8e6}, a);
  ASSERT_TRUE(r0.ok) << r0.failure;
  ASSERT_TRUE(r1.ok) << r1.failure;
  // The test steps at 1.5x the step. Shearing 1 % at ci takes about 700 steps at 0.8, so the
  // series samples every step (triaxial.cpp: expected steps / 600 apart, rounded down, at
  // least one) and its first interval is one step, 1.5x as long (the two consolidations end
  // in slightly different states, hence the band).
  ASSERT_GE(r0.series.time.size(), 2u);
  ASSERT_GE(r1.series.time.size(), 2u);
  const double ratio =
      (r1.series.time[1] - r1.series.time[0]) / (r0.series.time[1] - r0.series.time[0]);
  EXPECT_GT(ratio, 1.4);
  EXPECT_LT(ratio, 1.6);
  EXPECT_LT(r1.summary.steps, r0.summary.steps);
}

// Reference: the specimen before sorting. morton_sort_specimen is a permutation of the
// (position, radius) pairs into Morton order, sorting twice gives the first sort's order
// bit for bit (so a file sorted by a generation is left as it is when read), and specimens
// at or below WorldSettings::kSerialBelow balls or with clumps are not touched.
TEST(TriaxialSpecimen, MortonSortIsAnIdempotentPermutationAboveTheSerialSize) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  Specimen big;
  const std::size_t n = dem::WorldSettings::kSerialBelow + 500;
  for (std::size_t b = 0; b < n; ++b) {
    big.pos.push_back({u(rng), u(rng), u(rng) + 0.2});
    big.radius.push_back(0.004 + 0.01 * std::abs(u(rng)));
  }
  Specimen sorted = big;
  morton_sort_specimen(sorted);
  ASSERT_EQ(sorted.pos.size(), n);
  auto pairs = [](const Specimen& s) {
    std::vector<std::tuple<double, double, double, double>> v;
    for (std::size_t b = 0; b < s.pos.size(); ++b)
      v.emplace_back(s.pos[b].x, s.pos[b].y, s.pos[b].z, s.radius[b]);
    std::sort(v.begin(), v.end());
    return v;
  };
  EXPECT_EQ(pairs(sorted), pairs(big));  // the same balls, each with its own radius
  EXPECT_NE(std::memcmp(sorted.pos.data(), big.pos.data(), n * sizeof(dem::Vec3)), 0);
  // In Morton order: the engine's own ordering of the sorted positions is the identity.
  const std::vector<std::size_t> order = dem::morton_order(sorted.pos);
  for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(order[k], k) << "at " << k;
  Specimen twice = sorted;
  morton_sort_specimen(twice);
  EXPECT_EQ(std::memcmp(twice.pos.data(), sorted.pos.data(), n * sizeof(dem::Vec3)), 0);
  EXPECT_EQ(twice.radius, sorted.radius);

  Specimen small = big;
  small.pos.resize(dem::WorldSettings::kSerialBelow);
  small.radius.resize(dem::WorldSettings::kSerialBelow);
  const Specimen small0 = small;
  morton_sort_specimen(small);
  EXPECT_EQ(std::memcmp(small.pos.data(), small0.pos.data(), small.pos.size() * sizeof(dem::Vec3)),
            0);
  Specimen with_clump = big;
  with_clump.clumps.push_back({0, 2, {}, {}, 1e-6});
  morton_sort_specimen(with_clump);
  EXPECT_EQ(std::memcmp(with_clump.pos.data(), big.pos.data(), n * sizeof(dem::Vec3)), 0);
}


// Reference: each ball's own radius (all distinct). BodyOrder re-sorts a world above
// kSerialBelow balls every `every` steps and composes the orders, so ids()[k] is body k's
// index before any sort: its radius must be the one that index had. At or below the serial
// size it does nothing.
TEST(TriaxialSpecimen, BodyOrderTracksEachBallThroughResorts) {
  dem::World w;
  w.ball_law.effective_modulus = 1e7;
  add_triaxial_walls(w, 0.1, 0.2, w.ball_law);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::size_t n = dem::WorldSettings::kSerialBelow + 300;
  std::vector<double> radius0;
  for (std::size_t b = 0; b < n; ++b) {
    const double r = 0.002 + 1e-7 * static_cast<double>(b);
    w.bodies.add_sphere({0.06 * u(rng), 0.06 * u(rng), 0.1 + 0.09 * u(rng)}, r, 2000.0,
                        {u(rng), u(rng), u(rng)});  // random velocities: the order changes
    radius0.push_back(r);
  }
  w.settings.local_damping = 0.0;
  w.settings.max_overlap_fraction = 1e9;  // random placement: a few overlaps
  BodyOrder order(w, 50);
  ASSERT_TRUE(order.active());
  for (int k = 0; k < 8; ++k) {
    w.step(25);
    order.maybe_sort(w);
  }
  EXPECT_EQ(order.sorts(), 4);
  const std::vector<std::uint32_t>& ids = order.ids();
  ASSERT_EQ(ids.size(), n);
  std::size_t moved = 0;
  for (std::size_t k = 0; k < n; ++k) {
    ASSERT_EQ(w.bodies.radius[k], radius0[ids[k]]) << "body " << k;
    moved += ids[k] != k;
  }
  EXPECT_GT(moved, n / 2);
  dem::World small;
  small.bodies.add_sphere({0, 0, 0}, 0.01, 2000.0);
  EXPECT_FALSE(BodyOrder(small, 50).active());
  EXPECT_TRUE(BodyOrder(small, 50).maybe_sort(small).empty());
  EXPECT_FALSE(BodyOrder(w, 0).active());
}

}  // namespace
}  // namespace demcal::exp
