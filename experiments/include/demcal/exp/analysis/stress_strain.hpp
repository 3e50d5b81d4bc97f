// Stress and strain invariants of an axisymmetric (triaxial) state, per sample and over a
// TriaxialSeries. Compression positive, sigma_2 = sigma_3 and eps_2 = eps_3 = eps_r (DESIGN §3).
#pragma once

#include <numbers>
#include <vector>

#include "demcal/exp/triaxial_series.hpp"

namespace demcal::exp::analysis {

inline constexpr double sqrt_3 = std::numbers::sqrt3;

// Deviator stress q = sigma_1 - sigma_3.
constexpr double deviator_stress(double sigma_1, double sigma_3) {
  return sigma_1 - sigma_3;
}
// Mean stress p = (sigma_1 + 2 sigma_3) / 3.
constexpr double mean_stress(double sigma_1, double sigma_3) {
  return (sigma_1 + 2.0 * sigma_3) / 3.0;
}
// First invariant I1 = sigma_1 + 2 sigma_3.
constexpr double first_invariant(double sigma_1, double sigma_3) {
  return sigma_1 + 2.0 * sigma_3;
}
// sqrt(J2) = q / sqrt(3) (Eq. 2 with sigma_2 = sigma_3; signed, positive in compression).
constexpr double sqrt_j2(double sigma_1, double sigma_3) {
  return (sigma_1 - sigma_3) / sqrt_3;
}
// Shear strain (Eq. 3): gamma = 2 sqrt(J2(eps))
//   = 2/sqrt(6) [(e1 - e3)^2 + (e2 - e3)^2 + (e3 - e1)^2]^(1/2) = 2/sqrt(3) (eps_1 - eps_r)
// for eps_2 = eps_3 = eps_r, kept signed (positive when eps_1 > eps_r).
constexpr double shear_strain_gamma(double eps_1, double eps_r) {
  return 2.0 / sqrt_3 * (eps_1 - eps_r);
}
// Deviatoric (triaxial shear) strain eps_s = 2/3 (eps_1 - eps_r), the work conjugate of q:
// dW = p d eps_v + q d eps_s, and in isotropic elasticity q = 3 G eps_s.
constexpr double deviatoric_strain(double eps_1, double eps_r) {
  return 2.0 / 3.0 * (eps_1 - eps_r);
}

// The same quantities for every sample of a series.
std::vector<double> deviator_stress(const TriaxialSeries& series);
std::vector<double> mean_stress(const TriaxialSeries& series);
std::vector<double> first_invariant(const TriaxialSeries& series);
std::vector<double> sqrt_j2(const TriaxialSeries& series);
std::vector<double> shear_strain_gamma(const TriaxialSeries& series);
std::vector<double> deviatoric_strain(const TriaxialSeries& series);

}  // namespace demcal::exp::analysis
