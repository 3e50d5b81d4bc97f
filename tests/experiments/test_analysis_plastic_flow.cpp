// Tests of plastic_flow.hpp and analyze.hpp on an analytic elastic-plastic path with a known
// dilatancy angle psi. Reference (derived here): with isotropic elasticity (G, K), yield at
// q_y, linear hardening q = q_y + H eps_s^p and a constant dilatancy ratio
// d eps_v^p / d eps_s^p = -tan(psi), Eq. 7 gives tan(beta) = d eps_s^p / d eps_v^p
// = -1 / tan(psi), i.e. beta = atan2(1, -tan(psi)) = 90 deg + psi; Eq. 8 accumulated gives
// xi = eps_s^p sqrt(tan(psi)^2 / 3 + 3 / 2), since d eps_1^p = d eps_v^p / 3 + d eps_s^p and
// d eps_r^p = d eps_v^p / 3 - d eps_s^p / 2.
#include <gtest/gtest.h>

#include <cmath>

#include "demcal/exp/analysis/analyze.hpp"
#include "demcal/exp/analysis/angles.hpp"
#include "demcal/exp/analysis/plastic_flow.hpp"
#include "test_analysis_synthetic.hpp"

namespace demcal::exp::analysis {
namespace {

struct Material {
  double G = 50e6, K = 60e6, s3 = 0.8e6;
  double q_y = 1.2e6, H = 40e6, q_peak = 3.0e6, H_soft = 20e6;
  double psi = rad_from_deg(15.0);
};

// Records the state (q, eps_s^p) as strains and stresses.
void push_state(TriaxialSeries& s, const Material& m, double q, double x) {
  const double eps_s = q / (3.0 * m.G) + x;
  const double eps_v = q / 3.0 / m.K - std::tan(m.psi) * x;
  testing::push_sample(s, eps_v / 3.0 + eps_s, eps_v / 3.0 - eps_s / 2.0, m.s3 + q, m.s3);
}

// Elastic to q_y, hardening to q_peak with one elastic unload-reload loop at q_loop, then
// softening; steps of about 1e-5 axial strain.
TriaxialSeries elastic_plastic_path(const Material& m, double q_loop, double dq_loop) {
  TriaxialSeries s;
  s.sigma_3_target = m.s3;
  const int n_el = 1000;
  for (int i = 0; i < n_el; ++i) push_state(s, m, m.q_y * i / n_el, 0.0);
  const double x_peak = (m.q_peak - m.q_y) / m.H, x_loop = (q_loop - m.q_y) / m.H;
  const double dx = 1e-5;
  bool looped = false;
  for (double x = 0.0; x < x_peak; x += dx) {
    push_state(s, m, m.q_y + m.H * x, x);
    if (!looped && x >= x_loop) {
      looped = true;
      const double q_top = m.q_y + m.H * x;
      const int k = 300;
      LoopIndices loop;
      loop.unload_begin = s.size();
      for (int i = 1; i <= k; ++i) push_state(s, m, q_top - dq_loop * i / k, x);
      loop.reload_begin = s.size();
      for (int i = 1; i < k; ++i) push_state(s, m, q_top - dq_loop + dq_loop * i / k, x);
      loop.reload_end = s.size();
      s.loops.push_back(loop);
    }
  }
  for (double x = x_peak; x < x_peak + 0.03; x += dx) {
    push_state(s, m, m.q_peak - m.H_soft * (x - x_peak), x);
  }
  return s;
}

double expected_xi(const Material& m, double q) {
  const double t = std::tan(m.psi);
  return std::max(q - m.q_y, 0.0) / m.H * std::sqrt(t * t / 3.0 + 1.5);
}

TEST(AnalysisPlasticFlow, BetaIsNinetyPlusPsiAndXiAccumulates) {
  const Material m;
  const TriaxialSeries s = elastic_plastic_path(m, 2.0e6, 1.0e6);
  const FailurePoint f = find_failure(s);
  ASSERT_TRUE(f.peak_found);
  EXPECT_NEAR(f.q_f / m.q_peak, 1.0, 0.02);
  const PlasticFlow flow = plastic_flow(s, f, m.G, m.K);
  ASSERT_EQ(flow.eta_f_grid.size(), 20u);
  EXPECT_DOUBLE_EQ(flow.eta_f_grid.front(), 0.05);
  EXPECT_DOUBLE_EQ(flow.eta_f_grid.back(), 1.0);
  for (std::size_t g = 0; g < flow.eta_f_grid.size(); ++g) {
    const double eta = flow.eta_f_grid[g];
    SCOPED_TRACE(eta);
    if (eta <= 0.2) {  // elastic, windows clear of the yield point: no flow direction
      EXPECT_TRUE(std::isnan(flow.beta_deg[g]));
      EXPECT_NEAR(flow.xi[g], 0.0, 1e-12);
    }
    if (eta >= 0.5 && eta <= 0.9) {  // plastic, windows clear of yield and peak
      EXPECT_NEAR(flow.beta_deg[g], 90.0 + 15.0, 1e-6);
      // 1e-6: where eps_v turns from contraction to dilation at yield, its median leaves a
      // tiny detour in the smoothed plastic path (about 1e-7 of xi), nothing else.
      EXPECT_NEAR(flow.xi[g], expected_xi(m, eta * f.q_f), 1e-6);
    }
  }
  EXPECT_FALSE(std::isnan(flow.beta_deg.back()));  // eta_f = 1 is reached at the peak
  EXPECT_GT(flow.xi.back(), flow.xi[17]);
}

// Compressive flow (negative psi) gives beta below 90 degrees.
TEST(AnalysisPlasticFlow, CompressiveFlowBelowNinety) {
  Material m;
  m.psi = rad_from_deg(-20.0);
  const TriaxialSeries s = elastic_plastic_path(m, 2.0e6, 1.0e6);
  const PlasticFlow flow = plastic_flow(s, find_failure(s), m.G, m.K);
  EXPECT_NEAR(flow.beta_deg[13], 70.0, 1e-6);  // eta_f = 0.7
}

TEST(AnalysisPlasticFlow, NoModuliNoFlow) {
  const Material m;
  const TriaxialSeries s = elastic_plastic_path(m, 2.0e6, 1.0e6);
  const PlasticFlow flow = plastic_flow(s, find_failure(s), std::nan(""), m.K);
  ASSERT_EQ(flow.beta_deg.size(), 20u);
  for (double b : flow.beta_deg) EXPECT_TRUE(std::isnan(b));
  for (double x : flow.xi) EXPECT_TRUE(std::isnan(x));
}

// The whole pipeline: G and K come from the loop, then the flow matches the analytic one.
TEST(AnalysisPlasticFlow, AnalyzeTestUsesTheLoopModuli) {
  const Material m;
  const TriaxialSeries s = elastic_plastic_path(m, 2.0e6, 1.0e6);
  const TestAnalysis t = analyze_test(s);
  ASSERT_EQ(t.loops.size(), 1u);
  EXPECT_NEAR(t.loops[0].G / m.G, 1.0, 1e-9);
  EXPECT_NEAR(t.loops[0].K / m.K, 1.0, 1e-9);
  EXPECT_NEAR(t.G_flow / m.G, 1.0, 1e-9);
  EXPECT_NEAR(t.flow.beta_deg[13], 105.0, 1e-6);
  EXPECT_TRUE(t.failure.peak_found);
}

// A set at the paper's pressures with MC failure and G proportional to sqrt(p).
TEST(AnalysisPlasticFlow, AnalyzeSetFitsEnvelopeAndGp) {
  const double phi = rad_from_deg(38.4), c = 0.088e6;
  const double kp = (1.0 + std::sin(phi)) / (1.0 - std::sin(phi));
  std::vector<TriaxialSeries> set;
  for (double s3 : {0.2e6, 0.4e6, 0.8e6, 1.3e6, 1.6e6}) {
    Material m;
    m.s3 = s3;
    m.q_peak = (kp - 1.0) * s3 + 2.0 * c * std::sqrt(kp);
    m.q_y = 0.4 * m.q_peak;
    m.H = m.q_peak / 0.04;
    m.G = 200e6 * std::sqrt(s3 / 1e6);  // p at the loop is not s3, so not exactly sqrt(p)
    set.push_back(elastic_plastic_path(m, 0.6 * m.q_peak, 0.3 * m.q_peak));
  }
  const SetAnalysis a = analyze_set(set);
  ASSERT_EQ(a.tests.size(), 5u);
  EXPECT_EQ(a.envelope.n, 5);
  // The smoothed peak sits slightly under the kinked analytic peak; the envelope stays close.
  EXPECT_NEAR(deg_from_rad(a.envelope.phi_mc), 38.4, 0.5);
  EXPECT_NEAR(deg_from_rad(a.envelope.phi_dp), 38.4, 0.5);
  EXPECT_EQ(a.gp_free.n, 5);
  EXPECT_GT(a.gp_free.m, 0.2);
  EXPECT_LT(a.gp_free.m, 0.6);
  EXPECT_EQ(a.gp_sqrt.m, 0.5);
  EXPECT_GT(a.gp_sqrt.G_ref, 0.0);
}

}  // namespace
}  // namespace demcal::exp::analysis
