// Protocol options and scene validation. References: the protocol's own contract
// (triaxial.hpp: stop once the peak is found and passed; DESIGN.md §4 "a scene pays only for
// what it uses") and the config layer's contract (io/diagnostics.hpp: every problem reported
// at once with its YAML path).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "demcal/exp/analysis/elastic_moduli.hpp"
#include "demcal/exp/analysis/stress_strain.hpp"
#include "demcal/io/diagnostics.hpp"
#include "test_triaxial_helpers.hpp"

namespace demcal::exp {
namespace {

// Reference: the same test without the early stop (runs to max_axial_strain). Group B at
// 1.6 MPa peaks near 8 % axial strain at ci, well before the 15 % maximum.
TEST(TriaxialProtocol, StopAfterPeakEndsEarlierWithFewerSteps) {
  const Scene scene = testing::group_b();
  const auto spec = testing::cached_specimen(scene);
  const TriaxialResult full = run_triaxial(scene, {.sigma_3 = 1.6e6}, spec);
  const TriaxialResult early =
      run_triaxial(scene, {.sigma_3 = 1.6e6, .stop_after_peak = true}, spec);
  ASSERT_TRUE(full.ok) << full.failure;
  ASSERT_TRUE(early.ok) << early.failure;
  ASSERT_TRUE(early.summary.peak_found);
  const double eps_max = scene.protocol.max_axial_strain;
  EXPECT_GE(full.series.eps_1.back(), eps_max);
  EXPECT_LT(early.series.eps_1.back(), eps_max);
  EXPECT_LT(early.summary.steps, full.summary.steps);
  // Stopped only once the peak was passed by the margin in strain ...
  EXPECT_GE(early.series.eps_1.back(), early.summary.eps_1_f + scene.protocol.stop_margin_strain);
  // ... and the two runs are the same test up to the stop: identical samples. (The q_f of
  // the two may differ: the early stop cannot see a later rise. Here the full run's q climbs
  // again after the first peak and ends higher, so q_f(early) <= q_f(full).)
  ASSERT_LE(early.series.size(), full.series.size());
  EXPECT_TRUE(std::equal(early.series.sigma_1.begin(), early.series.sigma_1.end(),
                         full.series.sigma_1.begin()));
  EXPECT_TRUE(std::equal(early.series.sigma_3.begin(), early.series.sigma_3.end(),
                         full.series.sigma_3.begin()));
  EXPECT_LE(early.summary.q_f, full.summary.q_f);
  // Both ran the same steps before shearing, and the rest is the shearing: its time over its
  // steps is the same step in both runs (the full run shears 1.5x as many steps, so
  // a count that put shear steps before the shear, or missed some, gives two different
  // steps). The step is constant while shearing here (the two agree to the last bit, 750
  // steps before it at ci), and a count off by one step would move the ratio by 7e-5.
  EXPECT_EQ(early.summary.steps_before_shear, full.summary.steps_before_shear);
  EXPECT_GT(early.summary.steps_before_shear, 0);
  auto shear_dt = [](const TriaxialResult& r) {
    const long shear_steps = r.summary.steps - r.summary.steps_before_shear;
    return r.series.time.back() / static_cast<double>(shear_steps);
  };
  EXPECT_NEAR(shear_dt(early) / shear_dt(full), 1.0, 1e-9);
  std::printf("%ld steps before shearing; shear time per step %.17g s (early) and %.17g s (full)\n",
              full.summary.steps_before_shear, shear_dt(early), shear_dt(full));
  std::printf("early stop at eps_1 %.4f after %ld steps (peak %.3f MPa at %.4f); full run %ld "
              "steps to %.4f, q_f %.3f MPa\n",
              early.series.eps_1.back(), early.summary.steps, early.summary.q_f / 1e6,
              early.summary.eps_1_f, full.summary.steps, full.series.eps_1.back(),
              full.summary.q_f / 1e6);
}

// Reference: convergence in the loop speed (a loop's modulus is the quasi-static elastic
// response only once slowing the loop further no longer moves it). The default
// protocol.cycle_speed_fraction (0.1) against half of it, group B at 0.8 MPa: each loop's G
// within 8 % (measured 2-3 % for seeds 1-3 at 0.8 and 1.6 MPa, session 19). At the shearing
// speed itself (fraction 1) the unload ended within a few samples and gave G 680-1014 MPa,
// 7x the converged value: the check that fails if the loops are run at the shearing speed.
TEST(TriaxialProtocol, LoopModulusIsConvergedInTheLoopSpeed) {
  const Scene scene = testing::group_b();
  const Scene slower = testing::group_b({{"protocol.cycle_speed_fraction", "0.05"}});
  ASSERT_DOUBLE_EQ(scene.protocol.cycle_speed_fraction, 0.1);
  const auto spec = testing::cached_specimen(scene);
  const TriaxialRequest req{.sigma_3 = 0.8e6, .cycles = true, .stop_after_peak = true};
  const TriaxialResult a = run_triaxial(scene, req, spec);
  const TriaxialResult b = run_triaxial(slower, req, spec);
  ASSERT_TRUE(a.ok) << a.failure;
  ASSERT_TRUE(b.ok) << b.failure;
  ASSERT_EQ(a.series.loops.size(), 2u);
  ASSERT_EQ(b.series.loops.size(), 2u);
  const auto ga = analysis::loop_moduli(a.series), gb = analysis::loop_moduli(b.series);
  for (std::size_t k = 0; k < 2; ++k) {
    // Each branch resolved: at least 10 samples from the reversal to the unload's end.
    const auto& l = a.series.loops[k];
    EXPECT_GE(l.reload_begin - l.unload_begin, 10u) << "loop " << k;
    ASSERT_TRUE(std::isfinite(ga[k].G) && std::isfinite(gb[k].G)) << "loop " << k;
    EXPECT_NEAR(ga[k].G / gb[k].G, 1.0, 0.08) << "loop " << k;
    std::printf("loop %zu: G %.1f MPa at fraction 0.1, %.1f MPa at 0.05 (%zu unload samples)\n",
                k, ga[k].G / 1e6, gb[k].G / 1e6, l.reload_begin - l.unload_begin);
  }
}

// Reference: the same specimen's test without loops (a loop must leave the monotonic curve
// where it found it; the two runs differ only by chaos, 0.003-0.01 MPa on average here).
// With the platens' speed changed at once, the reversal dropped q by 0.11-0.19 MPa within a
// sample and the return to the shearing speed threw q 0.33-0.37 MPa above the curve at 1.6
// MPa; with the default ramp (0.5 % strain) 0.025-0.044 MPa above and no drop (session 19,
// seeds 1-3). The bounds, 0.1 MPa over and 0.05 MPa of drop, fail for the instant change.
TEST(TriaxialProtocol, LoopsRejoinTheMonotonicCurveWithoutAJump) {
  const Scene scene = testing::group_b();
  ASSERT_DOUBLE_EQ(scene.protocol.cycle_ramp_strain, 0.005);
  const auto spec = testing::cached_specimen(scene);
  const TriaxialResult loops =
      run_triaxial(scene, {.sigma_3 = 1.6e6, .cycles = true, .stop_after_peak = true}, spec);
  const TriaxialResult mono =
      run_triaxial(scene, {.sigma_3 = 1.6e6, .stop_after_peak = true}, spec);
  ASSERT_TRUE(loops.ok) << loops.failure;
  ASSERT_TRUE(mono.ok) << mono.failure;
  const TriaxialSeries& s = loops.series;
  ASSERT_EQ(s.loops.size(), 2u);
  const std::vector<double> q = analysis::deviator_stress(s);
  const std::vector<double> q_mono = analysis::deviator_stress(mono.series);
  auto q_mono_at = [&](double eps) {  // the monotonic q, interpolated in eps_1
    const std::vector<double>& e = mono.series.eps_1;
    const auto it = std::lower_bound(e.begin(), e.end(), eps);
    const std::size_t i = std::clamp<std::size_t>(it - e.begin(), 1, e.size() - 1);
    const double t = (eps - e[i - 1]) / (e[i] - e[i - 1]);
    return q_mono[i - 1] + t * (q_mono[i] - q_mono[i - 1]);
  };
  for (std::size_t k = 0; k < 2; ++k) {
    const LoopIndices& l = s.loops[k];
    double drop = 0.0;
    for (std::size_t i = l.unload_begin + 1; i <= l.unload_begin + 3; ++i)
      drop = std::max(drop, q[l.unload_begin] - q[i]);
    double over = -1e300;
    for (std::size_t i = l.reload_end; i < std::min(s.size(), l.reload_end + 40); ++i)
      over = std::max(over, q[i] - q_mono_at(s.eps_1[i]));
    EXPECT_LT(drop, 0.05e6) << "loop " << k;
    EXPECT_LT(over, 0.1e6) << "loop " << k;
    std::printf("loop %zu: drop at the reversal %.3f MPa, above the monotonic curve after it "
                "%.3f MPa\n", k, drop / 1e6, over / 1e6);
  }
}

// Reference: io::ConfigError lists every problem with its path. A modulus without its unit
// and a porosity outside (0.05, 0.6) are both reported, in one error.
TEST(TriaxialProtocol, BadSceneOverridesReportEveryPath) {
  try {
    testing::group_b({{"materials.ball_ball.effective_modulus", "200"},
                      {"specimen.porosity", "0.9"}});
    FAIL() << "expected io::ConfigError";
  } catch (const io::ConfigError& e) {
    const std::string what = e.what();
    std::vector<std::string> paths;
    for (const io::Problem& p : e.problems()) paths.push_back(p.path);
    EXPECT_NE(std::find(paths.begin(), paths.end(), "materials.ball_ball.effective_modulus"),
              paths.end())
        << what;
    EXPECT_NE(std::find(paths.begin(), paths.end(), "specimen.porosity"), paths.end()) << what;
    EXPECT_NE(what.find("materials.ball_ball.effective_modulus"), std::string::npos) << what;
    EXPECT_NE(what.find("specimen.porosity"), std::string::npos) << what;
    std::printf("%s\n", what.c_str());
  }
}

// Reference: load_scene's contract; an override adds a key the file does not write, and the
// scene parser refuses a key it does not know, naming it.
TEST(TriaxialProtocol, OverrideOfUnknownPathIsRefused) {
  try {
    testing::group_b({{"materials.ball_ball.stiffnes", "1"}});
    FAIL() << "expected io::ConfigError";
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("materials.ball_ball.stiffnes"), std::string::npos)
        << e.what();
  }
}

// The shipped scene writes neither protocol.inertial_number nor numerics.max_overlap_fraction;
// an override (triaxial --set, a study's set:) adds them and the parser reads them.
TEST(TriaxialProtocol, OverrideAddsAKeyTheSceneDoesNotWrite) {
  const Scene s = testing::group_b(
      {{"protocol.inertial_number", "5e-3"}, {"numerics.max_overlap_fraction", "0.9"}});
  EXPECT_EQ(s.protocol.inertial_number, 5e-3);
  EXPECT_EQ(s.numerics.max_overlap_fraction, 0.9);
}

}  // namespace
}  // namespace demcal::exp
