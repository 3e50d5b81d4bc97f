// Drucker-Prager and Mohr-Coulomb envelope fits and the conversions between them.
#include "demcal/exp/analysis/envelope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "demcal/exp/analysis/linear_fit.hpp"
#include "demcal/exp/analysis/stress_strain.hpp"

namespace demcal::exp::analysis {

DruckerPrager dp_from_mc(double phi, double c) {
  const double s = std::sin(phi);
  const double d = sqrt_3 * (3.0 - s);
  return {2.0 * s / d, 6.0 * c * std::cos(phi) / d};
}

MohrCoulomb mc_from_dp(double alpha, double k) {
  const double s = 3.0 * sqrt_3 * alpha / (2.0 + sqrt_3 * alpha);
  const double phi = std::asin(s);
  return {phi, sqrt_3 * k * (3.0 - s) / (6.0 * std::cos(phi))};
}

Envelope fit_envelope(const std::vector<double>& sigma_3_f, const std::vector<double>& sigma_1_f) {
  const std::size_t n = std::min(sigma_3_f.size(), sigma_1_f.size());
  std::vector<double> i1(n), sj2(n);
  for (std::size_t i = 0; i < n; ++i) {
    i1[i] = first_invariant(sigma_1_f[i], sigma_3_f[i]);
    sj2[i] = sqrt_j2(sigma_1_f[i], sigma_3_f[i]);
  }
  const LinearFit dp = fit_line(i1, sj2);
  const LinearFit mc = fit_line(std::span(sigma_3_f.data(), n), std::span(sigma_1_f.data(), n));

  Envelope e;
  e.alpha = dp.slope;
  e.k = dp.intercept;
  e.alpha_se = dp.slope_se;
  e.k_se = dp.intercept_se;
  const MohrCoulomb from_dp = mc_from_dp(dp.slope, dp.intercept);
  e.phi_dp = from_dp.phi;
  e.c_dp = from_dp.c;

  const double kp = mc.slope, b = mc.intercept;
  const double root = std::sqrt(kp);
  e.phi_mc = std::asin((kp - 1.0) / (kp + 1.0));
  e.c_mc = b / (2.0 * root);
  const double dphi_dkp = 1.0 / ((kp + 1.0) * root);
  const double dc_db = 1.0 / (2.0 * root);
  const double dc_dkp = -b / (4.0 * kp * root);
  e.phi_mc_se = std::abs(dphi_dkp) * mc.slope_se;
  const double var_c = dc_db * dc_db * mc.intercept_se * mc.intercept_se +
                       dc_dkp * dc_dkp * mc.slope_se * mc.slope_se +
                       2.0 * dc_db * dc_dkp * mc.cov_slope_intercept;
  e.c_mc_se = std::sqrt(std::max(var_c, 0.0));
  if (std::isnan(var_c)) e.c_mc_se = std::numeric_limits<double>::quiet_NaN();
  e.n = dp.n;
  e.r2 = dp.r2;
  return e;
}

Envelope fit_envelope(const std::vector<FailurePoint>& failures) {
  std::vector<double> s3, s1;
  for (const FailurePoint& f : failures) {
    s3.push_back(f.sigma_3_f);
    s1.push_back(f.sigma_1_f);
  }
  return fit_envelope(s3, s1);
}

}  // namespace demcal::exp::analysis
