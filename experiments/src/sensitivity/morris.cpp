// Morris trajectories (random base on the lower grid levels, random factor order, steps
// +Delta from a lower level and -Delta from an upper one) and the mu, mu*, sigma statistics.
#include "demcal/exp/sensitivity/morris.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace demcal::exp::sensitivity {

MorrisDesign morris_design(std::size_t k, int r, int p, std::uint64_t seed) {
  MorrisDesign d;
  std::mt19937_64 rng(seed);
  const double delta = p / (2.0 * (p - 1));
  std::uniform_int_distribution<int> level(0, p - 1);
  for (int t = 0; t < r; ++t) {
    std::vector<double> x(k);
    for (double& v : x) v = level(rng) / static_cast<double>(p - 1);
    std::vector<int> order(k);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    d.points.push_back(x);
    for (int i : order) {
      const double s = x[i] + delta <= 1.0 + 1e-12 ? delta : -delta;
      x[i] += s;
      d.points.push_back(x);
      d.changed.push_back(i);
      d.step.push_back(s);
    }
  }
  return d;
}

std::vector<MorrisEffect> morris_effects(const MorrisDesign& d, std::size_t k,
                                         const std::vector<double>& y) {
  std::vector<std::vector<double>> ee(k);
  const std::size_t r = d.points.size() / (k + 1);
  for (std::size_t t = 0; t < r; ++t)
    for (std::size_t j = 0; j < k; ++j) {
      const double a = y[t * (k + 1) + j], b = y[t * (k + 1) + j + 1];
      if (!std::isfinite(a) || !std::isfinite(b)) continue;
      const std::size_t i = static_cast<std::size_t>(d.changed[t * k + j]);
      ee[i].push_back((b - a) / d.step[t * k + j]);
    }
  std::vector<MorrisEffect> out(k);
  for (std::size_t i = 0; i < k; ++i) {
    MorrisEffect& e = out[i];
    e.n = static_cast<int>(ee[i].size());
    if (e.n == 0) {
      e.mu = e.mu_star = e.sigma = std::nan("");
      continue;
    }
    for (double v : ee[i]) {
      e.mu += v;
      e.mu_star += std::abs(v);
    }
    e.mu /= e.n;
    e.mu_star /= e.n;
    double ss = 0;
    for (double v : ee[i]) ss += (v - e.mu) * (v - e.mu);
    e.sigma = e.n > 1 ? std::sqrt(ss / (e.n - 1)) : std::nan("");
  }
  return out;
}

}  // namespace demcal::exp::sensitivity
