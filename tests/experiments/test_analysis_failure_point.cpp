// Tests of failure_point.hpp on analytic curves with known peaks: the hump
// q = A (e / e0) exp(1 - e / e0) (maximum A at e0) and the saturating q = A (1 - exp(-e / e0))
// (no maximum), with seeded noise, a spike and a fake loop.
#include <gtest/gtest.h>

#include <cmath>

#include "demcal/exp/analysis/failure_point.hpp"
#include "test_analysis_synthetic.hpp"

namespace demcal::exp::analysis {
namespace {

constexpr double A = 3.0e6, e0 = 0.03, sigma_3 = 0.8e6;

double hump(double e) {
  return A * (e / e0) * std::exp(1.0 - e / e0);
}
double rising(double e) {
  return A * (1.0 - std::exp(-e / e0));
}

TEST(AnalysisFailurePoint, CleanHumpPeak) {
  const TriaxialSeries s = testing::curve_series(hump, 0.12, 1e-4, sigma_3, 0.0, 1);
  const FailurePoint f = find_failure(s);
  EXPECT_TRUE(f.peak_found);
  EXPECT_NEAR(f.q_f / A, 1.0, 1e-3);
  EXPECT_NEAR(f.eps_1_f, e0, 2e-4);
  EXPECT_NEAR(f.sigma_3_f, sigma_3, 1e-6);
  EXPECT_NEAR(f.sigma_1_f, sigma_3 + f.q_f, 1e-6);
  EXPECT_NEAR(f.p_f, sigma_3 + f.q_f / 3.0, 1e-6);
  // The window is truncated at the end, so the smoothed end value lags the falling curve.
  EXPECT_NEAR(f.q_residual / hump(0.12), 1.0, 0.03);
  EXPECT_NEAR(f.eps_v_final, 0.12 * 0.5, 1e-3);
}

// A single sample 20 % above the peak just after it: the raw maximum, never the failure point.
TEST(AnalysisFailurePoint, IgnoresSingleSampleSpikeAndNoise) {
  TriaxialSeries s = testing::curve_series(hump, 0.12, 1e-4, sigma_3, 0.01 * A, 42);
  const std::size_t spike = 350;  // eps_1 = 0.035, q about 0.986 A
  s.sigma_1[spike] = sigma_3 + 1.2 * hump(s.eps_1[spike]);
  const FailurePoint f = find_failure(s);
  EXPECT_TRUE(f.peak_found);
  EXPECT_NE(f.index, spike);
  EXPECT_NEAR(f.q_f / A, 1.0, 0.015);
  EXPECT_NEAR(f.eps_1_f, e0, 0.005);
}

TEST(AnalysisFailurePoint, RisingCurveFailsAtFinalStrain) {
  const TriaxialSeries s = testing::curve_series(rising, 0.05, 1e-4, sigma_3, 0.005 * A, 7);
  const FailurePoint f = find_failure(s);
  EXPECT_FALSE(f.peak_found);
  EXPECT_EQ(f.index, s.size() - 1);
  EXPECT_NEAR(f.q_f / rising(0.05), 1.0, 0.01);
  EXPECT_DOUBLE_EQ(f.q_f, f.q_residual);
}

// A plateau that never drops by the margin is not a peak either.
TEST(AnalysisFailurePoint, PlateauWithinMarginIsNoPeak) {
  auto plateau = [](double e) { return e < 0.02 ? A * e / 0.02 : A * (1.0 - 0.2 * (e - 0.02)); };
  const TriaxialSeries s = testing::curve_series(plateau, 0.08, 1e-4, sigma_3, 0.0, 1);
  EXPECT_FALSE(find_failure(s).peak_found);  // falls 1.2 % < 2 %
  FailureOptions tight;
  tight.drop_margin = 0.005;
  EXPECT_TRUE(find_failure(s, tight).peak_found);
}

// Samples inside an unload-reload loop are ignored even where they exceed the curve.
TEST(AnalysisFailurePoint, IgnoresLoopSamples) {
  TriaxialSeries s = testing::curve_series(hump, 0.12, 1e-4, sigma_3, 0.0, 1);
  for (std::size_t i = 500; i < 560; ++i) s.sigma_1[i] = sigma_3 + 1.5 * A;
  s.loops.push_back({500, 530, 560});
  const FailurePoint f = find_failure(s);
  EXPECT_NEAR(f.q_f / A, 1.0, 1e-3);
  EXPECT_NEAR(f.eps_1_f, e0, 2e-4);
}

TEST(AnalysisFailurePoint, EmptySeries) {
  const FailurePoint f = find_failure(TriaxialSeries{});
  EXPECT_FALSE(f.peak_found);
  EXPECT_FALSE(peak_passed(TriaxialSeries{}, 0.02, 0.01));
}

// The protocol's early stop on the hump recorded up to a growing final strain.
TEST(AnalysisFailurePoint, PeakPassed) {
  auto upto = [](double eps_max, auto curve) {
    return testing::curve_series(curve, eps_max, 1e-4, sigma_3, 0.0, 1);
  };
  EXPECT_FALSE(peak_passed(upto(0.02, hump), 0.02, 0.01));   // still rising
  EXPECT_FALSE(peak_passed(upto(0.032, hump), 0.02, 0.01));  // just past the top
  EXPECT_FALSE(peak_passed(upto(0.038, hump), 0.02, 0.01));  // fallen 3 %, only 0.8 % past
  EXPECT_TRUE(peak_passed(upto(0.038, hump), 0.02, 0.005));
  EXPECT_TRUE(peak_passed(upto(0.045, hump), 0.02, 0.01));   // fallen 9 %, 1.5 % past
  EXPECT_FALSE(peak_passed(upto(0.045, hump), 0.10, 0.01));  // not by 10 %
  EXPECT_FALSE(peak_passed(upto(0.12, rising), 0.02, 0.01));
}

}  // namespace
}  // namespace demcal::exp::analysis
