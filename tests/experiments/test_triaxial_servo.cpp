// The servo stages of the CTC protocol. References: the target confining pressure itself;
// the tolerances (consolidation converged to 0.5 %, sigma_3 held within 1 % while
// shearing, DESIGN.md §5), checked on the recorded series, not only on the run's own summary.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "test_triaxial_helpers.hpp"

namespace demcal::exp {
namespace {

// Reference: |sigma_3 / target - 1| < 1 % at every sample after the first 0.2 % axial strain
// (the lateral servo needs a few samples to catch the start of shearing), at the lowest and
// the highest pressure of the paper.
void expect_servo_holds(double sigma_3) {
  const Scene scene = testing::group_b();
  const TriaxialResult res =
      run_triaxial(scene, {.sigma_3 = sigma_3}, testing::cached_specimen(scene));
  ASSERT_TRUE(res.ok) << res.failure;
  const TriaxialSeries& s = res.series;
  ASSERT_GT(s.size(), 100u);
  EXPECT_GE(s.eps_1.back(), scene.protocol.max_axial_strain);  // sheared through the whole test
  EXPECT_LT(res.summary.sigma_3_max_error, 0.01);
  double worst = 0.0;
  std::size_t checked = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s.eps_1[k] <= 0.002) continue;
    const double err = std::abs(s.sigma_3[k] / sigma_3 - 1.0);
    worst = std::max(worst, err);
    ++checked;
    EXPECT_LT(err, 0.01) << "sample " << k << " at eps_1 " << s.eps_1[k] << ": sigma_3 "
                         << s.sigma_3[k] << " Pa";
    if (err >= 0.01) break;
  }
  EXPECT_GT(checked, 100u);
  EXPECT_NEAR(worst, res.summary.sigma_3_max_error, 1e-12);  // the summary measures the same
  std::printf(
      "sigma_3 %.1f MPa: %zu samples, worst sigma_3 error %.3f %%, q_f %.3f MPa, %ld "
      "steps\n",
      sigma_3 / 1e6, s.size(), 100 * worst, res.summary.q_f / 1e6, res.summary.steps);
}

TEST(TriaxialServo, HoldsSigma3WithinOnePercentAt0_2MPa) {
  expect_servo_holds(0.2e6);
}
TEST(TriaxialServo, HoldsSigma3WithinOnePercentAt1_6MPa) {
  expect_servo_holds(1.6e6);
}

// Reference: the target sigma_3 at the end of isotropic consolidation, within 0.5 %. The
// series starts after the first sampling interval of shearing, so its first sample is the
// closest record of the consolidated state (at eps_1 of about 1.5e-5 here): sigma_3 there
// within 0.5 %, and sigma_1 too, since the consolidation is isotropic.
TEST(TriaxialServo, ConsolidationReachesSigma3WithinHalfAPercent) {
  const Scene scene = testing::group_b({{"protocol.max_axial_strain", "0.003"}});
  const double target = 0.8e6;
  const TriaxialResult res =
      run_triaxial(scene, {.sigma_3 = target}, testing::cached_specimen(scene));
  ASSERT_TRUE(res.ok) << res.failure;
  const TriaxialSeries& s = res.series;
  ASSERT_GE(s.size(), 3u);
  EXPECT_LT(s.eps_1[0], 1e-4);  // still the consolidated state, to the stiffness x 1e-4
  std::printf(
      "first samples: eps_1 %.3g %.3g %.3g, sigma_1/target %.5f %.5f %.5f, "
      "sigma_3/target %.5f %.5f %.5f\n",
      s.eps_1[0], s.eps_1[1], s.eps_1[2], s.sigma_1[0] / target, s.sigma_1[1] / target,
      s.sigma_1[2] / target, s.sigma_3[0] / target, s.sigma_3[1] / target, s.sigma_3[2] / target);
  EXPECT_NEAR(s.sigma_3[0] / target, 1.0, 0.005);
  EXPECT_NEAR(s.sigma_1[0] / target, 1.0, 0.005);
}

// The consolidation guard: a servo that cannot converge in the stated number of steps (here
// 300, far fewer than the ~10^4 it needs at ci) stops the run, and the message names the
// stage, the step, each wall's stress and what to change. Reference: the stated limit itself.
TEST(TriaxialServo, ConsolidationThatDoesNotConvergeStopsWithAClearMessage) {
  Scene scene = testing::group_b();
  scene.protocol.consolidation_max_steps = 300;
  const TriaxialResult res =
      run_triaxial(scene, {.sigma_3 = 0.8e6}, testing::cached_specimen(scene));
  ASSERT_FALSE(res.ok);
  const std::string& m = res.failure;
  for (const char* part :
       {"consolidation to 0.8 MPa did not converge in 300 steps (stage consolidation, step ",
        "bottom platen ", "cylinder ", "worst error ", "(tolerance 0.5 %)",
        "raise protocol.servo_gain (now 0.7) or protocol.consolidation_max_steps"})
    EXPECT_NE(m.find(part), std::string::npos) << "\"" << part << "\" not in: " << m;
}

// A run stopped by a guard while shearing says how far it got. Platens at an inertial number
// of 0.3 (120x the ci limit) overlap the balls within a few hundred steps (measured: the
// overlap guard at step 994, 0.2 s); the reported strain and q are the series' last sample.
TEST(TriaxialServo, FailureWhileShearingReportsTheStateReached) {
  Scene scene = testing::group_b();
  scene.protocol.inertial_number = 0.3;
  const TriaxialResult res =
      run_triaxial(scene, {.sigma_3 = 0.8e6}, testing::cached_specimen(scene));
  ASSERT_FALSE(res.ok);
  ASSERT_FALSE(res.series.eps_1.empty()) << res.failure;
  const std::string& m = res.failure;
  EXPECT_NE(m.find("(stage shearing)"), std::string::npos) << m;
  std::ostringstream eps;
  eps.precision(4);
  eps << "[shearing had reached eps_1 " << 100.0 * res.series.eps_1.back() << " %, q ";
  EXPECT_NE(m.find(eps.str()), std::string::npos) << "\"" << eps.str() << "\" not in: " << m;
  EXPECT_NE(m.find("largest q "), std::string::npos) << m;
  // An overlap stop names the setting that raises the guard, with the level's value.
  EXPECT_NE(m.find("numerics.max_overlap_fraction (0 < f <= 1; 0, the default, takes the "
                   "level's 0.5)"),
            std::string::npos)
      << m;
}

// numerics.max_overlap_fraction is the guard while shearing. The ci run at the scene's own
// settings passes with the level's 0.5 (the golden test runs it); a guard of 0.02 of the
// mean radius is below the overlaps that sound contacts reach under 0.8 MPa (mean overlap is
// about 2 % of the radius after consolidation), so the same run must stop while shearing.
TEST(TriaxialServo, MaxOverlapFractionIsTheShearingGuard) {
  Scene scene = testing::group_b();
  EXPECT_EQ(scene.numerics.max_overlap_fraction, 0.0);
  EXPECT_EQ(scene.specimen.fidelity.shear_overlap_fraction, 0.5);
  EXPECT_EQ(fidelity_level("full").shear_overlap_fraction, 1.0);
  scene.numerics.max_overlap_fraction = 0.02;
  const TriaxialResult res =
      run_triaxial(scene, {.sigma_3 = 0.8e6}, testing::cached_specimen(scene));
  ASSERT_FALSE(res.ok);
  EXPECT_NE(res.failure.find("(stage shearing)"), std::string::npos) << res.failure;
  EXPECT_NE(res.failure.find("max_overlap_fraction 0.02"), std::string::npos) << res.failure;
}

// The engine's claim that results do not depend on the thread count (world.cpp: one thread
// scatters in slot order; several run the owned step, whose per-body sums keep that order),
// checked on the whole protocol: consolidation and shearing with the cylinder servo and the
// platens, bonds installed and breaking. The reference is the one-thread run; 2 and 3
// threads must give the same series bit for bit (3 threads make uneven body ranges).
TEST(TriaxialServo, BitwiseTheSameAtOneTwoAndThreeThreads) {
  auto run = [](int threads) {
    Scene scene = testing::group_b();
    scene.numerics.threads = threads;
    return run_triaxial(scene, {.sigma_3 = 0.8e6, .stop_after_peak = true},
                        testing::cached_specimen(scene));
  };
  const TriaxialResult one = run(1);
  ASSERT_TRUE(one.ok) << one.failure;
  ASSERT_GT(one.series.size(), 10u);
  EXPECT_GT(one.summary.bonds_installed, 0);
  for (int threads : {2, 3}) {
    const TriaxialResult r = run(threads);
    ASSERT_TRUE(r.ok) << r.failure;
    EXPECT_EQ(r.summary.steps, one.summary.steps) << threads << " threads";
    EXPECT_EQ(r.summary.bonds_broken, one.summary.bonds_broken) << threads << " threads";
    EXPECT_TRUE(r.series.sigma_1 == one.series.sigma_1) << threads << " threads";
    EXPECT_TRUE(r.series.sigma_3 == one.series.sigma_3) << threads << " threads";
    EXPECT_TRUE(r.series.eps_v == one.series.eps_v) << threads << " threads";
    EXPECT_TRUE(r.diagnostics.kinetic_energy == one.diagnostics.kinetic_energy) << threads << " threads";
  }
}

}  // namespace
}  // namespace demcal::exp
