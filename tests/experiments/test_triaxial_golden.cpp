// Regression of the whole CTC protocol against a committed golden summary, and run-to-run
// determinism.
//
// Golden file: tests/experiments/golden/triaxial_ci_groupB.yaml, the summary of a fixed small
// test (group B, fidelity ci, seed 1, sigma_3 0.8 MPa, unload-reload cycles, every stage run:
// generation, equilibration, bonds, consolidation, shearing). Regenerate it, after a change
// that is meant to move the results, with
//     DEMCAL_REGENERATE_GOLDEN=1 build/<dir>/bin/test_triaxial --gtest_filter='TriaxialGolden.*'
// which writes the file (into the source tree) instead of comparing; review and commit it.
//
// Tolerances. The file records the build it was made with (compiler, instruction set, C
// library, CPU). On that build the run is bitwise deterministic, so the comparison is exact:
// any change of the numbers is a change of the code path. On another build the comparison
// is statistical, because a DEM run is chaotic: a relative perturbation of 1e-9 in one
// modulus, or 1e-8 in the timestep safety factor (a stand-in for a different compiler, FMA
// contraction or libm), was measured to move q_f by up to 7 %, the mean loop G by up to 22 %
// and eps_v at the end by up to 1.2 % strain (absolute) at this specimen of 567 balls, the
// same spread as between seeds 1-4 (q_f 1.75-2.04 MPa). Larger jumps happen too: turning FMA
// contraction off in world.cpp alone moved this run's q_f from 1.84 to 2.93 MPa and its
// loop G from 0.18 to 0.73 GPa (specimen bonds 1800 -> 1939), and seeds 1-4 without cycles
// gave q_f 1.86-3.03 MPa (FMA) and 2.88-3.11 MPa (no FMA). A tight tolerance would fail on
// any other machine, so the cross-build tolerances cover that measured spread (q_f 60 %,
// G x4, eps_v 0.1 absolute); final sigma_3 is held by the servo and keeps 1 %. They catch
// broken physics or units (wrong modulus by 10x, no bonds, servo off), not drifts.
#include <gtest/gtest.h>
#include <gnu/libc-version.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "demcal/exp/analysis/elastic_moduli.hpp"
#include "test_triaxial_helpers.hpp"

namespace demcal::exp {
namespace {

const char* kGoldenFile = DEMCAL_SOURCE_DIR "/tests/experiments/golden/triaxial_ci_groupB.yaml";

// What makes two runs bitwise equal: compiler, instruction set the build targets, C library
// (libm picks code paths by CPU), CPU model.
std::string build_fingerprint() {
  std::ostringstream f;
#if defined(__clang__)
  f << "clang " << __clang_version__;
#elif defined(__GNUC__)
  f << "gcc " << __VERSION__;
#else
  f << "unknown compiler";
#endif
#ifdef NDEBUG
  f << ", NDEBUG";
#endif
#ifdef __FMA__
  f << ", FMA";
#endif
#ifdef __AVX2__
  f << ", AVX2";
#endif
#ifdef __AVX512F__
  f << ", AVX512F";
#endif
  f << ", glibc " << gnu_get_libc_version();
  std::ifstream cpu("/proc/cpuinfo");
  for (std::string line; std::getline(cpu, line);)
    if (line.rfind("model name", 0) == 0) {
      f << ", " << line.substr(line.find(':') + 2);
      break;
    }
  return f.str();
}

// Mean G over the loops with a finite modulus (as the triaxial program's summary table).
double mean_loop_g(const TriaxialSeries& s) {
  double sum = 0;
  int n = 0;
  for (const auto& m : analysis::loop_moduli(s))
    if (std::isfinite(m.G)) {
      sum += m.G;
      ++n;
    }
  return n ? sum / n : NAN;
}

struct GoldenSummary {
  std::string build;
  long balls = 0, bonds_installed = 0, steps = 0, loops = 0;
  double q_f = 0, eps_v_end = 0, sigma_3_final = 0, G_mean = 0;
};

std::string fmt(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

void write_golden(const GoldenSummary& g) {
  std::ofstream out(kGoldenFile);
  out << "# Golden summary of the regression run in tests/experiments/test_triaxial_golden.cpp:\n"
         "# weng2013_groupB, fidelity ci, seed 1, sigma_3 0.8 MPa, unload-reload cycles.\n"
         "# SI units. Regenerate with DEMCAL_REGENERATE_GOLDEN=1 (see the test file header).\n"
      << "build: \"" << g.build << "\"\n"
      << "balls: " << g.balls << "\n"
      << "bonds_installed: " << g.bonds_installed << "\n"
      << "steps: " << g.steps << "\n"
      << "loops: " << g.loops << "\n"
      << "q_f: " << fmt(g.q_f) << "          # Pa\n"
      << "eps_v_end: " << fmt(g.eps_v_end) << "\n"
      << "sigma_3_final: " << fmt(g.sigma_3_final) << "  # Pa, last shearing sample\n"
      << "G_mean: " << fmt(g.G_mean) << "       # Pa, mean over the loops\n";
  ASSERT_TRUE(out.good()) << "cannot write " << kGoldenFile;
}

GoldenSummary read_golden() {
  const YAML::Node n = YAML::LoadFile(kGoldenFile);
  GoldenSummary g;
  g.build = n["build"].as<std::string>();
  g.balls = n["balls"].as<long>();
  g.bonds_installed = n["bonds_installed"].as<long>();
  g.steps = n["steps"].as<long>();
  g.loops = n["loops"].as<long>();
  g.q_f = n["q_f"].as<double>();
  g.eps_v_end = n["eps_v_end"].as<double>();
  g.sigma_3_final = n["sigma_3_final"].as<double>();
  g.G_mean = n["G_mean"].as<double>();
  return g;
}

// Reference: the committed golden summary (see the header for the tolerances).
TEST(TriaxialGolden, CiGroupBWithCyclesMatchesGoldenSummary) {
  const Scene scene = testing::group_b();
  ASSERT_EQ(scene.specimen.fidelity.name, "ci");
  ASSERT_EQ(scene.numerics.seed, 1);
  const double sigma_3 = 0.8e6;
  const TriaxialResult res = run_triaxial(scene, {.sigma_3 = sigma_3, .cycles = true});
  ASSERT_TRUE(res.ok) << res.failure;
  GoldenSummary now;
  now.build = build_fingerprint();
  now.balls = res.summary.balls;
  now.bonds_installed = res.summary.bonds_installed;
  now.steps = res.summary.steps;
  now.loops = static_cast<long>(res.series.loops.size());
  now.q_f = res.summary.q_f;
  now.eps_v_end = res.summary.eps_v_end;
  now.sigma_3_final = res.series.sigma_3.back();
  now.G_mean = mean_loop_g(res.series);
  std::printf("now: q_f %.6g Pa, eps_v_end %.6g, sigma_3_final %.6g Pa, G %.6g Pa, %ld balls, "
              "%ld bonds, %ld steps, %ld loops\n",
              now.q_f, now.eps_v_end, now.sigma_3_final, now.G_mean, now.balls,
              now.bonds_installed, now.steps, now.loops);
  ASSERT_EQ(now.loops, 2);  // both unload-reload cycles ran
  ASSERT_TRUE(std::isfinite(now.G_mean));

  const char* regen = std::getenv("DEMCAL_REGENERATE_GOLDEN");
  if (regen && std::string(regen) == "1") {
    write_golden(now);
    std::printf("wrote %s\n", kGoldenFile);
    return;
  }
  const GoldenSummary g = read_golden();
  if (g.build == now.build) {
    // Same build: bitwise determinism, exact comparison.
    EXPECT_EQ(now.balls, g.balls);
    EXPECT_EQ(now.bonds_installed, g.bonds_installed);
    EXPECT_EQ(now.steps, g.steps);
    EXPECT_EQ(now.q_f, g.q_f);
    EXPECT_EQ(now.eps_v_end, g.eps_v_end);
    EXPECT_EQ(now.sigma_3_final, g.sigma_3_final);
    EXPECT_EQ(now.G_mean, g.G_mean);
  } else {
    std::printf("golden made on another build (%s); comparing within the chaotic spread\n",
                g.build.c_str());
    EXPECT_NEAR(static_cast<double>(now.balls), static_cast<double>(g.balls), 0.02 * g.balls);
    EXPECT_NEAR(now.q_f, g.q_f, 0.6 * g.q_f);
    EXPECT_GT(now.G_mean, 0.25 * g.G_mean);
    EXPECT_LT(now.G_mean, 4.0 * g.G_mean);
    EXPECT_NEAR(now.eps_v_end, g.eps_v_end, 0.1);
    EXPECT_NEAR(now.sigma_3_final, g.sigma_3_final, 0.01 * sigma_3);
  }
  EXPECT_NEAR(now.sigma_3_final, sigma_3, 0.01 * sigma_3);  // the servo's 1 %, on any build
}

// Reference: the same run again. A scene and seed give the same specimen and the same test,
// bit for bit (each run generates its own specimen here: nothing is shared).
TEST(TriaxialGolden, SameSceneAndSeedGiveIdenticalResults) {
  const Scene scene = testing::group_b({{"protocol.max_axial_strain", "0.04"}});
  const TriaxialResult a = run_triaxial(scene, {.sigma_3 = 0.8e6});
  const TriaxialResult b = run_triaxial(scene, {.sigma_3 = 0.8e6});
  ASSERT_TRUE(a.ok) << a.failure;
  ASSERT_TRUE(b.ok) << b.failure;
  EXPECT_EQ(a.summary.q_f, b.summary.q_f);
  EXPECT_EQ(a.summary.eps_v_end, b.summary.eps_v_end);
  EXPECT_EQ(a.summary.steps, b.summary.steps);
  EXPECT_EQ(a.summary.bonds_installed, b.summary.bonds_installed);
  EXPECT_EQ(a.series.sigma_1, b.series.sigma_1);
  EXPECT_EQ(a.series.sigma_3, b.series.sigma_3);
  EXPECT_EQ(a.series.eps_v, b.series.eps_v);
  std::printf("q_f %.17g Pa in both runs (%ld steps)\n", a.summary.q_f, a.summary.steps);
}

}  // namespace
}  // namespace demcal::exp
