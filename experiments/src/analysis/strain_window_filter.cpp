// Moving median then moving mean over a strain window; windows are found by widening a
// contiguous index range, so the cost is O(n w log w) for w samples per window.
#include "demcal/exp/analysis/strain_window_filter.hpp"

#include <algorithm>

namespace demcal::exp::analysis {
namespace {

struct Range {
  std::size_t lo, hi;  // inclusive
};

Range window_of(std::span<const double> strain, std::size_t i, double half,
                std::size_t min_samples) {
  const std::size_t n = strain.size();
  std::size_t lo = i, hi = i;
  while (lo > 0 && strain[i] - strain[lo - 1] <= half) --lo;
  while (hi + 1 < n && strain[hi + 1] - strain[i] <= half) ++hi;
  // Widen symmetrically until the window holds min_samples (or the curve is exhausted).
  while (hi - lo + 1 < min_samples && (lo > 0 || hi + 1 < n)) {
    if (lo > 0) --lo;
    if (hi - lo + 1 < min_samples && hi + 1 < n) ++hi;
  }
  return {lo, hi};
}

}  // namespace

std::vector<double> smooth_in_strain(std::span<const double> strain, std::span<const double> values,
                                     double window, std::size_t min_samples) {
  const std::size_t n = std::min(strain.size(), values.size());
  const double half = 0.5 * std::max(window, 0.0);
  std::vector<Range> ranges(n);
  for (std::size_t i = 0; i < n; ++i) ranges[i] = window_of(strain, i, half, min_samples);

  std::vector<double> median(n), buffer;
  for (std::size_t i = 0; i < n; ++i) {
    buffer.assign(values.begin() + ranges[i].lo, values.begin() + ranges[i].hi + 1);
    const std::size_t m = buffer.size() / 2;
    std::nth_element(buffer.begin(), buffer.begin() + m, buffer.end());
    double mid = buffer[m];
    if (buffer.size() % 2 == 0) {
      mid = 0.5 * (mid + *std::max_element(buffer.begin(), buffer.begin() + m));
    }
    median[i] = mid;
  }
  // Prefix sums make the mean pass O(n).
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + median[i];
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto [lo, hi] = ranges[i];
    out[i] = (prefix[hi + 1] - prefix[lo]) / static_cast<double>(hi - lo + 1);
  }
  return out;
}

}  // namespace demcal::exp::analysis
