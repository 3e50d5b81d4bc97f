// The residual layout and values of a macro result against a target (residuals.hpp).
#include "demcal/cal/residuals.hpp"

#include <cmath>

#include "demcal/io/units.hpp"

namespace demcal::cal {
namespace {

std::string at(double sigma_3) {
  std::string p = io::format_quantity(sigma_3, io::Dim::Pressure);
  std::erase(p, ' ');
  return "@" + p;
}

// Visits every residual in layout order: f(name, simulated, target, uncertainty, weight).
template <class F>
void for_each_residual(const Target& target, const ResidualWeights& w, const MacroResult* r,
                       F&& f) {
  for (std::size_t i = 0; i < target.tests.size(); ++i) {
    const TargetTest& t = target.tests[i];
    const TestOutcome* o = r && i < r->tests.size() && r->tests[i].ok ? &r->tests[i] : nullptr;
    const auto value = [&](const char* name, const std::optional<TargetValue>& tv, double weight,
                           double sim) {
      if (tv && weight != 0)
        f(std::string(name) + at(t.sigma_3), o ? sim : kNaN, tv->value, tv->uncertainty, weight);
    };
    value("q_f", t.q_f, w.q_f, o ? o->q_f : kNaN);
    value("eps_1_f", t.eps_1_f, w.eps_1_f, o ? o->eps_1_f : kNaN);
    value("eps_v_end", t.eps_v_end, w.eps_v_end, o ? o->eps_v_end : kNaN);
    value("G", t.G, w.G, o ? o->G : kNaN);
    if (t.curve && w.curve != 0) {
      const TargetCurve& c = *t.curve;
      for (std::size_t k = 0; k < c.eps_1.size(); ++k) {
        const double sim = o ? interpolate(o->eps_1, o->q, c.eps_1[k]) : kNaN;
        f("curve_q" + at(t.sigma_3) + "[" + std::to_string(k) + "]", sim, c.q[k], c.q_uncertainty,
          w.curve);
      }
      if (c.has_eps_v) {
        for (std::size_t k = 0; k < c.eps_1.size(); ++k) {
          const double sim = o ? interpolate(o->eps_1, o->eps_v, c.eps_1[k]) : kNaN;
          f("curve_eps_v" + at(t.sigma_3) + "[" + std::to_string(k) + "]", sim, c.eps_v[k],
            c.eps_v_uncertainty, w.curve);
        }
      }
    }
  }
  const bool ok = r && r->ok;
  if (target.phi && w.phi != 0)
    f("phi", ok ? r->phi : kNaN, target.phi->value, target.phi->uncertainty, w.phi);
  if (target.c && w.c != 0) f("c", ok ? r->c : kNaN, target.c->value, target.c->uncertainty, w.c);
}

}  // namespace

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xi) {
  if (x.size() < 2 || x.size() != y.size() || xi < x.front() || xi > x.back()) return kNaN;
  std::size_t lo = 0, hi = x.size() - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (x[mid] <= xi ? lo : hi) = mid;
  }
  const double dx = x[hi] - x[lo];
  if (!(dx > 0)) return y[lo];
  return y[lo] + (y[hi] - y[lo]) * (xi - x[lo]) / dx;
}

std::vector<std::string> residual_names(const Target& target, const ResidualWeights& weights) {
  std::vector<std::string> names;
  for_each_residual(
      target, weights, nullptr,
      [&](const std::string& n, double, double, double, double) { names.push_back(n); });
  return names;
}

std::vector<TestRequest> test_requests(const Target& target, const ResidualWeights& w) {
  std::vector<TestRequest> out;
  for (const auto& t : target.tests) {
    TestRequest r;
    r.sigma_3 = t.sigma_3;
    r.cycles = t.G && w.G != 0;
    r.want_series = t.curve && w.curve != 0;
    const bool full = (t.eps_v_end && w.eps_v_end != 0) || r.want_series;
    r.stop_after_peak = !full;
    r.peak_estimate = t.q_f ? t.q_f->value : 0.0;
    out.push_back(r);
  }
  return out;
}

std::vector<double> compute_residuals(const Target& target, const ResidualWeights& weights,
                                      const MacroResult& result, double penalty) {
  std::vector<double> r;
  for_each_residual(target, weights, &result,
                    [&](const std::string&, double sim, double value, double sigma, double w) {
                      const double res = w * (sim - value) / sigma;
                      r.push_back(std::isfinite(res) ? res : penalty);
                    });
  return r;
}

}  // namespace demcal::cal
