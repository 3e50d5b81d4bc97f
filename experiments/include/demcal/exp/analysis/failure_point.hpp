// The failure point of one triaxial test (peak deviator stress, DESIGN §6) and the early-stop
// test the protocol uses while shearing. Envelopes over several tests live in envelope.hpp.
#pragma once

#include <cstddef>

#include "demcal/exp/triaxial_series.hpp"

namespace demcal::exp::analysis {

// The rule (find_failure and peak_passed):
//  1. Only the monotonic loading path counts: samples inside unload-reload loops
//     ([unload_begin, reload_end)) are ignored (loading_path.hpp).
//  2. q, sigma_3 and eps_v along that path are smoothed by a moving median and then a moving
//     mean over a window of `window` axial strain (at least `min_window_samples` samples),
//     see strain_window_filter.hpp; a spike of one or two samples cannot become the peak.
//  3. The candidate peak is the maximum of the smoothed q (the first, if tied).
//  4. It is a peak (peak_found) if the smoothed q later falls to (1 - drop_margin) q_max or
//     below. Otherwise q is still rising or on a plateau at the end, and failure is taken at
//     the last path sample ("q at the final strain", DESIGN §6).
// Reported stresses are the smoothed values at the chosen sample, with sigma_1_f = sigma_3_f
// + q_f so that q_f, p_f and the stresses agree; eps_1_f is the raw axial strain there.
struct FailureOptions {
  double window = 0.0025;              // axial strain width of the smoothing window (0.25 %)
  std::size_t min_window_samples = 5;  // the window is widened to at least this many samples
  double drop_margin = 0.02;           // fraction of the peak q the curve must fall after it
};

struct FailurePoint {
  double q_f = 0.0;        // Pa, deviator stress at failure (smoothed)
  double eps_1_f = 0.0;    // axial strain at failure
  double p_f = 0.0;        // Pa, mean stress at failure
  double sigma_1_f = 0.0;  // Pa
  double sigma_3_f = 0.0;  // Pa
  std::size_t index = 0;   // sample index into the series
  // False when q is still rising (or flat) at the end: q_f is then the q at the final strain.
  bool peak_found = false;
  double q_residual = 0.0;   // Pa, smoothed q at the last path sample
  double eps_v_final = 0.0;  // smoothed volumetric strain at the last path sample
};

// Failure of one test by the rule above. A series with no path sample returns a
// default FailurePoint (peak_found false, zeros).
FailurePoint find_failure(const TriaxialSeries& series, const FailureOptions& options = {});

// Early stop for the shearing protocol: true once a peak exists and has been passed, i.e. the
// smoothed q at the latest path sample is at or below (1 - margin_fraction) times the
// smoothed maximum, and the latest axial strain is at least strain_margin beyond the strain at
// that maximum. A partial recovery above the margin makes it false again, so a second peak is
// not cut off. Uses options.window and min_window_samples for the smoothing; costs one
// smoothing pass over the series, so call it every few hundred steps, not every step.
bool peak_passed(const TriaxialSeries& series, double margin_fraction, double strain_margin,
                 const FailureOptions& options = {});

}  // namespace demcal::exp::analysis
