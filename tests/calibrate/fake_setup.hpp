// Shared setup of the fake-model tests: a twin-experiment target made by the fake model from
// known parameters, and a four-parameter space started 30 % away from them.
#pragma once

#include "demcal/cal/fake_model.hpp"
#include "demcal/cal/objective.hpp"

namespace demcal::cal::test {

inline Point truth() {
  return {0.5, 200e6, 0.35e6, 0.2};
}

inline ParameterSpace twin_space(double start_factor = 1.3) {
  const Point t = truth();
  std::vector<Parameter> p{
      {"materials.ball_ball.friction", "mu", io::Dim::Dimensionless, 0.1, 1.0, 0, Scale::linear},
      {"materials.ball_ball.effective_modulus", "E", io::Dim::Pressure, 50e6, 800e6, 0, Scale::log},
      {"materials.ball_ball.bond.effective_modulus", "Eb", io::Dim::Pressure, 0.05e6, 5e6, 0,
       Scale::log},
      {"specimen.porosity", "n", io::Dim::Dimensionless, 0.12, 0.3, 0, Scale::linear}};
  for (std::size_t i = 0; i < p.size(); ++i)
    p[i].start = t[i] * (i % 2 ? 1 / start_factor : start_factor);
  return ParameterSpace(p);
}

// A synthetic target: the fake model's exact output at truth(), with uncertainties of 2 %.
inline Target twin_target() {
  Target t;
  t.name = "twin";
  t.source = "fake model at truth()";
  ModelInput in;
  const ParameterSpace space = twin_space();
  for (std::size_t i = 0; i < space.size(); ++i) in.values[space[i].path] = truth()[i];
  for (double s3 : {0.2e6, 0.4e6, 0.8e6, 1.3e6, 1.6e6}) {
    TestRequest r;
    r.sigma_3 = s3;
    r.cycles = true;
    r.stop_after_peak = s3 != 0.8e6;
    in.tests.push_back(r);
  }
  const MacroResult m = FakeModel().evaluate(in);
  for (const auto& o : m.tests) {
    TargetTest tt;
    tt.sigma_3 = o.sigma_3;
    const auto val = [](double v) {
      return TargetValue{v, 0.02 * std::abs(v), ValueKind::reconstructed, "fake"};
    };
    tt.q_f = val(o.q_f);
    tt.G = val(o.G);
    tt.eps_1_f = val(o.eps_1_f);
    if (std::isfinite(o.eps_v_end)) tt.eps_v_end = val(o.eps_v_end);
    t.tests.push_back(tt);
  }
  return t;
}

}  // namespace demcal::cal::test
