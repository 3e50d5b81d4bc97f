// Peak detection on the smoothed monotonic path (rule in failure_point.hpp).
#include "demcal/exp/analysis/failure_point.hpp"

#include <cmath>
#include <vector>

#include "demcal/exp/analysis/loading_path.hpp"
#include "demcal/exp/analysis/strain_window_filter.hpp"
#include "demcal/exp/analysis/stress_strain.hpp"

namespace demcal::exp::analysis {
namespace {

struct SmoothedPath {
  std::vector<std::size_t> index;
  std::vector<double> eps_1, q, sigma_3;
  std::size_t argmax = 0;  // position in the path
};

SmoothedPath smoothed_path(const TriaxialSeries& series, const FailureOptions& options) {
  SmoothedPath path;
  path.index = monotonic_indices(series);
  if (path.index.empty()) return path;
  path.eps_1 = gather(series.eps_1, path.index);
  path.q = smooth_in_strain(path.eps_1, gather(deviator_stress(series), path.index), options.window,
                            options.min_window_samples);
  path.sigma_3 = smooth_in_strain(path.eps_1, gather(series.sigma_3, path.index), options.window,
                                  options.min_window_samples);
  for (std::size_t i = 1; i < path.q.size(); ++i) {
    if (path.q[i] > path.q[path.argmax]) path.argmax = i;
  }
  return path;
}

}  // namespace

FailurePoint find_failure(const TriaxialSeries& series, const FailureOptions& options) {
  FailurePoint f;
  const SmoothedPath path = smoothed_path(series, options);
  if (path.index.empty()) return f;
  const std::size_t last = path.q.size() - 1;
  const double q_max = path.q[path.argmax];
  const double threshold = q_max - options.drop_margin * std::abs(q_max);
  for (std::size_t i = path.argmax + 1; i <= last && !f.peak_found; ++i) {
    f.peak_found = path.q[i] <= threshold;
  }
  const std::size_t at = f.peak_found ? path.argmax : last;
  f.index = path.index[at];
  f.q_f = path.q[at];
  f.sigma_3_f = path.sigma_3[at];
  f.sigma_1_f = f.sigma_3_f + f.q_f;
  f.p_f = f.sigma_3_f + f.q_f / 3.0;
  f.eps_1_f = series.eps_1[f.index];
  f.q_residual = path.q[last];
  const std::vector<double> eps_v = smooth_in_strain(path.eps_1, gather(series.eps_v, path.index),
                                                     options.window, options.min_window_samples);
  f.eps_v_final = eps_v[last];
  return f;
}

bool peak_passed(const TriaxialSeries& series, double margin_fraction, double strain_margin,
                 const FailureOptions& options) {
  const SmoothedPath path = smoothed_path(series, options);
  if (path.index.empty()) return false;
  const std::size_t last = path.q.size() - 1;
  const double q_max = path.q[path.argmax];
  const bool fallen = path.q[last] <= q_max - margin_fraction * std::abs(q_max);
  const bool strained = path.eps_1[last] - path.eps_1[path.argmax] >= strain_margin;
  return path.argmax < last && fallen && strained;
}

}  // namespace demcal::exp::analysis
