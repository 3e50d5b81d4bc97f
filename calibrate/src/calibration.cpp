// The calibration strategy and the uncertainty at the optimum (calibration.hpp).
#include "demcal/cal/calibration.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace demcal::cal {

std::vector<ParameterEstimate> estimate_uncertainty(const ParameterSpace& space, const Point& x,
                                                    const Jacobian& jac, int* rank) {
  const std::size_t n = space.size();
  Eigen::MatrixXd J(jac.rows, n);
  for (std::size_t r = 0; r < jac.rows; ++r)
    for (std::size_t i = 0; i < n; ++i) J(r, i) = jac.J[r * n + i];
  const Eigen::MatrixXd JtJ = J.transpose() * J;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(JtJ);
  const Eigen::VectorXd lambda = eig.eigenvalues();
  const Eigen::MatrixXd V = eig.eigenvectors();
  const double lmax = n ? std::max(lambda.maxCoeff(), 0.0) : 0.0;
  // Directions with almost no curvature: the data do not constrain them.
  const double tol = std::max(1e-10 * lmax, 1e-12);
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(n, n);
  std::vector<bool> in_null(n, false);
  int r = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (lambda(k) > tol) {
      ++r;
      cov += V.col(k) * V.col(k).transpose() / lambda(k);
    } else {
      for (std::size_t i = 0; i < n; ++i)
        if (std::abs(V(i, k)) > 0.3) in_null[i] = true;
    }
  }
  if (rank) *rank = r;
  const std::vector<double> dxdu = space.unit_jacobian(x);
  const std::vector<double> u = space.to_unit(x);
  std::vector<ParameterEstimate> out;
  for (std::size_t i = 0; i < n; ++i) {
    ParameterEstimate e;
    e.name = space[i].name;
    e.path = space[i].path;
    e.value = x[i];
    const double sd_u = std::sqrt(std::max(cov(i, i), 0.0));
    // One standard deviation wider than a quarter of the bounds: not identified by the data.
    e.identifiable = !in_null[i] && sd_u < 0.25;
    e.std_error = in_null[i] ? kNaN : sd_u * dxdu[i];
    e.at_bound = u[i] <= 1e-9 || u[i] >= 1 - 1e-9;
    out.push_back(e);
  }
  return out;
}

RefineResult run_refine_stage(Objective& objective, const Point& x, const Jacobian& jac,
                              const std::string& fidelity, int iterations) {
  RefineResult out;
  out.fidelity = fidelity;
  const ParameterSpace& space = objective.space();
  const std::size_t n = space.size();
  objective.set_fidelity(fidelity);
  auto run = [&](const Point& p) {
    ++out.evaluations;
    return objective.evaluate_batch_uncounted({p}, "refine").front();
  };
  if (objective.seconds_left() <= 0) {
    out.message = "not run: the wall-time budget was spent by the fit";
    return out;
  }
  out.start = run(x);
  if (!out.start.ok) {
    out.message = "the fit failed at " + fidelity + ": " + out.start.failure;
    return out;
  }
  out.ok = true;
  out.best = out.start;
  Eigen::MatrixXd J(jac.rows, n);
  for (std::size_t r = 0; r < jac.rows; ++r)
    for (std::size_t i = 0; i < n; ++i) J(r, i) = jac.J[r * n + i];
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> solver(J);
  int steps = 0;  // steps kept
  out.message = "stopped after " + std::to_string(iterations) + " steps (its limit)";
  for (int it = 0; it < iterations; ++it) {
    Eigen::VectorXd r(out.best.residuals.size());
    for (std::size_t k = 0; k < out.best.residuals.size(); ++k) r(k) = out.best.residuals[k];
    const Eigen::VectorXd du = -solver.solve(r);
    const std::vector<double> u0 = space.to_unit(out.best.x);
    std::string why;  // why the stage stops here; empty: the step was kept
    for (double scale : {1.0, 0.5}) {
      std::vector<double> u(n);
      double moved = 0;
      for (std::size_t i = 0; i < n; ++i) {
        u[i] = std::clamp(u0[i] + scale * du(static_cast<Eigen::Index>(i)), 0.0, 1.0);
        moved = std::max(moved, std::abs(u[i] - u0[i]));
      }
      if (moved < 1e-4) {  // in unit coordinates
        why = "the next step was below 1e-4 of the bounds' width (converged, or held there by "
              "a bound)";
        break;
      }
      if (objective.seconds_left() <= 0) {
        why = "the wall-time budget was spent";
        break;
      }
      const Evaluation e = run(space.from_unit(u));
      if (e.ok && e.objective < out.best.objective) {
        out.best = e;
        why.clear();
        break;
      }
      why = e.ok ? "the next step, and its half, did not lower the objective there"
                 : "the next step failed there: " + e.failure;
    }
    if (!why.empty()) {
      out.message = "stopped after " + std::to_string(steps) + " steps: " + why;
      break;
    }
    ++steps;
  }
  int rank = 0;
  out.parameters = estimate_uncertainty(space, out.best.x, jac, &rank);
  return out;
}

CalibrationResult run_calibration(Objective& objective, const CalibrationConfig& config) {
  CalibrationResult result;
  const OptimizerOptions& opt = config.optimizer;
  const long seed = config.seeds.front();
  // The start as the stages first ask for it, through the unit cube: the round trip can change
  // the last bits of a log-scaled parameter, and the objective is chaotic in them, so the
  // config's own bits would be one more evaluation (two at the start of every fit until
  // session 26). With no stage the config's own point is the one evaluated.
  const ParameterSpace& space = objective.space();
  const Point x0 = space.start();
  std::vector<double> u = space.to_unit(x0);  // where the next stage starts, unit coordinates
  const bool no_stage = opt.global_stage == "none" && opt.method == "none";
  objective.evaluate(no_stage ? x0 : space.from_unit(u), "start");

  if (opt.global_stage != "none" && !objective.budget_exhausted()) {
    result.stages.push_back(
        run_nlopt_stage(objective, u, opt.global_stage, opt.global_evaluations, opt, seed));
    // The next stage starts at the best point seen, at unit coordinates that map back to its
    // own bits: its first evaluation is then that point's, from the cache (until session 27,
    // for the 16-19 % of points to_unit does not round-trip, a new evaluation a few ulps away).
    if (objective.best()) u = space.to_unit_exact(objective.best()->x);
  }
  if (!objective.budget_exhausted() && opt.method != "none") {
    if (opt.method == "ceres") {
      result.stages.push_back(run_ceres_stage(objective, u, opt));
    } else {
      const long left = config.max_evaluations - objective.points_asked();
      result.stages.push_back(run_nlopt_stage(objective, u, opt.method, left, opt, seed));
    }
  }
  if (!objective.best()) return result;
  result.ok = true;
  result.best = *objective.best();

  const Jacobian jac = unit_jacobian(objective, result.best.x, opt.fd_step, "uncertainty", false);
  result.parameters =
      estimate_uncertainty(objective.space(), result.best.x, jac, &result.jacobian_rank);
  for (const auto& p : result.parameters)
    if (!p.identifiable) result.non_identifiable.push_back(p.name);
  // The uncertainty points may have found a better one: keep the best seen, whatever found it.
  if (objective.best()->objective < result.best.objective) result.best = *objective.best();
  result.chi2 = result.best.objective;
  result.dof = static_cast<long>(jac.rows) - static_cast<long>(objective.space().size());

  result.spread.seeds.push_back(seed);
  result.spread.phi.push_back(result.best.macro.phi);
  result.spread.c.push_back(result.best.macro.c);
  // The other seeds as one batch, so that their runs share the executor's ranks and threads.
  const std::vector<long> others(config.seeds.begin() + 1, config.seeds.end());
  const auto spread = objective.evaluate_at_seeds(result.best.x, others, "seed_spread");
  for (std::size_t k = 0; k < others.size(); ++k) {
    const Evaluation& e = spread[k];
    result.spread.seeds.push_back(others[k]);
    result.spread.phi.push_back(e.ok ? e.macro.phi : kNaN);
    result.spread.c.push_back(e.ok ? e.macro.c : kNaN);
  }
  const auto sd = [](const std::vector<double>& v) {
    double m = 0, s = 0;
    int n = 0;
    for (double a : v)
      if (std::isfinite(a)) m += a, ++n;
    if (n < 2) return kNaN;
    m /= n;
    for (double a : v)
      if (std::isfinite(a)) s += (a - m) * (a - m);
    return std::sqrt(s / (n - 1));
  };
  result.spread.phi_sd = sd(result.spread.phi);
  result.spread.c_sd = sd(result.spread.c);
  if (!config.refine_fidelity.empty())
    result.refine = run_refine_stage(objective, result.best.x, jac, config.refine_fidelity,
                                     config.refine_iterations);
  result.wall_seconds = objective.elapsed_seconds();
  return result;
}

}  // namespace demcal::cal
