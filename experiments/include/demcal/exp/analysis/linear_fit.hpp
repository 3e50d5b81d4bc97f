// Ordinary least-squares straight line y = slope x + intercept with the usual standard errors.
// The one regression every macro fit here reduces to (envelopes, loop moduli, G(p)); it knows
// nothing of soil mechanics.
#pragma once

#include <span>

namespace demcal::exp::analysis {

// Result of fit_line. Standard errors use the residual variance s^2 = SSR / (n - 2): with two
// points they are NaN (no degrees of freedom left), with fewer points or all x equal every
// field is NaN. r2 = 1 - SSR / SST (1 when the line passes through every point).
struct LinearFit {
  double slope;
  double intercept;
  double slope_se;
  double intercept_se;
  double cov_slope_intercept;  // covariance of the two estimates, for the delta method
  double r2;
  int n;
};

// Fits y on x over the pairs where both are finite. x and y must have the same size.
LinearFit fit_line(std::span<const double> x, std::span<const double> y);

}  // namespace demcal::exp::analysis
