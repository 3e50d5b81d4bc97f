// Splits a series into its monotonic loading path by masking the unload-reload loops.
#include "demcal/exp/analysis/loading_path.hpp"

#include <algorithm>

namespace demcal::exp::analysis {

std::vector<std::size_t> monotonic_indices(const TriaxialSeries& series) {
  const std::size_t n = series.size();
  std::vector<bool> in_loop(n, false);
  for (const LoopIndices& loop : series.loops) {
    const std::size_t end = std::min(loop.reload_end, n);
    for (std::size_t i = loop.unload_begin; i < end; ++i) in_loop[i] = true;
  }
  std::vector<std::size_t> path;
  path.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!in_loop[i]) path.push_back(i);
  }
  return path;
}

std::vector<double> gather(const std::vector<double>& values,
                           const std::vector<std::size_t>& indices) {
  std::vector<double> out;
  out.reserve(indices.size());
  for (std::size_t i : indices) out.push_back(values[i]);
  return out;
}

}  // namespace demcal::exp::analysis
