// Morris elementary effects (Morris 1991; mu* of Campolongo et al. 2007) over the study's
// parameters, beyond the paper's one-at-a-time sweeps: r trajectories through a p-level grid
// of the unit cube, each changing one factor at a time by Delta = p / (2 (p - 1)), so each
// trajectory gives one elementary effect per factor at a different base point. Interactions
// and non-linearity show as a large sigma against mu*.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace demcal::exp::sensitivity {

struct MorrisFactor {
  std::string name;
  std::string path;          // scene YAML path
  double low = 0, high = 0;  // SI
  int dim = 0;               // io::Dim of the value (0: dimensionless)
};

struct MorrisSpec {
  std::vector<MorrisFactor> factors;
  int trajectories = 4;
  int levels = 4;
  std::uint64_t seed = 1;         // of the design (not of the DEM)
  std::vector<double> pressures;  // Pa, sigma_3 of the tests of each design point
  double flow_pressure = 0.8e6;   // Pa, the test whose beta and xi are summarised
  double flow_eta = 0.9;          // eta_f at which beta and xi are read
};

// points[t * (k + 1) + j] in [0, 1]^k, j = 0..k along trajectory t; changed[t * k + i] is the
// factor changed between point j = i and j = i + 1 of trajectory t, step[..] its signed Delta.
struct MorrisDesign {
  std::vector<std::vector<double>> points;
  std::vector<int> changed;
  std::vector<double> step;
};
MorrisDesign morris_design(std::size_t factors, int trajectories, int levels, std::uint64_t seed);

struct MorrisEffect {
  double mu = 0, mu_star = 0, sigma = 0;
  int n = 0;  // elementary effects that had both outputs finite
};
// y[point] for one output; effects per factor, in units of the output per unit of the
// factor's range (the design is in the unit cube).
std::vector<MorrisEffect> morris_effects(const MorrisDesign& d, std::size_t factors,
                                         const std::vector<double>& y);

}  // namespace demcal::exp::sensitivity
