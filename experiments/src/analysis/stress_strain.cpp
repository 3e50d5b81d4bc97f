// Per-sample invariants mapped over a TriaxialSeries.
#include "demcal/exp/analysis/stress_strain.hpp"

#include <algorithm>

namespace demcal::exp::analysis {
namespace {

template <class F>
std::vector<double> map2(const std::vector<double>& a, const std::vector<double>& b, F f) {
  const std::size_t n = std::min(a.size(), b.size());
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = f(a[i], b[i]);
  return out;
}

}  // namespace

std::vector<double> deviator_stress(const TriaxialSeries& s) {
  return map2(s.sigma_1, s.sigma_3, [](double a, double b) { return deviator_stress(a, b); });
}
std::vector<double> mean_stress(const TriaxialSeries& s) {
  return map2(s.sigma_1, s.sigma_3, [](double a, double b) { return mean_stress(a, b); });
}
std::vector<double> first_invariant(const TriaxialSeries& s) {
  return map2(s.sigma_1, s.sigma_3, [](double a, double b) { return first_invariant(a, b); });
}
std::vector<double> sqrt_j2(const TriaxialSeries& s) {
  return map2(s.sigma_1, s.sigma_3, [](double a, double b) { return sqrt_j2(a, b); });
}
std::vector<double> shear_strain_gamma(const TriaxialSeries& s) {
  return map2(s.eps_1, s.eps_r, [](double a, double b) { return shear_strain_gamma(a, b); });
}
std::vector<double> deviatoric_strain(const TriaxialSeries& s) {
  return map2(s.eps_1, s.eps_r, [](double a, double b) { return deviatoric_strain(a, b); });
}

}  // namespace demcal::exp::analysis
