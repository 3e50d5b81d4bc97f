// Failure envelopes over the tests of one material: the Drucker-Prager fit of the paper
// (Eq. 1), its Mohr-Coulomb equivalent by the compression-cone match, and a direct
// Mohr-Coulomb fit. Angles are radians (angles.hpp converts); stresses are Pa (SI).
#pragma once

#include <vector>

#include "demcal/exp/analysis/failure_point.hpp"

namespace demcal::exp::analysis {

// Drucker-Prager, compression positive: sqrt(J2) = alpha I1 + k (Eq. 1 with the sign of I1
// turned so that compression is positive).
struct DruckerPrager {
  double alpha;
  double k;  // Pa
};

// Mohr-Coulomb: tau = c + sigma_n tan(phi).
struct MohrCoulomb {
  double phi;  // rad
  double c;    // Pa
};

// The DP cone through the MC compression meridian (DESIGN §6):
// alpha = 2 sin(phi) / (sqrt(3) (3 - sin(phi))), k = 6 c cos(phi) / (sqrt(3) (3 - sin(phi))).
DruckerPrager dp_from_mc(double phi, double c);
// Its exact inverse: sin(phi) = 3 sqrt(3) alpha / (2 + sqrt(3) alpha),
// c = sqrt(3) k (3 - sin(phi)) / (6 cos(phi)).
MohrCoulomb mc_from_dp(double alpha, double k);

// Both fits over the same failure points.
//  - DP: least squares of sqrt(J2_f) on I1_f (alpha = slope, k = intercept); phi_dp and c_dp
//    follow from them by mc_from_dp.
//  - MC: least squares of sigma_1f on sigma_3f, sigma_1f = K_p sigma_3f + 2 c sqrt(K_p) with
//    K_p = (1 + sin phi) / (1 - sin phi); phi_mc = asin((K_p - 1) / (K_p + 1)),
//    c_mc = intercept / (2 sqrt(K_p)). Their standard errors come from the regression's
//    covariance by the delta method: d phi / d K_p = 1 / ((K_p + 1) sqrt(K_p)), and c uses
//    both the slope and intercept variances and their covariance.
// Exact Mohr-Coulomb failure points lie on a straight line in both planes, so both routes
// return the same phi and c for them. Standard errors need three points or more: with two
// points they are NaN (s^2 = 0 / 0), with fewer than two points every field but n is NaN.
// r2 is that of the DP regression.
struct Envelope {
  double alpha, k, alpha_se, k_se;          // DP fit (k in Pa)
  double phi_dp, c_dp;                      // from the DP fit via mc_from_dp (rad, Pa)
  double phi_mc, c_mc, phi_mc_se, c_mc_se;  // direct MC fit (rad, Pa)
  int n;                                    // number of failure points used
  double r2;
};

// From principal stresses at failure (equal sizes; non-finite pairs are skipped).
Envelope fit_envelope(const std::vector<double>& sigma_3_f, const std::vector<double>& sigma_1_f);
// From the failure points of several tests.
Envelope fit_envelope(const std::vector<FailurePoint>& failures);

}  // namespace demcal::exp::analysis
