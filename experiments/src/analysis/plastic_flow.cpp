// Elastic-plastic split, flow angle and plastic trajectory along the pre-peak path (the
// rules are in plastic_flow.hpp).
#include "demcal/exp/analysis/plastic_flow.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "demcal/exp/analysis/angles.hpp"
#include "demcal/exp/analysis/loading_path.hpp"
#include "demcal/exp/analysis/strain_window_filter.hpp"
#include "demcal/exp/analysis/stress_strain.hpp"

namespace demcal::exp::analysis {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Norm of the axisymmetric strain increment with shear part ds and volumetric part dv.
double tensor_norm(double ds, double dv) {
  const double d1 = dv / 3.0 + ds;
  const double dr = dv / 3.0 - ds / 2.0;
  return std::sqrt(d1 * d1 + 2.0 * dr * dr);
}

}  // namespace

PlasticFlow plastic_flow(const TriaxialSeries& series, const FailurePoint& failure, double G,
                         double K, const PlasticFlowOptions& o) {
  PlasticFlow flow;
  for (int i = 0;; ++i) {
    const double eta = o.eta_first + i * o.eta_step;
    if (eta > o.eta_last + 1e-12 || o.eta_step <= 0.0) break;
    flow.eta_f_grid.push_back(eta);
  }
  const std::size_t n_grid = flow.eta_f_grid.size();
  flow.beta_deg.assign(n_grid, nan);
  flow.xi.assign(n_grid, nan);

  std::vector<std::size_t> path = monotonic_indices(series);
  if (!(G > 0.0 && K > 0.0 && std::isfinite(G) && std::isfinite(K) && failure.q_f > 0.0)) {
    return flow;
  }
  const std::vector<double> e1 = gather(series.eps_1, path);
  auto smooth = [&](const std::vector<double>& v) {
    return smooth_in_strain(e1, gather(v, path), o.smoothing_window, o.min_window_samples);
  };
  std::vector<double> q = smooth(deviator_stress(series));
  std::vector<double> p = smooth(mean_stress(series));
  std::vector<double> es = smooth(deviatoric_strain(series));
  std::vector<double> ev = smooth(series.eps_v);
  // Cut at the failure sample.
  const auto cut = std::upper_bound(path.begin(), path.end(), failure.index) - path.begin();
  const std::size_t n = static_cast<std::size_t>(cut);
  if (n < 2) return flow;

  std::vector<double> es_p(n), ev_p(n), eta(n);
  for (std::size_t i = 0; i < n; ++i) {
    es_p[i] = es[i] - (q[i] - q[0]) / (3.0 * G);
    ev_p[i] = ev[i] - (p[i] - p[0]) / K;
    eta[i] = q[i] / failure.q_f;
  }

  // Accumulated plastic path length at every sample, through nodes increment_window apart.
  std::vector<double> xi(n, 0.0);
  std::size_t node = 0;
  double xi_node = 0.0;
  for (std::size_t i = 1; i < n; ++i) {
    const double along = tensor_norm(es_p[i] - es_p[node], ev_p[i] - ev_p[node]);
    xi[i] = xi_node + along;
    if (e1[i] - e1[node] >= o.increment_window) {
      node = i;
      xi_node = xi[i];
    }
  }

  const double half = 0.5 * o.increment_window;
  for (std::size_t g = 0; g < n_grid; ++g) {
    const double target = flow.eta_f_grid[g];
    std::size_t c = 0;
    while (c < n && eta[c] < target - 1e-12) ++c;
    if (c == n) continue;
    if (c == 0) {
      flow.xi[g] = xi[0];
    } else {
      const double f = std::clamp((target - eta[c - 1]) / (eta[c] - eta[c - 1]), 0.0, 1.0);
      flow.xi[g] = xi[c - 1] + f * (xi[c] - xi[c - 1]);
    }
    std::size_t lo = c, hi = c;
    while (lo > 0 && e1[c] - e1[lo - 1] <= half) --lo;
    while (hi + 1 < n && e1[hi + 1] - e1[c] <= half) ++hi;
    if (lo == hi) continue;
    const double ds = es_p[hi] - es_p[lo], dv = ev_p[hi] - ev_p[lo];
    const double total = tensor_norm(es[hi] - es[lo], ev[hi] - ev[lo]);
    if (!(total > 0.0) || tensor_norm(ds, dv) < o.min_plastic_fraction * total) continue;
    flow.beta_deg[g] = deg_from_rad(std::atan2(ds, dv));
  }
  return flow;
}

}  // namespace demcal::exp::analysis
