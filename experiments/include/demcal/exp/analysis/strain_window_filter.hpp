// The robust smoother for noisy DEM curves: a moving median followed by a moving mean, both
// over a window measured in strain (not in samples), so the result does not depend on how
// often the protocol records. Used by failure detection and plastic flow.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace demcal::exp::analysis {

// For each sample i the window holds the contiguous samples j with
// |strain[j] - strain[i]| <= window / 2, widened symmetrically (as far as the ends allow) to at
// least min_samples samples; near the ends of the curve it is truncated, not mirrored. The
// median pass removes isolated spikes (a single sample of any size is ignored when the window
// holds 3 or more samples); the mean pass then averages the remaining noise. strain must be
// non-decreasing for the window to mean what it says. values and strain must have equal size.
std::vector<double> smooth_in_strain(std::span<const double> strain, std::span<const double> values,
                                     double window, std::size_t min_samples = 5);

}  // namespace demcal::exp::analysis
