// The sensitivity study's pieces without DEM runs (the executor that runs the points is tested
// in tests/ensemble): log records round-trip, the influence rule on synthetic curves (reference:
// noise alone must rate Low, a shift of many noise widths High), and Morris effects of known
// functions (reference: a linear function's elementary effects are its coefficients exactly, with
// zero spread).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "demcal/exp/sensitivity/influence.hpp"
#include "demcal/exp/sensitivity/morris.hpp"
#include "demcal/exp/sensitivity/study.hpp"

namespace demcal::exp::sensitivity {
namespace {

TEST(StudyLog, RecordRoundTripsAndTornLinesAreRejected) {
  RunRecord r;
  r.key = "fidelity=ci|sigma_3=800000|seed=2";
  r.seed = 2;
  r.ok = true;
  r.q_f = 1.8394e6;
  r.G = 1.819e8;
  r.eta = {0.5, 1.0};
  r.beta_deg = {80.25, std::nan("")};
  r.xi = {0.001, 0.02};
  const std::string line = format_record(r);
  const auto back = parse_record(line);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->key, r.key);
  EXPECT_EQ(back->q_f, r.q_f);
  EXPECT_EQ(back->beta_deg[0], 80.25);
  EXPECT_TRUE(std::isnan(back->beta_deg[1]));
  EXPECT_FALSE(parse_record(line.substr(0, line.size() - 5)));
  EXPECT_FALSE(parse_record("garbage"));
}

// K values x n seeds of curves beta = 90 + shift * v + noise on a 20-point grid.
std::vector<std::vector<RunRecord>> synthetic(int K, int n, double shift, double noise,
                                              unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, noise);
  std::vector<std::vector<RunRecord>> out(K, std::vector<RunRecord>(n));
  for (int v = 0; v < K; ++v)
    for (int s = 0; s < n; ++s) {
      RunRecord& r = out[v][s];
      r.ok = true;
      for (int i = 1; i <= 20; ++i) {
        r.eta.push_back(0.05 * i);
        r.beta_deg.push_back(90 + shift * v + g(rng));
        r.xi.push_back(0.01 * i + g(rng) * 1e-3);
      }
    }
  return out;
}

std::vector<std::vector<const RunRecord*>> pointers(const std::vector<std::vector<RunRecord>>& x) {
  std::vector<std::vector<const RunRecord*>> p(x.size());
  for (std::size_t v = 0; v < x.size(); ++v)
    for (const RunRecord& r : x[v]) p[v].push_back(&r);
  return p;
}

TEST(Influence, NoiseAloneIsLowAndALargeShiftIsHigh) {
  const InfluenceRule rule;
  // Noise only: R should be near 1 (its definition); over 20 seeds of the synthetic set no
  // case reaches Medium. (Grid points share no noise here, so R is a little below 1.)
  int low = 0;
  for (unsigned s = 0; s < 20; ++s) {
    const auto x = synthetic(5, 3, 0.0, 2.0, s);
    const Influence inf = influence(pointers(x), 0, rule);
    low += inf.level == "Low" && inf.level_local == "Low";
    EXPECT_LT(inf.ratio, 2.0);
    EXPECT_LT(inf.ratio_local, 2.0);
  }
  EXPECT_EQ(low, 20);
  const auto big = synthetic(5, 3, 5.0, 2.0, 99);  // 20 deg across the sweep against 2 deg noise
  const Influence hi = influence(pointers(big), 0, rule);
  EXPECT_EQ(hi.level, "High");
  EXPECT_EQ(hi.level_local, "High");
  EXPECT_NEAR(hi.spread, 20.0, 3.0);
  EXPECT_NEAR(hi.sigma, 2.0, 0.4);
  // Grid points outside [eta_lo, eta_hi] are not used: 0.30 .. 0.95 is 14 points.
  EXPECT_EQ(hi.grid_points, 14u);
  // One seed: no noise estimate, no level.
  const auto one = synthetic(5, 1, 5.0, 2.0, 1);
  EXPECT_EQ(influence(pointers(one), 0, rule).level, "n/a");
}

TEST(Morris, LinearFunctionGivesItsCoefficientsAndInteractionsShowAsSpread) {
  const std::size_t k = 4;
  const MorrisDesign d = morris_design(k, 6, 4, 3);
  ASSERT_EQ(d.points.size(), 6 * (k + 1));
  for (std::size_t t = 0; t < 6; ++t) {  // each factor moved once per trajectory by +-2/3
    std::vector<int> moved(k, 0);
    for (std::size_t j = 0; j < k; ++j) {
      moved[d.changed[t * k + j]]++;
      EXPECT_NEAR(std::abs(d.step[t * k + j]), 2.0 / 3.0, 1e-12);
    }
    for (int m : moved) EXPECT_EQ(m, 1);
  }
  for (const auto& x : d.points)
    for (double v : x) EXPECT_TRUE(v >= -1e-12 && v <= 1 + 1e-12);
  const double a[k] = {3.0, -1.0, 0.5, 0.0};
  std::vector<double> y, yi;
  for (const auto& x : d.points) {
    double s = 0;
    for (std::size_t i = 0; i < k; ++i) s += a[i] * x[i];
    y.push_back(s);
    yi.push_back(x[0] * x[1]);
  }
  const std::vector<MorrisEffect> e = morris_effects(d, k, y);
  for (std::size_t i = 0; i < k; ++i) {
    EXPECT_NEAR(e[i].mu, a[i], 1e-12);
    EXPECT_NEAR(e[i].mu_star, std::abs(a[i]), 1e-12);
    EXPECT_NEAR(e[i].sigma, 0.0, 1e-12);
  }
  const std::vector<MorrisEffect> ei = morris_effects(d, k, yi);
  EXPECT_GT(ei[0].sigma, 0.05);  // the effect of x0 depends on x1
  EXPECT_NEAR(ei[2].mu_star, 0.0, 1e-12);
}

}  // namespace
}  // namespace demcal::exp::sensitivity
