// Plastic flow of one test (paper §3.3.2): the elastic-plastic split of Eq. 5, the plastic
// flow angle beta (Eq. 7) and the plastic strain trajectory xi (Eq. 8) against the shear
// stress ratio eta_f = sqrt(J2) / sqrt(J2_f) = q / q_f. G and K come from elsewhere
// (elastic_moduli.hpp); which G and K a test uses is decided by analyze_test.
#pragma once

#include <cstddef>
#include <vector>

#include "demcal/exp/analysis/failure_point.hpp"
#include "demcal/exp/triaxial_series.hpp"

namespace demcal::exp::analysis {

struct PlasticFlowOptions {
  // The eta_f grid is eta_first + i * eta_step for i = 0, 1, ... while <= eta_last.
  double eta_first = 0.05;
  double eta_step = 0.05;
  double eta_last = 1.0;
  // Smoothing of q, p, eps_s and eps_v along the path (strain_window_filter.hpp). Keep it
  // equal to FailureOptions::window so that eta_f reaches exactly 1 at the peak.
  double smoothing_window = 0.0025;
  std::size_t min_window_samples = 5;
  // Axial-strain width over which increments are differenced (beta) and the step of the
  // nodes along which xi is accumulated.
  double increment_window = 0.0025;
  // beta is NaN where the plastic increment is below this fraction of the total increment
  // (a purely elastic stretch has no flow direction).
  double min_plastic_fraction = 1e-6;
};

// beta_deg[i] and xi[i] belong to eta_f_grid[i]; NaN where there is no data (the grid value
// is never reached before the peak, G or K is not finite and positive, or too few samples).
struct PlasticFlow {
  std::vector<double> eta_f_grid;
  std::vector<double> beta_deg;
  std::vector<double> xi;
};

// The computation, along the monotonic loading path (loop samples skipped) up to and including
// the failure sample:
//  1. q, p, eps_s = 2/3 (eps_1 - eps_r) and eps_v are smoothed over the whole monotonic path,
//     which is then cut at the failure sample.
//  2. Elastic strains (Eq. 5) with one G and K for the test: eps_s^e = (q - q_0) / (3 G),
//     eps_v^e = (p - p_0) / K; plastic strains are total minus elastic. Because G and K are
//     constant these are state functions, so increments across a skipped loop carry the
//     loop's net plastic strain and nothing else.
//  3. beta (Eq. 7): tan(beta) = d eps_s^p / d eps_v^p, beta = atan2(d eps_s^p, d eps_v^p) in
//     degrees, the increments differenced over increment_window of axial strain centred on
//     the sample where the smoothed eta_f first reaches the grid value. With d eps_s^p > 0,
//     beta is in (0, 180): below 90 the plastic volume change is compressive (d eps_v^p > 0,
//     compression positive), above 90 dilative; a constant dilatancy ratio
//     d eps_v^p / d eps_s^p = -tan(psi) gives beta = 90 deg + psi.
//  4. xi (Eq. 8) is the accumulated plastic path length from the start of shearing,
//     xi = sum |d eps^p| with |d eps^p| = sqrt(d eps_1^p^2 + 2 d eps_r^p^2), the tensor norm of
//     the axisymmetric increment (d eps_1^p = d eps_v^p / 3 + d eps_s^p,
//     d eps_r^p = d eps_v^p / 3 - d eps_s^p / 2). The sum runs over nodes increment_window of
//     axial strain apart, so sample noise does not accumulate; it is interpolated linearly in
//     eta_f at the grid value. Accumulated, not incremental: the paper's Fig. 14 grows with
//     eta_f and fastest near failure.
PlasticFlow plastic_flow(const TriaxialSeries& series, const FailurePoint& failure, double G,
                         double K, const PlasticFlowOptions& options = {});

}  // namespace demcal::exp::analysis
