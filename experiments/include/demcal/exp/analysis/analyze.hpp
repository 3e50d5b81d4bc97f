// The whole macro analysis of one test and of a set of tests (one material, several
// confining pressures), as plain data: what an `analyze` program or the calibrator's
// objective reads. The pieces are in failure_point, elastic_moduli, plastic_flow, envelope.
#pragma once

#include <optional>
#include <vector>

#include "demcal/exp/analysis/elastic_moduli.hpp"
#include "demcal/exp/analysis/envelope.hpp"
#include "demcal/exp/analysis/failure_point.hpp"
#include "demcal/exp/analysis/plastic_flow.hpp"
#include "demcal/exp/triaxial_series.hpp"

namespace demcal::exp::analysis {

struct AnalysisOptions {
  FailureOptions failure;
  LoopOptions loop;
  PlasticFlowOptions flow;
  // G and K for the elastic-plastic split. Unset: the mean of the test's loop moduli (finite
  // and positive ones); a test without usable loops then has an all-NaN PlasticFlow.
  std::optional<double> G;  // Pa
  std::optional<double> K;  // Pa
};

struct TestAnalysis {
  FailurePoint failure;
  std::vector<LoopModuli> loops;
  double G_flow;  // Pa, the G used for the plastic split (NaN if none)
  double K_flow;  // Pa, the K used for the plastic split (NaN if none)
  PlasticFlow flow;
};

TestAnalysis analyze_test(const TriaxialSeries& series, const AnalysisOptions& options = {});

struct SetOptions {
  AnalysisOptions test;
  double p_ref = 1e6;    // Pa, reference pressure of the G(p) fits
  double m_fixed = 0.5;  // exponent of the fixed-m fit (the paper's square-root law)
};

// envelope over the failure points of all tests; gp_free and gp_sqrt over every loop of every
// test (each loop is one point (p_mean, G)).
struct SetAnalysis {
  std::vector<TestAnalysis> tests;
  Envelope envelope;
  GpFit gp_free;
  GpFit gp_sqrt;
};

SetAnalysis analyze_set(const std::vector<TriaxialSeries>& series, const SetOptions& options = {});

}  // namespace demcal::exp::analysis
