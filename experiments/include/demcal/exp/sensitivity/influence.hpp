// The influence level of a sweep on beta and on xi (the paper's Table 4), by a stated rule:
// on the eta_f grid points in [eta_lo, eta_hi] where every run of the sweep has a value, the
// seed-mean curves of the K sweep values spread by S = mean over eta of (max - min); the
// seed-to-seed scatter sigma is pooled over values and grid points. Noise alone would give a
// spread of about d_K sigma / sqrt(n_seeds) (d_K: expected range of K standard normals), so
// R = S / (d_K sigma / sqrt(n_seeds)) is ~1 for a parameter without effect. Level: High if
// R >= rule.high, Medium if R >= rule.medium, else Low.
// A second, local form normalises at each grid point before averaging: R_local = mean over eta
// of (max - min)(eta) / (d_K sigma(eta) / sqrt(n_seeds)), sigma(eta) pooled over the values at
// that point, so a consistent effect where the curves are quiet (small eta_f) is not drowned
// by the scatter near failure. Same thresholds. Reported beside R as a check of the rule.
#pragma once

#include <string>
#include <vector>

#include "demcal/exp/sensitivity/study.hpp"

namespace demcal::exp::sensitivity {

struct Curves {  // of one sweep and one quantity, on the common grid
  std::vector<double> eta;
  std::vector<std::vector<double>> mean, sd;  // [value][grid]
  std::vector<int> n;                         // seeds with data per value
};

struct Influence {
  std::string level;  // High, Medium, Low, or "n/a" (no common grid point or < 2 seeds)
  double spread = 0, sigma = 0, ratio = 0;
  std::string level_local = "n/a";
  double ratio_local = 0;
  std::size_t grid_points = 0;
};

// records[v][s]: the run of value v with seed s (missing or failed runs are skipped).
// quantity: 0 = beta (deg), 1 = xi.
Curves sweep_curves(const std::vector<std::vector<const RunRecord*>>& records, int quantity);
Influence influence(const std::vector<std::vector<const RunRecord*>>& records, int quantity,
                    const InfluenceRule& rule);

// Expected range of k independent standard normal samples (k = 2..10).
double expected_normal_range(std::size_t k);

}  // namespace demcal::exp::sensitivity
