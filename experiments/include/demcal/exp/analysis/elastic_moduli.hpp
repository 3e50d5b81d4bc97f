// Elastic moduli from the unload-reload loops of a test (Eq. 6) and the G(p) power law over
// many loops and tests. The loops' positions come from the protocol (LoopIndices).
#pragma once

#include <cstddef>
#include <vector>

#include "demcal/exp/triaxial_series.hpp"

namespace demcal::exp::analysis {

// Which samples of a loop the moduli are fitted over. Reloading is the default: unloading
// starts right after a plastic state and its first samples carry the reversal, while the
// reload branch is elastic until it nears the previous stress.
enum class LoopBranch { reload, unload, both };

struct LoopOptions {
  LoopBranch branch = LoopBranch::reload;
  // Samples whose q lies in the top fraction of the branch's q range are dropped: there the
  // reload meets the virgin curve again and yields. 0 keeps every sample.
  double top_trim_fraction = 0.1;
};

// Moduli of one loop. Eq. 6, G = sqrt(J2) / (2 sqrt(J2^e)) = sqrt(J2) / gamma^e, is in
// triaxial terms G = dq / (3 d eps_s) = dq / (2 d(eps_1 - eps_r)); it is the least-squares
// slope of q against 2 (eps_1 - eps_r) over the branch. K = dp / d eps_v is the slope of p
// against eps_v over the same samples. Standard errors are those of the slopes (NaN with
// fewer than 3 samples); all fields are NaN when the branch has fewer than 2 samples.
struct LoopModuli {
  std::size_t loop = 0;  // position in TriaxialSeries::loops
  double G, G_se;        // Pa
  double K, K_se;        // Pa
  double p_mean;         // Pa, mean p over the fitted samples (the loop's p for G(p))
  double q_min, q_max;   // Pa, q range of the fitted samples
  double r2_G, r2_K;
  int n;  // samples fitted
};

LoopModuli loop_moduli(const TriaxialSeries& series, std::size_t loop,
                       const LoopOptions& options = {});
// Every loop of the series, in order.
std::vector<LoopModuli> loop_moduli(const TriaxialSeries& series, const LoopOptions& options = {});

// G = G_ref (p / p_ref)^m, by least squares of ln G on ln(p / p_ref) over the points with
// finite positive p and G. G_ref_se = G_ref * se(ln G_ref) (delta method). With m fixed (the
// paper's square-root law, m = 0.5) only ln G_ref is fitted, as the mean of
// ln G - m ln(p / p_ref), and m_se = 0. Standard errors are NaN without enough points (3 free,
// 2 fixed); everything is NaN without points.
struct GpFit {
  double G_ref;  // Pa, G at p = p_ref
  double p_ref;  // Pa
  double m;
  double m_se;
  double G_ref_se;  // Pa
  int n;
};

GpFit fit_g_p(const std::vector<double>& p, const std::vector<double>& G, double p_ref = 1e6);
GpFit fit_g_p_fixed_m(const std::vector<double>& p, const std::vector<double>& G, double m,
                      double p_ref = 1e6);

}  // namespace demcal::exp::analysis
