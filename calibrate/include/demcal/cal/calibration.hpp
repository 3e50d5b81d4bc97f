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

// The refine stage's outcome: the fit corrected at a larger level (run_refine_stage).
struct RefineResult {
  std::string fidelity;  // empty: no refine stage
  bool ok = false;       // its start point ran there
  Evaluation start;      // the fit, evaluated at the larger level
  Evaluation best;       // the best point there
  std::vector<ParameterEstimate> parameters;  // at best; std. errors from the fit's Jacobian
  int evaluations = 0;
  std::string message;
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
  RefineResult refine;
};

// Runs the strategy of `config.optimizer` on `objective` (which carries the budget).
CalibrationResult run_calibration(Objective& objective, const CalibrationConfig& config);

// The refine stage: the fit `x` (its unit Jacobian `jac` from the fit's level) corrected on
// the residuals at `fidelity`. From x, each iteration takes the Gauss-Newton step of the fit's
// Jacobian on the residuals there (the space-mapping idea: the smaller level's sensitivities,
// the larger level's values), clipped to the bounds, and keeps it if the objective there
// fell; a step that did not (or failed there) is halved once, then the stage stops. At most
// `iterations` steps, so at most 1 + 2 * iterations evaluations; none counts against the
// evaluation budget, but the stage runs none past the wall-time budget. Leaves the objective
// at `fidelity`.
RefineResult run_refine_stage(Objective& objective, const Point& x, const Jacobian& jac,
                              const std::string& fidelity, int iterations);

// Parameter estimates at x from a Jacobian (unit coordinates) of normalised residuals.
std::vector<ParameterEstimate> estimate_uncertainty(const ParameterSpace& space, const Point& x,
                                                    const Jacobian& jacobian, int* rank);

}  // namespace demcal::cal
