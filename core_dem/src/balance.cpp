#include "demcal/dem/balance.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace demcal::dem::detail {

bool balance_cuts(std::vector<double>& frac, const std::vector<double>& time) {
  const std::size_t T = time.size();
  if (T == 0 || frac.size() != T + 1) return false;
  double total = 0.0, worst = 0.0;
  for (std::size_t t = 0; t < T; ++t) {
    if (!(time[t] > 0.0) || !std::isfinite(time[t]) || !(frac[t + 1] > frac[t])) return false;
    total += time[t];
    worst = std::max(worst, time[t]);
  }
  if (worst * static_cast<double>(T) < 1.03 * total) return false;
  std::vector<double> next(frac);
  std::size_t r = 0;
  double before = 0.0;  // time of the ranges before r
  for (std::size_t t = 1; t < T; ++t) {
    const double target = total * static_cast<double>(t) / static_cast<double>(T);
    while (r + 1 < T && before + time[r] < target) before += time[r++];
    const double at = frac[r] + (frac[r + 1] - frac[r]) * (target - before) / time[r];
    next[t] = 0.5 * (frac[t] + at);
  }
  frac = next;
  return true;
}

}  // namespace demcal::dem::detail
