// Seeded synthetic triaxial records for the analysis tests: a portable Gaussian generator and
// builders of series from a q(eps_1) curve. Test-only; nothing here is physics to trust.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <random>

#include "demcal/exp/triaxial_series.hpp"

namespace demcal::exp::analysis::testing {

// Box-Muller on std::mt19937_64, whose output the standard fixes, so the noise is the same on
// every platform (std::normal_distribution is not).
class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : engine_(seed) {}
  double operator()(double sigma) {
    const double u1 = (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53;
    const double u2 = (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53;
    return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::mt19937_64 engine_;
};

// Appends one sample with the given strains and stresses.
inline void push_sample(TriaxialSeries& s, double eps_1, double eps_r, double sigma_1,
                        double sigma_3) {
  s.time.push_back(static_cast<double>(s.size()));
  s.eps_1.push_back(eps_1);
  s.eps_r.push_back(eps_r);
  s.eps_v.push_back(eps_1 + 2.0 * eps_r);
  s.sigma_1.push_back(sigma_1);
  s.sigma_3.push_back(sigma_3);
}

// A series with q = q_of_eps(eps_1) on eps_1 = 0, step, ..., eps_max (eps_r = -eps_1 / 4,
// arbitrary), sigma_3 constant, optional Gaussian noise of standard deviation noise on q.
inline TriaxialSeries curve_series(const std::function<double(double)>& q_of_eps, double eps_max,
                                   double step, double sigma_3, double noise, std::uint64_t seed) {
  TriaxialSeries s;
  s.sigma_3_target = sigma_3;
  Gaussian gauss(seed);
  const int n = static_cast<int>(std::round(eps_max / step));
  for (int i = 0; i <= n; ++i) {
    const double e = i * step;
    push_sample(s, e, -0.25 * e, sigma_3 + q_of_eps(e) + gauss(noise), sigma_3);
  }
  return s;
}

}  // namespace demcal::exp::analysis::testing
