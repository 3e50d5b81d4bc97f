// The Ceres stage: a CostFunction whose every evaluation is one batch of the objective (central
// point plus perturbed points), bounds on the unit cube, and a callback that ends the solve past
// the budget or at the objective's noise floor.
#include <ceres/ceres.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "demcal/cal/optimizer_stage.hpp"

namespace demcal::cal {
namespace {

class BatchedCostFunction final : public ceres::CostFunction {
 public:
  // trial_ok: set to whether the last point evaluated alone (a trial step) succeeded.
  BatchedCostFunction(Objective& objective, double step, bool* trial_ok)
      : objective_(objective), step_(step), trial_ok_(trial_ok) {
    set_num_residuals(static_cast<int>(objective.residual_count()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(objective.space().size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    // Past the budget every new step is refused; the callback then ends the solve.
    if (objective_.budget_exhausted()) return false;
    const std::size_t n = objective_.space().size();
    const std::vector<double> u(parameters[0], parameters[0] + n);
    const Point x = objective_.space().from_unit(u);
    if (jacobians && jacobians[0]) {
      const Jacobian jac = unit_jacobian(objective_, x, step_, "ceres", true);
      std::copy(jac.residuals.begin(), jac.residuals.end(), residuals);
      std::copy(jac.J.begin(), jac.J.end(), jacobians[0]);
    } else {
      const Evaluation e = objective_.evaluate(x, "ceres");
      *trial_ok_ = e.ok;
      std::copy(e.residuals.begin(), e.residuals.end(), residuals);
    }
    return true;
  }

 private:
  Objective& objective_;
  double step_;
  bool* trial_ok_;
};

// Ends the solve past the budget, and at the objective's noise floor (noise_floor_reached).
class StopCallback final : public ceres::IterationCallback {
 public:
  StopCallback(const Objective& objective, double predicted_tolerance, const bool* trial_ok)
      : objective_(objective), tolerance_(predicted_tolerance), trial_ok_(trial_ok) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& it) override {
    if (objective_.budget_exhausted()) return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    if (it.step_is_successful) {
      cost_ = it.cost;  // the cost at Ceres' current point (the start at iteration 0)
      rejected_ = 0;
      return ceres::SOLVER_CONTINUE;
    }
    // An invalid step is one the model promised no decrease for (Ceres then reports a
    // relative decrease of 0): there is no promise to compare.
    const RejectedStep step{.cost = cost_,
                            .cost_change = it.cost_change,
                            .relative_decrease = it.relative_decrease,
                            .trial_ok = *trial_ok_,
                            .first_since_accepted = rejected_++ == 0};
    if (!it.step_is_valid) return ceres::SOLVER_CONTINUE;
    reason_ = noise_floor_reached(step, tolerance_);
    return reason_.empty() ? ceres::SOLVER_CONTINUE : ceres::SOLVER_TERMINATE_SUCCESSFULLY;
  }
  const std::string& reason() const { return reason_; }

 private:
  const Objective& objective_;
  double tolerance_;
  const bool* trial_ok_;
  double cost_ = 0;
  int rejected_ = 0;  // rejected steps since the last accepted one
  std::string reason_;
};

}  // namespace

std::string noise_floor_reached(const RejectedStep& step, double tolerance) {
  // Ceres' relative_decrease is the actual decrease over the model's, so the model's promise
  // is their quotient.
  constexpr double kNoiseRatio = 10;
  const double cost = step.cost, change = step.cost_change;
  if (!(tolerance > 0 && cost > 0 && step.relative_decrease != 0 && step.trial_ok &&
        step.first_since_accepted))
    return "";
  const double promised = change / step.relative_decrease;
  if (!(promised >= 0 && promised < tolerance * cost && change < 0 &&
        -change > kNoiseRatio * promised))
    return "";
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "stopped at the noise floor: a step the model promised %.3g %% of the objective "
                "changed it by %+.3g %%",
                100 * promised / cost, -100 * change / cost);
  return buf;
}

StageResult run_ceres_stage(Objective& objective, const std::vector<double>& unit_start,
                            const OptimizerOptions& options) {
  const long asked_before = objective.points_asked();
  const std::size_t n = objective.space().size();
  if (unit_start.size() != n)
    throw std::invalid_argument("run_ceres_stage: the start has " +
                                std::to_string(unit_start.size()) + " unit coordinates, the "
                                "space " + std::to_string(n) + " parameters");
  std::vector<double> u = unit_start;
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  bool trial_ok = true;
  problem.AddResidualBlock(new BatchedCostFunction(objective, options.fd_step, &trial_ok), nullptr,
                           u.data());
  for (std::size_t i = 0; i < n; ++i) {
    problem.SetParameterLowerBound(u.data(), static_cast<int>(i), 0.0);
    problem.SetParameterUpperBound(u.data(), static_cast<int>(i), 1.0);
  }
  ceres::Solver::Options solver;
  solver.minimizer_type = ceres::TRUST_REGION;
  solver.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = static_cast<int>(options.max_iterations);
  solver.function_tolerance = options.function_tolerance;
  solver.parameter_tolerance = options.parameter_tolerance;
  solver.gradient_tolerance = 1e-12;
  // No projected line search. On a bounded problem Ceres' trust region runs one before every
  // candidate, and it asks for the gradient at each trial step: a whole Jacobian batch (1 + 2n
  // DEM evaluations) where the trust-region test needs one. LM's own step, projected onto the
  // unit cube, is what is tried instead.
  solver.max_num_line_search_step_size_iterations = 0;
  solver.logging_type = ceres::SILENT;
  solver.minimizer_progress_to_stdout = false;
  solver.num_threads = 1;  // the objective parallelises its batches itself
  StopCallback callback(objective, options.predicted_tolerance, &trial_ok);
  solver.callbacks.push_back(&callback);
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);

  StageResult r;
  r.method = "ceres";
  r.x = objective.space().from_unit(u);
  r.objective = 2 * summary.final_cost;  // Ceres' cost is half the sum of squares
  r.points = objective.points_asked() - asked_before;
  r.message = summary.BriefReport() + "; " +
              (callback.reason().empty() ? summary.message : callback.reason());
  return r;
}

}  // namespace demcal::cal
