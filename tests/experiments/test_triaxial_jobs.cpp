// exp::run_triaxial_jobs (triaxial_jobs.hpp): a triaxial test run as an executor job, on
// threads, must give exactly what run_triaxial gives when called directly (the reference):
// the same summary and the same series, bit for bit, once the result has been encoded and
// decoded. A job whose scene does not load comes back failed, in its place, without throwing.
#include <gtest/gtest.h>

#include <cstring>

#include "demcal/exp/triaxial_jobs.hpp"
#include "test_triaxial_helpers.hpp"

namespace demcal::exp {
namespace {

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

TEST(TriaxialJobs, AJobGivesTheDirectRunBitForBit) {
  const std::map<std::string, std::string> overrides{{"specimen.generation_friction", "0.01"}};
  TriaxialJob job{testing::kGroupB, overrides, "ci", 1, {}};
  job.request.sigma_3 = 0.2e6;
  job.request.stop_after_peak = true;
  TriaxialJob bad = job;
  bad.overrides["materials.ball_ball.friction"] = "a lot";

  const Scene scene = testing::group_b(overrides);
  const TriaxialResult direct = run_triaxial(scene, job.request);
  ASSERT_TRUE(direct.ok) << direct.failure;

  auto executor =
      ens::make_executor({.choice = ens::ExecutorOptions::Choice::threads, .threads = 2});
  const auto results = run_triaxial_jobs(*executor, {job, bad});
  ASSERT_EQ(results.size(), 2u);
  const TriaxialResult& r = results[0];
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_EQ(r.summary.q_f, direct.summary.q_f);
  EXPECT_EQ(r.summary.eps_1_f, direct.summary.eps_1_f);
  EXPECT_EQ(r.summary.eps_v_end, direct.summary.eps_v_end);
  EXPECT_EQ(r.summary.steps, direct.summary.steps);
  EXPECT_EQ(r.summary.steps_before_shear, direct.summary.steps_before_shear);
  EXPECT_EQ(r.summary.rebuilds, direct.summary.rebuilds);
  EXPECT_EQ(r.summary.balls, direct.summary.balls);
  EXPECT_EQ(r.summary.porosity, direct.summary.porosity);
  EXPECT_EQ(r.summary.peak_found, direct.summary.peak_found);
  EXPECT_TRUE(same_bits(r.series.time, direct.series.time));
  EXPECT_TRUE(same_bits(r.series.eps_1, direct.series.eps_1));
  EXPECT_TRUE(same_bits(r.series.eps_v, direct.series.eps_v));
  EXPECT_TRUE(same_bits(r.series.sigma_1, direct.series.sigma_1));
  EXPECT_TRUE(same_bits(r.series.sigma_3, direct.series.sigma_3));
  EXPECT_TRUE(same_bits(r.diagnostics.coordination, direct.diagnostics.coordination));
  EXPECT_GT(r.series.size(), 10u);

  EXPECT_FALSE(results[1].ok);
  EXPECT_EQ(results[1].failure.rfind("scene: ", 0), 0u) << results[1].failure;
  EXPECT_NE(results[1].failure.find("materials.ball_ball.friction"), std::string::npos)
      << results[1].failure;

  TriaxialJob snap = job;
  snap.request.snapshot_every = 5;
  EXPECT_THROW(run_triaxial_jobs(*executor, {snap}), std::invalid_argument);
}

}  // namespace
}  // namespace demcal::exp
