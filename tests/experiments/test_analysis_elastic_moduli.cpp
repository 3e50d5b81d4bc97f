// Tests of elastic_moduli.hpp. Reference: isotropic linear elasticity on a drained triaxial
// loop (sigma_3 constant): d(eps_1 - eps_r) = dq / (2 G), d eps_v = dp / K with dp = dq / 3;
// and exact power laws G = G_ref (p / p_ref)^m.
#include <gtest/gtest.h>

#include <cmath>

#include "demcal/exp/analysis/elastic_moduli.hpp"
#include "test_analysis_synthetic.hpp"

namespace demcal::exp::analysis {
namespace {

constexpr double G_true = 200e6, K_true = 300e6, s3 = 0.4e6;

// A short monotonic lead-in, then one elastic loop from q = 1.5 MPa down to 0.5 MPa and back,
// stresses recorded with Gaussian noise (sd 5 kPa on sigma_1, 2 kPa on sigma_3).
TriaxialSeries noisy_loop(std::uint64_t seed, int branch_samples = 200) {
  TriaxialSeries s;
  testing::Gaussian gauss(seed);
  const double q_top = 1.5e6, q_bottom = 0.5e6;
  // Strains of an elastic state at deviator q, relative to a plastic offset at the loop.
  const double d0 = 0.01, v0 = 0.002;  // eps_1 - eps_r and eps_v at q_top
  auto push = [&](double q) {
    const double d = d0 + (q - q_top) / (2.0 * G_true);
    const double v = v0 + (q - q_top) / 3.0 / K_true;
    const double eps_r = (v - d) / 3.0, eps_1 = d + eps_r;
    testing::push_sample(s, eps_1, eps_r, s3 + q + gauss(5e3), s3 + gauss(2e3));
  };
  for (int i = 0; i < 10; ++i) push(q_top * i / 10.0);  // lead-in (not elastic; unused)
  const std::size_t unload = s.size();
  for (int i = 0; i < branch_samples; ++i) push(q_top - (q_top - q_bottom) * i / branch_samples);
  const std::size_t reload = s.size();
  for (int i = 0; i < branch_samples; ++i) push(q_bottom + (q_top - q_bottom) * i / branch_samples);
  s.loops.push_back({unload, reload, s.size()});
  push(q_top);
  return s;
}

TEST(AnalysisElasticModuli, RecoversGAndKFromNoisyLoop) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const TriaxialSeries s = noisy_loop(seed);
    for (LoopBranch branch : {LoopBranch::reload, LoopBranch::unload, LoopBranch::both}) {
      LoopOptions o;
      o.branch = branch;
      const LoopModuli m = loop_moduli(s, 0, o);
      EXPECT_GT(m.n, 150);
      EXPECT_LT(m.G_se / G_true, 0.02);
      EXPECT_NEAR(m.G, G_true, 4.0 * m.G_se);
      EXPECT_NEAR(m.K, K_true, 4.0 * m.K_se);
      EXPECT_GT(m.r2_G, 0.99);
      EXPECT_NEAR(m.p_mean, s3 + 1.0e6 / 3.0, 0.1e6);
      EXPECT_LT(m.q_min, 0.52e6);
      EXPECT_GT(m.q_max, 1.2e6);
    }
  }
}

TEST(AnalysisElasticModuli, TopTrimDropsTheReyieldingEnd) {
  const TriaxialSeries s = noisy_loop(5);
  LoopOptions keep_all;
  keep_all.top_trim_fraction = 0.0;
  const int all = loop_moduli(s, 0, keep_all).n;
  const LoopModuli trimmed = loop_moduli(s, 0);
  EXPECT_EQ(all, 200);
  EXPECT_LT(trimmed.n, all);
  EXPECT_LT(trimmed.q_max, 1.42e6);
  EXPECT_EQ(loop_moduli(s).size(), 1u);
  EXPECT_TRUE(std::isnan(loop_moduli(s, 3).G));
}

TEST(AnalysisElasticModuli, PowerLawFitsAreExact) {
  std::vector<double> p, G;
  for (double pi : {0.27e6, 0.53e6, 0.93e6, 1.43e6, 1.8e6}) {
    p.push_back(pi);
    G.push_back(250e6 * std::pow(pi / 1e6, 0.5));
  }
  const GpFit free = fit_g_p(p, G);
  EXPECT_NEAR(free.G_ref / 250e6, 1.0, 1e-12);
  EXPECT_NEAR(free.m, 0.5, 1e-12);
  EXPECT_LT(free.m_se, 1e-10);
  EXPECT_EQ(free.n, 5);
  const GpFit fixed = fit_g_p_fixed_m(p, G, 0.5);
  EXPECT_NEAR(fixed.G_ref / 250e6, 1.0, 1e-12);
  EXPECT_EQ(fixed.m_se, 0.0);
  // Another reference pressure, another G_ref, same law.
  const GpFit at_01 = fit_g_p(p, G, 0.1e6);
  EXPECT_NEAR(at_01.G_ref / (250e6 * std::sqrt(0.1)), 1.0, 1e-12);
  // With m fixed wrongly, G_ref is the geometric-mean compromise and its error is positive.
  const GpFit wrong = fit_g_p_fixed_m(p, G, 0.3);
  EXPECT_GT(wrong.G_ref_se, 0.0);
}

TEST(AnalysisElasticModuli, PowerLawSkipsInvalidPoints) {
  const std::vector<double> p{0.5e6, 1e6, -1.0, 2e6}, G{100e6, std::nan(""), 5e6, 400e6};
  const GpFit f = fit_g_p(p, G);
  EXPECT_EQ(f.n, 2);
  EXPECT_NEAR(f.m, 1.0, 1e-12);  // G x4 over p x4
  EXPECT_TRUE(std::isnan(f.m_se));
}

}  // namespace
}  // namespace demcal::exp::analysis
