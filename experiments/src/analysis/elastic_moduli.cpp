// Loop moduli by straight-line fits over a loop branch, and the log-log G(p) fit.
#include "demcal/exp/analysis/elastic_moduli.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "demcal/exp/analysis/linear_fit.hpp"
#include "demcal/exp/analysis/stress_strain.hpp"

namespace demcal::exp::analysis {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

}  // namespace

LoopModuli loop_moduli(const TriaxialSeries& s, std::size_t loop, const LoopOptions& options) {
  LoopModuli m{loop, nan, nan, nan, nan, nan, nan, nan, nan, nan, 0};
  if (loop >= s.loops.size()) return m;
  const LoopIndices& li = s.loops[loop];
  const std::size_t n = s.size();
  std::size_t begin = li.reload_begin, end = li.reload_end;
  if (options.branch == LoopBranch::unload) end = li.reload_begin;
  if (options.branch != LoopBranch::reload) begin = li.unload_begin;
  end = std::min(end, n);
  if (begin >= end) return m;

  double q_lo = std::numeric_limits<double>::infinity(), q_hi = -q_lo;
  for (std::size_t i = begin; i < end; ++i) {
    const double q = deviator_stress(s.sigma_1[i], s.sigma_3[i]);
    q_lo = std::min(q_lo, q);
    q_hi = std::max(q_hi, q);
  }
  const double q_cut = q_hi - options.top_trim_fraction * (q_hi - q_lo);
  std::vector<double> x, q, eps_v, p;
  for (std::size_t i = begin; i < end; ++i) {
    const double qi = deviator_stress(s.sigma_1[i], s.sigma_3[i]);
    if (options.top_trim_fraction > 0.0 && qi > q_cut) continue;
    x.push_back(2.0 * (s.eps_1[i] - s.eps_r[i]));
    q.push_back(qi);
    eps_v.push_back(s.eps_v[i]);
    p.push_back(mean_stress(s.sigma_1[i], s.sigma_3[i]));
  }
  m.n = static_cast<int>(q.size());
  if (m.n < 2) return m;
  const LinearFit g = fit_line(x, q);
  const LinearFit k = fit_line(eps_v, p);
  m.G = g.slope;
  m.G_se = g.slope_se;
  m.r2_G = g.r2;
  m.K = k.slope;
  m.K_se = k.slope_se;
  m.r2_K = k.r2;
  double sum_p = 0.0;
  for (double v : p) sum_p += v;
  m.p_mean = sum_p / m.n;
  m.q_min = *std::min_element(q.begin(), q.end());
  m.q_max = *std::max_element(q.begin(), q.end());
  return m;
}

std::vector<LoopModuli> loop_moduli(const TriaxialSeries& series, const LoopOptions& options) {
  std::vector<LoopModuli> out;
  for (std::size_t i = 0; i < series.loops.size(); ++i) {
    out.push_back(loop_moduli(series, i, options));
  }
  return out;
}

namespace {

void log_points(const std::vector<double>& p, const std::vector<double>& G, double p_ref,
                std::vector<double>& lx, std::vector<double>& ly) {
  for (std::size_t i = 0; i < p.size() && i < G.size(); ++i) {
    if (std::isfinite(p[i]) && std::isfinite(G[i]) && p[i] > 0.0 && G[i] > 0.0) {
      lx.push_back(std::log(p[i] / p_ref));
      ly.push_back(std::log(G[i]));
    }
  }
}

}  // namespace

GpFit fit_g_p(const std::vector<double>& p, const std::vector<double>& G, double p_ref) {
  std::vector<double> lx, ly;
  log_points(p, G, p_ref, lx, ly);
  const LinearFit f = fit_line(lx, ly);
  const double g_ref = std::exp(f.intercept);
  return {g_ref, p_ref, f.slope, f.slope_se, g_ref * f.intercept_se, static_cast<int>(lx.size())};
}

GpFit fit_g_p_fixed_m(const std::vector<double>& p, const std::vector<double>& G, double m,
                      double p_ref) {
  std::vector<double> lx, ly;
  log_points(p, G, p_ref, lx, ly);
  const int n = static_cast<int>(lx.size());
  GpFit fit{nan, p_ref, m, 0.0, nan, n};
  if (n == 0) return fit;
  double mean = 0.0;
  for (int i = 0; i < n; ++i) mean += ly[i] - m * lx[i];
  mean /= n;
  fit.G_ref = std::exp(mean);
  if (n > 1) {
    double ss = 0.0;
    for (int i = 0; i < n; ++i) {
      const double r = ly[i] - m * lx[i] - mean;
      ss += r * r;
    }
    fit.G_ref_se = fit.G_ref * std::sqrt(ss / (n - 1) / n);
  }
  return fit;
}

}  // namespace demcal::exp::analysis
