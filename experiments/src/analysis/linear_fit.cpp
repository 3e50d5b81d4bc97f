// Ordinary least squares for a straight line, two-pass (centred sums) for accuracy when x is
// far from zero, as stresses in pascals are.
#include "demcal/exp/analysis/linear_fit.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace demcal::exp::analysis {

LinearFit fit_line(std::span<const double> x, std::span<const double> y) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  LinearFit fit{nan, nan, nan, nan, nan, nan, 0};
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (std::isfinite(x[i]) && std::isfinite(y[i])) {
      xs.push_back(x[i]);
      ys.push_back(y[i]);
    }
  }
  const int n = static_cast<int>(xs.size());
  fit.n = n;
  if (n < 2) return fit;
  double x_mean = 0.0, y_mean = 0.0;
  for (int i = 0; i < n; ++i) {
    x_mean += xs[i];
    y_mean += ys[i];
  }
  x_mean /= n;
  y_mean /= n;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (int i = 0; i < n; ++i) {
    const double dx = xs[i] - x_mean, dy = ys[i] - y_mean;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
  }
  if (!(sxx > 0.0)) return fit;
  fit.slope = sxy / sxx;
  fit.intercept = y_mean - fit.slope * x_mean;
  double ssr = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = ys[i] - (fit.slope * xs[i] + fit.intercept);
    ssr += r * r;
  }
  fit.r2 = syy > 0.0 ? 1.0 - ssr / syy : 1.0;
  if (n > 2) {
    const double s2 = ssr / (n - 2);
    fit.slope_se = std::sqrt(s2 / sxx);
    fit.intercept_se = std::sqrt(s2 * (1.0 / n + x_mean * x_mean / sxx));
    fit.cov_slope_intercept = -x_mean * s2 / sxx;
  }
  return fit;
}

}  // namespace demcal::exp::analysis
