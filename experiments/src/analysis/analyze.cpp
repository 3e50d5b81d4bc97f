// Composes the per-test and per-set analyses from the pieces.
#include "demcal/exp/analysis/analyze.hpp"

#include <cmath>
#include <limits>

namespace demcal::exp::analysis {
namespace {

double mean_positive(const std::vector<LoopModuli>& loops, double LoopModuli::*field) {
  double sum = 0.0;
  int n = 0;
  for (const LoopModuli& l : loops) {
    const double v = l.*field;
    if (std::isfinite(v) && v > 0.0) {
      sum += v;
      ++n;
    }
  }
  return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

TestAnalysis analyze_test(const TriaxialSeries& series, const AnalysisOptions& options) {
  TestAnalysis t;
  t.failure = find_failure(series, options.failure);
  t.loops = loop_moduli(series, options.loop);
  t.G_flow = options.G ? *options.G : mean_positive(t.loops, &LoopModuli::G);
  t.K_flow = options.K ? *options.K : mean_positive(t.loops, &LoopModuli::K);
  t.flow = plastic_flow(series, t.failure, t.G_flow, t.K_flow, options.flow);
  return t;
}

SetAnalysis analyze_set(const std::vector<TriaxialSeries>& series, const SetOptions& options) {
  SetAnalysis s;
  std::vector<FailurePoint> failures;
  std::vector<double> p, G;
  for (const TriaxialSeries& one : series) {
    s.tests.push_back(analyze_test(one, options.test));
    failures.push_back(s.tests.back().failure);
    for (const LoopModuli& l : s.tests.back().loops) {
      p.push_back(l.p_mean);
      G.push_back(l.G);
    }
  }
  s.envelope = fit_envelope(failures);
  s.gp_free = fit_g_p(p, G, options.p_ref);
  s.gp_sqrt = fit_g_p_fixed_m(p, G, options.m_fixed, options.p_ref);
  return s;
}

}  // namespace demcal::exp::analysis
