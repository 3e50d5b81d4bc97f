// Where the owned step cuts the bodies (balance.hpp). Reference: a brute-force oracle, the
// slowest range's time over every possible cut of a synthetic workload whose per-body costs
// are known; the balancing sees only the ranges' measured times, as in the engine, and is
// iterated as the engine iterates it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "demcal/dem/balance.hpp"

namespace demcal::dem::detail {
namespace {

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

// The slowest range's time for integer cuts k (k[0] = 0, k[T] = n).
double slowest(const std::vector<double>& cost, const std::vector<std::size_t>& k) {
  double worst = 0.0;
  for (std::size_t r = 0; r + 1 < k.size(); ++r) worst = std::max(worst, sum(cost, k[r], k[r + 1]));
  return worst;
}

// The engine's loop: the ranges' times measured for the current cuts, then a rebalance.
std::vector<double> iterate(const std::vector<double>& cost, std::size_t T, int rounds) {
  std::vector<double> frac(T + 1);
  for (std::size_t t = 0; t <= T; ++t) frac[t] = static_cast<double>(t) / static_cast<double>(T);
  for (int i = 0; i < rounds; ++i) {
    const std::vector<std::size_t> k = body_cuts(frac, cost.size());
    std::vector<double> time(T);
    for (std::size_t r = 0; r < T; ++r) time[r] = sum(cost, k[r], k[r + 1]);
    balance_cuts(frac, time);
  }
  return frac;
}

// Costs that step (walls at one end: the upper bodies cost 3x) and that vary smoothly.
std::vector<double> stepped(std::size_t n) {
  std::vector<double> c;
  for (std::size_t b = 0; b < n; ++b) c.push_back(b < n / 2 ? 1.0 : 3.0);
  return c;
}
std::vector<double> smooth(std::size_t n) {
  std::vector<double> c;
  for (std::size_t b = 0; b < n; ++b) {
    const double s = static_cast<double>(b) / static_cast<double>(n - 1);
    c.push_back(0.5 + 2.0 * s * s);
  }
  return c;
}

TEST(Balance, TwoRangesReachTheBruteForceOptimum) {
  for (const auto& cost : {stepped(1000), smooth(1000)}) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k <= cost.size(); ++k)
      best = std::min(best, slowest(cost, {0, k, cost.size()}));
    const std::vector<double> frac = iterate(cost, 2, 40);
    // 3 %: the dead band inside which the cuts are not moved.
    EXPECT_LE(slowest(cost, body_cuts(frac, cost.size())), 1.03 * best) << "cut at " << frac[1];
    // The even first cut is far off, so the test sees the balancing work.
    EXPECT_GT(slowest(cost, {0, cost.size() / 2, cost.size()}), 1.2 * best);
  }
}

TEST(Balance, ThreeRangesReachTheBruteForceOptimum) {
  for (const auto& cost : {stepped(300), smooth(300)}) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a <= cost.size(); ++a)
      for (std::size_t b = a; b <= cost.size(); ++b)
        best = std::min(best, slowest(cost, {0, a, b, cost.size()}));
    const std::vector<double> frac = iterate(cost, 3, 60);
    EXPECT_LE(slowest(cost, body_cuts(frac, cost.size())), 1.03 * best)
        << "cuts at " << frac[1] << ", " << frac[2];
  }
}

TEST(Balance, EvenWorkIsLeftAlone) {
  std::vector<double> frac{0.0, 0.5, 1.0};
  EXPECT_FALSE(balance_cuts(frac, {1.0, 1.02}));
  EXPECT_EQ(frac[1], 0.5);
}

TEST(Balance, UnusableTimesLeaveTheCuts) {
  std::vector<double> frac{0.0, 0.5, 1.0};
  EXPECT_FALSE(balance_cuts(frac, {1.0, 0.0}));
  EXPECT_FALSE(balance_cuts(frac, {1.0, std::nan("")}));
  EXPECT_FALSE(balance_cuts(frac, {1.0}));
  std::vector<double> empty_range{0.0, 0.0, 1.0};
  EXPECT_FALSE(balance_cuts(empty_range, {1.0, 2.0}));
  EXPECT_EQ(frac[1], 0.5);
  EXPECT_EQ(empty_range[1], 0.0);
}

TEST(Balance, OneStepMovesHalfWayToEqualTimes) {
  // Ranges [0, 0.5) and [0.5, 1) took 3 and 1: equal times at 1/3 (range 0's work spread
  // evenly), so the cut moves to (0.5 + 1/3) / 2.
  std::vector<double> frac{0.0, 0.5, 1.0};
  ASSERT_TRUE(balance_cuts(frac, {3.0, 1.0}));
  EXPECT_DOUBLE_EQ(frac[1], 0.5 * (0.5 + 1.0 / 3.0));
}

}  // namespace
}  // namespace demcal::dem::detail
