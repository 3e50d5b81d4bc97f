// Tests of envelope.hpp. References: the paper's Table 2 and Fig. 5
// (/work/shared/reference/000_dbc77fc1c8f48e95.txt; DESIGN.md §6 "Check"), and exact
// Mohr-Coulomb failure points sigma_1f = K_p sigma_3 + 2 c sqrt(K_p).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "demcal/exp/analysis/angles.hpp"
#include "demcal/exp/analysis/envelope.hpp"
#include "test_analysis_synthetic.hpp"

namespace demcal::exp::analysis {
namespace {

constexpr double MPa = 1e6;

// Paper: phi 40.2 deg, c 0.009 MPa <-> alpha 0.316, k 0.01 MPa (group A); phi 38.4 deg,
// c 0.088 MPa <-> alpha 0.302, k 0.1 MPa (group B). The exact conversion of group A gives
// alpha = 0.31654, which the paper prints as 0.316 (truncated, not rounded), hence 1e-3.
TEST(AnalysisEnvelope, PaperConversionsToThreeDecimals) {
  const DruckerPrager a = dp_from_mc(rad_from_deg(40.2), 0.009 * MPa);
  EXPECT_NEAR(a.alpha, 0.316, 1e-3);
  EXPECT_NEAR(a.k / MPa, 0.010, 5e-4);
  const DruckerPrager b = dp_from_mc(rad_from_deg(38.4), 0.088 * MPa);
  EXPECT_NEAR(b.alpha, 0.302, 5e-4);
  EXPECT_NEAR(b.k / MPa, 0.100, 5e-4);
  // And from the paper's printed DP values back to its Table 2 (to its printed precision).
  const MohrCoulomb ma = mc_from_dp(0.316, 0.010 * MPa);
  EXPECT_NEAR(deg_from_rad(ma.phi), 40.2, 0.1);
  EXPECT_NEAR(ma.c / MPa, 0.009, 5e-4);
  const MohrCoulomb mb = mc_from_dp(0.302, 0.100 * MPa);
  EXPECT_NEAR(deg_from_rad(mb.phi), 38.4, 0.1);
  EXPECT_NEAR(mb.c / MPa, 0.088, 5e-4);
}

TEST(AnalysisEnvelope, ConversionsAreExactInverses) {
  for (double phi_deg : {20.0, 38.4, 40.2, 41.5}) {
    for (double c : {0.0, 9e3, 88e3, 114e3}) {
      const DruckerPrager dp = dp_from_mc(rad_from_deg(phi_deg), c);
      const MohrCoulomb mc = mc_from_dp(dp.alpha, dp.k);
      EXPECT_NEAR(deg_from_rad(mc.phi), phi_deg, 1e-12);
      EXPECT_NEAR(mc.c, c, 1e-9);
    }
  }
}

std::vector<double> mc_sigma_1(const std::vector<double>& s3, double phi, double c) {
  const double kp = (1.0 + std::sin(phi)) / (1.0 - std::sin(phi));
  std::vector<double> s1;
  for (double v : s3) s1.push_back(kp * v + 2.0 * c * std::sqrt(kp));
  return s1;
}

const std::vector<double> paper_sigma_3{0.2 * MPa, 0.4 * MPa, 0.8 * MPa, 1.3 * MPa, 1.6 * MPa};

// Exact MC failure points at the paper's confining pressures: both routes return phi and c.
TEST(AnalysisEnvelope, RecoversExactMohrCoulomb) {
  for (auto [phi_deg, c] : {std::pair{38.4, 0.088 * MPa}, std::pair{40.2, 0.009 * MPa}}) {
    const double phi = rad_from_deg(phi_deg);
    const Envelope e = fit_envelope(paper_sigma_3, mc_sigma_1(paper_sigma_3, phi, c));
    EXPECT_EQ(e.n, 5);
    EXPECT_NEAR(e.phi_dp, phi, 1e-9);
    EXPECT_NEAR(e.c_dp / c, 1.0, 1e-9);
    EXPECT_NEAR(e.phi_mc, phi, 1e-9);
    EXPECT_NEAR(e.c_mc / c, 1.0, 1e-9);
    const DruckerPrager dp = dp_from_mc(phi, c);
    EXPECT_NEAR(e.alpha, dp.alpha, 1e-12);
    EXPECT_NEAR(e.k / dp.k, 1.0, 1e-9);
    EXPECT_NEAR(e.r2, 1.0, 1e-12);
    EXPECT_LT(e.alpha_se, 1e-9);
    EXPECT_LT(e.phi_mc_se, 1e-9);
  }
}

TEST(AnalysisEnvelope, FromFailurePointsAndTwoPointNanErrors) {
  const double phi = rad_from_deg(39.1), c = 0.114 * MPa;
  const std::vector<double> s3{0.4 * MPa, 1.3 * MPa};
  const std::vector<double> s1 = mc_sigma_1(s3, phi, c);
  std::vector<FailurePoint> points(2);
  for (int i = 0; i < 2; ++i) {
    points[i].sigma_3_f = s3[i];
    points[i].sigma_1_f = s1[i];
  }
  const Envelope e = fit_envelope(points);
  EXPECT_EQ(e.n, 2);
  EXPECT_NEAR(e.phi_mc, phi, 1e-9);
  EXPECT_NEAR(e.phi_dp, phi, 1e-9);
  EXPECT_TRUE(std::isnan(e.alpha_se));
  EXPECT_TRUE(std::isnan(e.phi_mc_se));
  EXPECT_TRUE(std::isnan(e.c_mc_se));
}

// Noisy failure points: the delta-method standard errors must describe the scatter of phi
// and c over repeated seeded experiments (their ratio to the empirical spread near 1).
TEST(AnalysisEnvelope, DeltaMethodErrorsMatchMonteCarloSpread) {
  const double phi = rad_from_deg(38.4), c = 0.088 * MPa;
  const std::vector<double> exact = mc_sigma_1(paper_sigma_3, phi, c);
  testing::Gaussian gauss(20240611);
  const int trials = 4000;
  double sum_phi = 0, sum_phi2 = 0, sum_c = 0, sum_c2 = 0, se_phi = 0, se_c = 0;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> s1 = exact;
    for (double& v : s1) v += gauss(0.05 * MPa);
    const Envelope e = fit_envelope(paper_sigma_3, s1);
    sum_phi += e.phi_mc;
    sum_phi2 += e.phi_mc * e.phi_mc;
    sum_c += e.c_mc;
    sum_c2 += e.c_mc * e.c_mc;
    se_phi += e.phi_mc_se * e.phi_mc_se;
    se_c += e.c_mc_se * e.c_mc_se;
  }
  const double sd_phi = std::sqrt(sum_phi2 / trials - std::pow(sum_phi / trials, 2));
  const double sd_c = std::sqrt(sum_c2 / trials - std::pow(sum_c / trials, 2));
  EXPECT_NEAR(std::sqrt(se_phi / trials) / sd_phi, 1.0, 0.1);
  EXPECT_NEAR(std::sqrt(se_c / trials) / sd_c, 1.0, 0.1);
}

}  // namespace
}  // namespace demcal::exp::analysis
