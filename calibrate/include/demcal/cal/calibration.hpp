// A whole calibration: the optimizer strategy of a config (optional global stage, then the
// local method from the best point), the best point seen, its uncertainty from the Jacobian
// (J^T J in unit coordinates, mapped to physical units), the parameters the data cannot
// identify, and the seed-to-seed spread of the fitted macro values.
#pragma once

#include <vector>

#include "demcal/cal/calibration_config.hpp"
#include "demcal/cal/objective.hpp"
#include "demcal/cal/optimizer_stage.hpp"

namespace demcal::cal {

struct ParameterEstimate {
  std::string name, path;
  double value = 0;         // SI
  double std_error = kNaN;  // SI, from the covariance (NaN when not identifiable)
  bool identifiable = false;
  bool at_bound = false;
};

struct SeedSpread {
  std::vector<long> seeds;
  std::vector<double> phi, c;  // rad, Pa, per seed (the fitted point re-run)
  double phi_sd = kNaN, c_sd = kNaN;
};

struct CalibrationResult {
  bool ok = false;  // at least one evaluation succeeded
  Evaluation best;
  std::vector<StageResult> stages;
  std::vector<ParameterEstimate> parameters;
  std::vector<std::string> non_identifiable;
  double chi2 = kNaN;  // sum of squared residuals at the best point
  long dof = 0;        // residuals - parameters
  int jacobian_rank = 0;
  SeedSpread spread;
  double wall_seconds = 0;
  // Set by the caller (best_point_fidelity_warning): the fit lies outside the range its
  // fidelity level was checked over; written into summary.yaml and report.md.
  std::string fidelity_warning;
};

// Runs the strategy of `config.optimizer` on `objective` (which carries the budget).
CalibrationResult run_calibration(Objective& objective, const CalibrationConfig& config);

// Parameter estimates at x from a Jacobian (unit coordinates) of normalised residuals.
std::vector<ParameterEstimate> estimate_uncertainty(const ParameterSpace& space, const Point& x,
                                                    const Jacobian& jacobian, int* rank);

}  // namespace demcal::cal
