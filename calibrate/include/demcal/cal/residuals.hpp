// Weighted residuals of a macro result against a target: (simulated - target) / uncertainty,
// times the weight of that kind of value. The residual vector's layout is fixed by the target
// alone, so every evaluation (failed ones too) has the same length.
#pragma once

#include <string>
#include <vector>

#include "demcal/cal/macro_model.hpp"
#include "demcal/cal/target.hpp"

namespace demcal::cal {

// Weights per kind of target value; 0 leaves that kind out of the residual vector.
struct ResidualWeights {
  double q_f = 1;
  double eps_1_f = 1;
  double eps_v_end = 1;
  double G = 1;
  double curve = 1;
  double phi = 0;  // the envelope itself; q_f already carries it by default
  double c = 0;
};

// The residual layout: one name per residual ("q_f@0.8MPa", "curve_q@0.8MPa[12]", "phi").
std::vector<std::string> residual_names(const Target& target, const ResidualWeights& weights);

// The test requests an evaluation of `target` needs (cycles only where G is weighted, stop
// after the peak where only q_f/eps_1_f are, series where a curve is).
std::vector<TestRequest> test_requests(const Target& target, const ResidualWeights& weights);

// Residuals in the layout of residual_names. A failed result, or a value the simulation could
// not produce (NaN), gets `penalty` (large and finite) at every residual it affects.
std::vector<double> compute_residuals(const Target& target, const ResidualWeights& weights,
                                      const MacroResult& result, double penalty);

// Linear interpolation of (x, y) at xi; NaN outside [x.front(), x.back()].
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xi);

}  // namespace demcal::cal
