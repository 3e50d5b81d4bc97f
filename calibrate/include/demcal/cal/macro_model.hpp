// The seam between the calibrator and whatever produces macro results: a BatchModel maps a
// batch of parameter sets (each with its tests to run) to per-test macro values. The DEM model
// (dem_model.hpp) runs triaxial tests; the analytic fake model (fake_model.hpp) stands in for
// it in tests and twin experiments. Residuals and caching are the objective's business.
#pragma once

#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace demcal::cal {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One triaxial test of an evaluation, chosen from what the target asks at that pressure.
struct TestRequest {
  double sigma_3 = 0;            // Pa
  bool cycles = false;           // unload-reload loops, only where G is targeted
  bool stop_after_peak = false;  // only strength (and strain at peak) is asked
  bool want_series = false;      // a curve is fitted: return eps_1, q, eps_v
  double peak_estimate = 0;      // Pa, for the cycle levels; 0 lets the protocol estimate
};

struct MacroResult;

// One parameter set to evaluate: the free parameters by scene path, as SI values and as the
// scene text that carries the exact double, plus fidelity and seed.
struct ModelInput {
  std::map<std::string, double> values;          // scene path -> SI value
  std::map<std::string, std::string> overrides;  // scene path -> scene text
  std::string fidelity;
  long seed = 1;
  std::vector<TestRequest> tests;
  // Optional: the model calls it with this input's final result as soon as it has it, before
  // the batch returns (from any of its threads; the callee serialises). The objective logs
  // each point there, so a killed batch keeps its finished points.
  std::function<void(const MacroResult&)> on_done;
};

struct TestOutcome {
  double sigma_3 = 0;  // Pa
  bool ok = false;
  std::string failure;      // why the test stopped, when !ok
  double q_f = kNaN;        // Pa
  double eps_1_f = kNaN;    // axial strain at q_f
  double eps_v_end = kNaN;  // volumetric strain at the last sample (dilation negative)
  double G = kNaN;          // Pa, mean of the test's loop moduli
  double wall_seconds = 0;
  std::vector<double> eps_1, q, eps_v;  // the loading path, only when want_series
};

struct MacroResult {
  bool ok = false;                 // every test ran to its end
  std::string failure;             // the first failure, "sigma_3 = 0.8 MPa: ..."
  std::vector<TestOutcome> tests;  // in request order
  double phi = kNaN;               // rad, Mohr-Coulomb fit over the tests' failure points
  double c = kNaN;                 // Pa
  int dem_runs = 0;                // triaxial runs made for this result
  double wall_seconds = 0;
};

// Evaluates a batch in one go (so its runs can share threads); returns one result per input,
// in order. Must not throw for a parameter set that fails: it reports it in MacroResult.
using BatchModel = std::function<std::vector<MacroResult>(const std::vector<ModelInput>&)>;

// Fills phi and c of `result` from its tests' q_f (Mohr-Coulomb fit, analysis/envelope.hpp)
// and sets ok/failure from the tests.
void finish_macro(MacroResult& result);

}  // namespace demcal::cal
