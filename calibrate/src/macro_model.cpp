// Envelope and status of a MacroResult from its tests (macro_model.hpp).
#include "demcal/cal/macro_model.hpp"

#include <cmath>

#include "demcal/exp/analysis/envelope.hpp"
#include "demcal/io/units.hpp"

namespace demcal::cal {

void finish_macro(MacroResult& result) {
  result.ok = !result.tests.empty();
  std::vector<double> s3, s1;
  for (const auto& t : result.tests) {
    if (!t.ok) {
      if (result.ok)
        result.failure =
            "sigma_3 = " + io::format_quantity(t.sigma_3, io::Dim::Pressure) + ": " + t.failure;
      result.ok = false;
      continue;
    }
    if (std::isfinite(t.q_f)) {
      s3.push_back(t.sigma_3);
      s1.push_back(t.sigma_3 + t.q_f);
    }
  }
  if (result.tests.empty()) result.failure = "no test was run";
  if (s3.size() >= 2) {
    const auto env = exp::analysis::fit_envelope(s3, s1);
    result.phi = env.phi_mc;
    result.c = env.c_mc;
  }
}

}  // namespace demcal::cal
