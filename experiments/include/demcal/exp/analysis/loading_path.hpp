// The monotonic loading path of a triaxial series: the samples outside its unload-reload
// loops, in order. Failure, smoothing and plastic flow are all computed along this path;
// the loops themselves belong to elastic_moduli.hpp.
#pragma once

#include <cstddef>
#include <vector>

#include "demcal/exp/triaxial_series.hpp"

namespace demcal::exp::analysis {

// Indices of the samples outside every loop, i.e. not in [unload_begin, reload_end) of any
// LoopIndices, ascending. Loop indices past the end of the series are clipped.
std::vector<std::size_t> monotonic_indices(const TriaxialSeries& series);

// values[indices[i]] for each i: a series restricted to a path.
std::vector<double> gather(const std::vector<double>& values,
                           const std::vector<std::size_t>& indices);

}  // namespace demcal::exp::analysis
