// Where the owned step cuts the bodies (balance.hpp). Reference: a brute-force oracle, the
// step time (slowest contact pass + slowest body pass) of every possible cut of a synthetic
// workload whose per-body costs are known; the balancing sees only the ranges' measured
// times, as in the engine, and is iterated as the engine iterates it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "demcal/dem/balance.hpp"

namespace demcal::dem::detail {
namespace {

struct Workload {
  std::vector<double> contact, body;  // per body
  std::size_t size() const { return contact.size(); }
};

double sum(const std::vector<double>& v, std::size_t a, std::size_t b) {
  double s = 0.0;
  for (std::size_t k = a; k < b; ++k) s += v[k];
  return s;
}

std::vector<std::size_t> body_cuts(const std::vector<double>& frac, std::size_t n) {
  std::vector<std::size_t> k(frac.size());
  for (std::size_t t = 0; t < frac.size(); ++t)
    k[t] = std::min(n, static_cast<std::size_t>(frac[t] * static_cast<double>(n) + 0.5));
  return k;
}

// The true step time of integer cuts k (k[0] = 0, k[T] = n).
double step_time(const Workload& w, const std::vector<std::size_t>& k) {
  double c = 0.0, b = 0.0;
  for (std::size_t r = 0; r + 1 < k.size(); ++r) {
    c = std::max(c, sum(w.contact, k[r], k[r + 1]));
    b = std::max(b, sum(w.body, k[r], k[r + 1]));
  }
  return c + b;
}

// The engine's loop: the ranges' times measured for the current cuts, then a rebalance.
std::vector<double> iterate(const Workload& w, std::size_t T, int rounds) {
  std::vector<double> frac(T + 1);
  for (std::size_t t = 0; t <= T; ++t) frac[t] = static_cast<double>(t) / static_cast<double>(T);
  for (int i = 0; i < rounds; ++i) {
    const std::vector<std::size_t> k = body_cuts(frac, w.size());
    std::vector<double> c(T), b(T);
    for (std::size_t r = 0; r < T; ++r) {
      c[r] = sum(w.contact, k[r], k[r + 1]);
      b[r] = sum(w.body, k[r], k[r + 1]);
    }
    balance_phase_cuts(frac, c, b);
  }
  return frac;
}

// Contact work heavy in the low bodies, body work (walls) heavy in the high ones.
Workload skewed(std::size_t n) {
  Workload w;
  for (std::size_t b = 0; b < n; ++b) {
    const bool low = b < n / 2;
    w.contact.push_back(low ? 1.5 : 0.5);
    w.body.push_back(low ? 0.1 : 0.7);
  }
  return w;
}

TEST(Balance, TwoRangesReachTheBruteForceOptimum) {
  const Workload w = skewed(1000);
  double best = std::numeric_limits<double>::infinity(), equal_totals = 0.0;
  double least_gap = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k <= w.size(); ++k) {
    const double t = step_time(w, {0, k, w.size()});
    best = std::min(best, t);
    // The cut that makes the ranges' total times equal (the rule before the passes were
    // timed apart).
    const double gap = std::abs(sum(w.contact, 0, k) + sum(w.body, 0, k) -
                                sum(w.contact, k, w.size()) - sum(w.body, k, w.size()));
    if (gap < least_gap) {
      least_gap = gap;
      equal_totals = t;
    }
  }
  const std::vector<double> frac = iterate(w, 2, 40);
  const double got = step_time(w, body_cuts(frac, w.size()));
  // 2 %: the dead band inside which the cuts are not moved.
  EXPECT_LE(got, 1.02 * best) << "cut at " << frac[1];
  // The case tells the rules apart: equal totals are far off the optimum here.
  EXPECT_GT(equal_totals, 1.10 * best);
}

// The costs vary smoothly (the model, each range's work spread evenly, is then close; with
// the steps of skewed() at three ranges it settles 15 % off, as far as equal totals).
TEST(Balance, ThreeRangesComeWithinTheDeadBandOfTheBruteForceOptimum) {
  Workload w;
  const std::size_t n = 300;
  for (std::size_t b = 0; b < n; ++b) {
    const double s = static_cast<double>(b) / static_cast<double>(n - 1);
    w.contact.push_back(1.5 - s);
    w.body.push_back(0.1 + 0.6 * s * s);
  }
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a <= w.size(); ++a)
    for (std::size_t b = a; b <= w.size(); ++b)
      best = std::min(best, step_time(w, {0, a, b, w.size()}));
  const std::vector<double> frac = iterate(w, 3, 60);
  EXPECT_LE(step_time(w, body_cuts(frac, w.size())), 1.03 * best)
      << "cuts at " << frac[1] << ", " << frac[2];
}

TEST(Balance, EvenWorkIsLeftAlone) {
  std::vector<double> frac{0.0, 0.5, 1.0};
  EXPECT_FALSE(balance_phase_cuts(frac, {1.0, 1.01}, {0.3, 0.3}));
  EXPECT_EQ(frac[1], 0.5);
}

TEST(Balance, UnusableTimesLeaveTheCuts) {
  std::vector<double> frac{0.0, 0.5, 1.0};
  EXPECT_FALSE(balance_phase_cuts(frac, {1.0, 0.0}, {0.3, 0.3}));
  EXPECT_FALSE(balance_phase_cuts(frac, {1.0, std::nan("")}, {0.3, 0.3}));
  EXPECT_FALSE(balance_phase_cuts(frac, {1.0, 2.0}, {0.3}));
  std::vector<double> empty_range{0.0, 0.0, 1.0};
  EXPECT_FALSE(balance_phase_cuts(empty_range, {1.0, 2.0}, {0.3, 0.3}));
  EXPECT_EQ(frac[1], 0.5);
  EXPECT_EQ(empty_range[1], 0.0);
}

TEST(Balance, PredictedTimeIsTheSlowestPassesSum) {
  // Ranges [0, 0.5) and [0.5, 1) took 4 and 2 (contact), 1 and 3 (body); a cut at 0.25 gives
  // contact 2 and 4 (range 1 takes half of range 0's work), body 0.5 and 3.5.
  const std::vector<double> frac{0.0, 0.5, 1.0};
  EXPECT_DOUBLE_EQ(predicted_step_time(frac, {4.0, 2.0}, {1.0, 3.0}, {0.0, 0.25, 1.0}), 7.5);
  EXPECT_DOUBLE_EQ(predicted_step_time(frac, {4.0, 2.0}, {1.0, 3.0}, frac), 7.0);
}

}  // namespace
}  // namespace demcal::dem::detail
