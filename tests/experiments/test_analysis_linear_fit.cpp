// Tests of linear_fit.hpp against textbook closed forms (Draper & Smith, Applied Regression
// Analysis, ch. 1: se(b1) = s / sqrt(Sxx), se(b0) = s sqrt(1/n + xbar^2 / Sxx)).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "demcal/exp/analysis/linear_fit.hpp"

namespace demcal::exp::analysis {
namespace {

TEST(AnalysisLinearFit, ExactLineHasZeroErrors) {
  const std::vector<double> x{1, 2, 3, 4}, y{5, 7, 9, 11};
  const LinearFit f = fit_line(x, y);
  EXPECT_DOUBLE_EQ(f.slope, 2.0);
  EXPECT_DOUBLE_EQ(f.intercept, 3.0);
  EXPECT_NEAR(f.slope_se, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(f.r2, 1.0);
  EXPECT_EQ(f.n, 4);
}

// x = 0, 1, 2, y = 0, 2, 1: slope 0.5, intercept 0.5, SSR = 1.5, s^2 = 1.5, Sxx = 2.
TEST(AnalysisLinearFit, StandardErrorsMatchClosedForm) {
  const std::vector<double> x{0, 1, 2}, y{0, 2, 1};
  const LinearFit f = fit_line(x, y);
  EXPECT_DOUBLE_EQ(f.slope, 0.5);
  EXPECT_DOUBLE_EQ(f.intercept, 0.5);
  EXPECT_NEAR(f.slope_se, std::sqrt(1.5 / 2.0), 1e-14);
  EXPECT_NEAR(f.intercept_se, std::sqrt(1.5 * (1.0 / 3.0 + 1.0 / 2.0)), 1e-14);
  EXPECT_NEAR(f.cov_slope_intercept, -1.0 * 1.5 / 2.0, 1e-14);
}

TEST(AnalysisLinearFit, TwoPointsGiveNanErrorsAndDegenerateInputNan) {
  const std::vector<double> x{0, 1}, y{1, 3};
  const LinearFit f = fit_line(x, y);
  EXPECT_DOUBLE_EQ(f.slope, 2.0);
  EXPECT_TRUE(std::isnan(f.slope_se));
  const std::vector<double> same{2, 2, 2};
  EXPECT_TRUE(std::isnan(fit_line(same, y).slope));
}

}  // namespace
}  // namespace demcal::exp::analysis
