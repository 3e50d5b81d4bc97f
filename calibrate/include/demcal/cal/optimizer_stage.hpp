// The optimizer drivers: one stage of a calibration run by Ceres (Levenberg-Marquardt on the
// residual vector) or NLopt (derivative-free on the sum of squares), in unit-cube coordinates,
// starting from a point and stopping at its own tolerances or the objective's budget.
#pragma once

#include <string>

#include "demcal/cal/calibration_config.hpp"
#include "demcal/cal/objective.hpp"

namespace demcal::cal {

struct StageResult {
  std::string method;
  Point x;               // where the optimizer ended (physical); the best seen is objective.best()
  double objective = 0;  // its sum of squares
  long points = 0;       // points asked for during the stage
  std::string message;   // the optimizer's own termination message
};

// Ceres trust-region Levenberg-Marquardt, bounds [0, 1] per unit coordinate, Jacobian by central
// differences of step options.fd_step (one-sided at a bound) evaluated as one batch with the
// central point. The start is in unit coordinates (ParameterSpace::to_unit or to_unit_exact):
// the stage's path depends on those bits, not only on the physical point they map to.
StageResult run_ceres_stage(Objective& objective, const std::vector<double>& unit_start,
                            const OptimizerOptions& options);

// The Ceres stage's noise-floor stop, for a rejected step: the reason to stop, or "" to go on.
// It stops when the local model had promised less than `tolerance` of the cost and the cost
// rose by more than 10 times that promise: the noise, not the model's error, moved it. The
// DEM objective is chaotic in the parameters (calibrate/README.md): near the optimum every
// trial step is then rejected, and Ceres shrinks its trust region through several more of
// them before its iteration cap or its tolerances end it (the main job before session 26:
// five, each a triaxial set). The ratio keeps a step that merely missed its promise going:
// without it the fast_G calibration stopped at objective 27.8 on a step promised 0.8 % that
// raised it 1.4 %, where its path goes on to 20.7. Only the first rejection after an accepted
// step counts (later ones are promised less because Ceres shrank its trust region, not
// because the fit is near the minimum), and not a trial point that failed (its penalty is a
// rise, but not noise).
struct RejectedStep {
  double cost = 0;               // at Ceres' current (last accepted) point
  double cost_change = 0;        // Ceres' IterationSummary: old cost - trial cost
  double relative_decrease = 0;  // Ceres' IterationSummary: actual / model decrease
  bool trial_ok = true;          // the trial point's evaluation succeeded
  bool first_since_accepted = true;
};
std::string noise_floor_reached(const RejectedStep& step, double tolerance);  // tolerance 0: never

// NLopt, method bobyqa | sbplx | crs2 | direct_l, at most max_points points, from a start in
// unit coordinates (as run_ceres_stage).
StageResult run_nlopt_stage(Objective& objective, const std::vector<double>& unit_start,
                            const std::string& method, long max_points,
                            const OptimizerOptions& options, long seed);

// The central-difference Jacobian of the residuals with respect to the unit coordinates at x,
// row-major (residuals x parameters), computed as one batch (counted against the budget only
// if `count`). Also returns the residuals at x.
struct Jacobian {
  std::vector<double> residuals;
  std::vector<double> J;  // residual_count x size, row-major
  std::size_t rows = 0, cols = 0;
};
Jacobian unit_jacobian(Objective& objective, const Point& x, double step, const std::string& stage,
                       bool count);

}  // namespace demcal::cal
