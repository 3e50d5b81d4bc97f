// Batched central-difference Jacobians in unit-cube coordinates (optimizer_stage.hpp).
#include <algorithm>

#include "demcal/cal/optimizer_stage.hpp"

namespace demcal::cal {

Jacobian unit_jacobian(Objective& objective, const Point& x, double step, const std::string& stage,
                       bool count) {
  const ParameterSpace& space = objective.space();
  const std::vector<double> u = space.to_unit(x);
  const std::size_t n = u.size();
  // The centre is x itself, not from_unit(to_unit(x)): that round trip can change the last
  // bits (a log-scaled parameter), and then the point an optimizer has just evaluated would
  // be run again as a new one (on the twin: batches of 1 + 2n after a trial point, checked).
  std::vector<Point> points{space.clip(x)};
  std::vector<double> width(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> up = u, down = u;
    up[i] = std::min(1.0, u[i] + step);
    down[i] = std::max(0.0, u[i] - step);
    width[i] = up[i] - down[i];
    points.push_back(space.from_unit(up));
    points.push_back(space.from_unit(down));
  }
  const auto evals = count ? objective.evaluate_batch(points, stage)
                           : objective.evaluate_batch_uncounted(points, stage);
  Jacobian jac;
  jac.residuals = evals[0].residuals;
  jac.rows = jac.residuals.size();
  jac.cols = n;
  jac.J.assign(jac.rows * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& up = evals[1 + 2 * i].residuals;
    const auto& down = evals[2 + 2 * i].residuals;
    for (std::size_t r = 0; r < jac.rows; ++r)
      jac.J[r * n + i] = width[i] > 0 ? (up[r] - down[r]) / width[i] : 0.0;
  }
  return jac;
}

}  // namespace demcal::cal
