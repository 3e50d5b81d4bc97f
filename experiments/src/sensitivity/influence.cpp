// Seed-mean curves of a sweep and its influence level (influence.hpp states the rule).
#include "demcal/exp/sensitivity/influence.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace demcal::exp::sensitivity {

namespace {
const std::vector<double>& values_of(const RunRecord& r, int q) {
  return q == 0 ? r.beta_deg : r.xi;
}
std::vector<double> grid_of(const std::vector<std::vector<const RunRecord*>>& rec) {
  for (const auto& v : rec)
    for (const RunRecord* r : v)
      if (r && r->ok && !r->eta.empty()) return r->eta;
  return {};
}
}  // namespace

double expected_normal_range(std::size_t k) {
  // E[max - min] of k standard normals (tabulated d2 of control charts).
  static const double d[] = {0, 0, 1.128, 1.693, 2.059, 2.326, 2.534, 2.704, 2.847, 2.970, 3.078};
  return d[std::clamp<std::size_t>(k, 2, 10)];
}

Curves sweep_curves(const std::vector<std::vector<const RunRecord*>>& rec, int q) {
  Curves c;
  c.eta = grid_of(rec);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& runs : rec) {
    std::vector<double> m(c.eta.size(), nan), sd(c.eta.size(), nan);
    int n_ok = 0;
    for (const RunRecord* r : runs) n_ok += (r && r->ok) ? 1 : 0;
    for (std::size_t i = 0; i < c.eta.size(); ++i) {
      double s = 0, s2 = 0;
      int n = 0;
      for (const RunRecord* r : runs) {
        if (!r || !r->ok || i >= values_of(*r, q).size()) continue;
        const double x = values_of(*r, q)[i];
        if (!std::isfinite(x)) continue;
        s += x;
        s2 += x * x;
        ++n;
      }
      if (n > 0) m[i] = s / n;
      if (n > 1) sd[i] = std::sqrt(std::max(0.0, (s2 - s * s / n) / (n - 1)));
    }
    c.mean.push_back(m);
    c.sd.push_back(sd);
    c.n.push_back(n_ok);
  }
  return c;
}

Influence influence(const std::vector<std::vector<const RunRecord*>>& rec, int q,
                    const InfluenceRule& rule) {
  Influence out;
  out.level = "n/a";
  const std::vector<double> eta = grid_of(rec);
  // Grid points where every run of the sweep has a finite value.
  std::vector<std::size_t> use;
  for (std::size_t i = 0; i < eta.size(); ++i) {
    if (eta[i] < rule.eta_lo - 1e-9 || eta[i] > rule.eta_hi + 1e-9) continue;
    bool all = true;
    for (const auto& runs : rec)
      for (const RunRecord* r : runs)
        all =
            all && r && r->ok && i < values_of(*r, q).size() && std::isfinite(values_of(*r, q)[i]);
    if (all) use.push_back(i);
  }
  out.grid_points = use.size();
  std::size_t n_seeds = rec.empty() ? 0 : rec[0].size();
  for (const auto& runs : rec) n_seeds = std::min(n_seeds, runs.size());
  if (use.empty() || n_seeds < 2 || rec.size() < 2) return out;
  const double d_k = expected_normal_range(rec.size());
  double spread = 0, ss = 0, local = 0;
  long dof = 0;
  std::size_t local_points = 0;
  for (std::size_t i : use) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, ss_i = 0;
    long dof_i = 0;
    for (const auto& runs : rec) {
      double m = 0;
      for (const RunRecord* r : runs) m += values_of(*r, q)[i];
      m /= static_cast<double>(runs.size());
      for (const RunRecord* r : runs) ss_i += std::pow(values_of(*r, q)[i] - m, 2);
      dof_i += static_cast<long>(runs.size()) - 1;
      lo = std::min(lo, m);
      hi = std::max(hi, m);
    }
    spread += hi - lo;
    ss += ss_i;
    dof += dof_i;
    const double sigma_i = std::sqrt(ss_i / static_cast<double>(dof_i));
    if (sigma_i > 0) {
      local += (hi - lo) / (d_k * sigma_i / std::sqrt(static_cast<double>(n_seeds)));
      ++local_points;
    }
  }
  if (local_points > 0) {
    out.ratio_local = local / static_cast<double>(local_points);
    out.level_local =
        out.ratio_local >= rule.high ? "High" : (out.ratio_local >= rule.medium ? "Medium" : "Low");
  }
  out.spread = spread / static_cast<double>(use.size());
  out.sigma = std::sqrt(ss / static_cast<double>(dof));
  const double noise = d_k * out.sigma / std::sqrt(static_cast<double>(n_seeds));
  out.ratio = noise > 0 ? out.spread / noise : std::numeric_limits<double>::infinity();
  out.level = out.ratio >= rule.high ? "High" : (out.ratio >= rule.medium ? "Medium" : "Low");
  return out;
}

}  // namespace demcal::exp::sensitivity
