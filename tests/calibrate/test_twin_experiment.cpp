// Twin experiments on the fake model: parameters that made a synthetic target are recovered
// within 5 % from a start 30 % away, by Ceres and by BOBYQA (and with seed noise).
#include <gtest/gtest.h>

#include "demcal/cal/calibration.hpp"
#include "fake_setup.hpp"

using namespace demcal;
using namespace demcal::cal;

namespace {

CalibrationResult calibrate(const std::string& method, const std::string& global, double noise,
                            long budget) {
  CalibrationConfig c;
  c.name = "twin";
  c.model = "fake";
  c.space = test::twin_space(1.3);
  c.optimizer.method = method;
  c.optimizer.global_stage = global;
  c.optimizer.global_evaluations = 40;
  c.max_evaluations = budget;
  c.seeds = {3};
  ObjectiveOptions o;
  o.max_evaluations = budget;
  o.seed = 3;
  Objective obj(
      c.space, test::twin_target(), {},
      as_batch_model(std::make_shared<FakeModel>(FakeModelOptions{.noise = noise, .failure = {}})),
      o);
  return run_calibration(obj, c);
}

void expect_recovered(const CalibrationResult& r, double tol, const std::string& what) {
  ASSERT_TRUE(r.ok) << what;
  std::string stages;
  for (const auto& s : r.stages)
    stages += s.method + " " + std::to_string(s.points) + " " + s.message + "; ";
  const Point t = test::truth();
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!r.parameters[i].identifiable) continue;
    EXPECT_NEAR(r.best.x[i] / t[i], 1.0, tol)
        << what << " parameter " << r.parameters[i].name << " stages " << stages;
  }
  EXPECT_TRUE(r.non_identifiable.empty()) << what;
}

}  // namespace

TEST(TwinExperiment, CeresRecoversTheTruthFrom30PercentAway) {
  expect_recovered(calibrate("ceres", "none", 0.0, 200), 0.05, "ceres");
}

TEST(TwinExperiment, BobyqaRecoversTheTruthFrom30PercentAway) {
  expect_recovered(calibrate("bobyqa", "none", 0.0, 300), 0.05, "bobyqa");
}

TEST(TwinExperiment, CeresRecoversTheTruthWithSeedNoise) {
  expect_recovered(calibrate("ceres", "none", 0.002, 200), 0.05, "ceres+noise");
}

TEST(TwinExperiment, GlobalStageThenBobyqa) {
  expect_recovered(calibrate("bobyqa", "crs2", 0.0, 300), 0.05, "crs2+bobyqa");
}
