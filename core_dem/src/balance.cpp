#include "demcal/dem/balance.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace demcal::dem::detail {

namespace {

// Cuts predicted within this fraction of the least step time stay (a new partition is not
// free: the crossing slots' copies and the halo are made afresh).
constexpr double kDeadBand = 0.02;

// The work of one pass from body fraction 0 to x, each range's time spread evenly over it.
double work_up_to(const std::vector<double>& frac, const std::vector<double>& time, double x) {
  double w = 0.0;
  for (std::size_t r = 0; r < time.size(); ++r) {
    if (x >= frac[r + 1]) {
      w += time[r];
    } else {
      if (x > frac[r]) w += time[r] * (x - frac[r]) / (frac[r + 1] - frac[r]);
      break;
    }
  }
  return w;
}

// The body fraction up to which a pass's work is w (the inverse of work_up_to; every
// range's time is positive, so the work rises strictly).
double fraction_at(const std::vector<double>& frac, const std::vector<double>& time, double w) {
  for (std::size_t r = 0; r < time.size(); ++r) {
    if (w <= time[r]) return frac[r] + (frac[r + 1] - frac[r]) * std::max(w, 0.0) / time[r];
    w -= time[r];
  }
  return frac.back();
}

// Greedy, range by range: each range as long as it can be with neither pass's time above
// its cap. Returns whether the ranges reach the last body (then, and only then, some cuts
// meet both caps: a range cut shorter would leave more for the next).
bool cut_under_caps(const std::vector<double>& frac, const std::vector<double>& contact,
                    const std::vector<double>& body, double cap_c, double cap_b,
                    std::vector<double>& cuts) {
  const std::size_t T = contact.size();
  cuts.assign(T + 1, frac.back());
  cuts[0] = frac.front();
  double x = frac.front();
  for (std::size_t t = 1; t <= T; ++t) {
    const double to_c = fraction_at(frac, contact, work_up_to(frac, contact, x) + cap_c);
    const double to_b = fraction_at(frac, body, work_up_to(frac, body, x) + cap_b);
    x = std::min(to_c, to_b);
    if (t < T) cuts[t] = x;
  }
  return x >= frac.back() * (1.0 - 1e-12);
}

bool usable(const std::vector<double>& frac, const std::vector<double>& time) {
  if (time.empty() || frac.size() != time.size() + 1) return false;
  for (std::size_t r = 0; r < time.size(); ++r)
    if (!(time[r] > 0.0) || !std::isfinite(time[r]) || !(frac[r + 1] > frac[r])) return false;
  return true;
}

}  // namespace

double predicted_step_time(const std::vector<double>& frac, const std::vector<double>& contact,
                           const std::vector<double>& body, const std::vector<double>& cuts) {
  double worst_c = 0.0, worst_b = 0.0;
  for (std::size_t r = 0; r + 1 < cuts.size(); ++r) {
    worst_c = std::max(worst_c,
                       work_up_to(frac, contact, cuts[r + 1]) - work_up_to(frac, contact, cuts[r]));
    worst_b =
        std::max(worst_b, work_up_to(frac, body, cuts[r + 1]) - work_up_to(frac, body, cuts[r]));
  }
  return worst_c + worst_b;
}

bool balance_phase_cuts(std::vector<double>& frac, const std::vector<double>& contact,
                        const std::vector<double>& body) {
  if (!usable(frac, contact) || !usable(frac, body) || contact.size() != body.size()) return false;
  const std::size_t T = contact.size();
  double total_c = 0.0, total_b = 0.0;
  for (std::size_t r = 0; r < T; ++r) {
    total_c += contact[r];
    total_b += body[r];
  }
  std::vector<double> best(frac), cuts;
  double best_time = predicted_step_time(frac, contact, body, frac);
  if (T == 2) {
    // The model's step time is piecewise linear in the one cut, with its corners at the cut
    // that balances the contact pass, the one that balances the body pass and the current
    // cut (where the densities change); the least is at one of them (at the ends, where one
    // range holds all, it is the most).
    for (const double c :
         {fraction_at(frac, contact, 0.5 * total_c), fraction_at(frac, body, 0.5 * total_b)}) {
      cuts = {frac[0], c, frac[2]};
      const double time = predicted_step_time(frac, contact, body, cuts);
      if (time < best_time) {
        best_time = time;
        best = cuts;
      }
    }
    if (predicted_step_time(frac, contact, body, frac) < (1.0 + kDeadBand) * best_time)
      return false;
    frac[1] = 0.5 * (frac[1] + best[1]);
    return true;
  }
  // More ranges: for a cap on the contact pass, the least cap on the body pass that some
  // cuts meet (bisection on the greedy cut), the caps' sum over a grid of contact caps, then
  // a finer grid about the best. Exact to the grids.
  auto try_cap = [&](double cap_c) {
    double lo = total_b / static_cast<double>(T), hi = total_b;
    if (!cut_under_caps(frac, contact, body, cap_c, hi, cuts)) return;
    for (int it = 0; it < 40; ++it) {
      const double mid = 0.5 * (lo + hi);
      (cut_under_caps(frac, contact, body, cap_c, mid, cuts) ? hi : lo) = mid;
    }
    cut_under_caps(frac, contact, body, cap_c, hi, cuts);
    const double time = predicted_step_time(frac, contact, body, cuts);
    if (time < best_time) {
      best_time = time;
      best = cuts;
    }
  };
  constexpr int kGrid = 48;
  const double c_lo = total_c / static_cast<double>(T), step = (total_c - c_lo) / kGrid;
  for (int k = 0; k <= kGrid; ++k) try_cap(c_lo + step * k);
  double c_best = 0.0;
  for (std::size_t r = 0; r < T; ++r)
    c_best = std::max(c_best,
                      work_up_to(frac, contact, best[r + 1]) - work_up_to(frac, contact, best[r]));
  for (int k = -kGrid; k <= kGrid; ++k)
    try_cap(std::max(c_lo, c_best + step * static_cast<double>(k) / kGrid));
  if (predicted_step_time(frac, contact, body, frac) < (1.0 + kDeadBand) * best_time) return false;
  for (std::size_t t = 1; t < T; ++t) frac[t] = 0.5 * (frac[t] + best[t]);
  return true;
}

}  // namespace demcal::dem::detail
