// Twin experiments on the fake model: parameters that made a synthetic target are recovered
// within 5 % from a start 30 % away, by Ceres and by BOBYQA (and with seed noise).
#include <gtest/gtest.h>

#include <mutex>

#include "demcal/cal/calibration.hpp"
#include "fake_setup.hpp"

using namespace demcal;
using namespace demcal::cal;

namespace {

CalibrationConfig twin_config(const std::string& method, const std::string& global, long budget) {
  CalibrationConfig c;
  c.name = "twin";
  c.model = "fake";
  c.space = test::twin_space(1.3);
  c.optimizer.method = method;
  c.optimizer.global_stage = global;
  c.optimizer.global_evaluations = 40;
  c.max_evaluations = budget;
  c.seeds = {3};
  return c;
}

ObjectiveOptions twin_options(long budget) {
  ObjectiveOptions o;
  o.max_evaluations = budget;
  o.seed = 3;
  return o;
}

BatchModel fake_model(double noise) {
  return as_batch_model(
      std::make_shared<FakeModel>(FakeModelOptions{.noise = noise, .failure = {}}));
}

CalibrationResult calibrate(const std::string& method, const std::string& global, double noise,
                            long budget) {
  const CalibrationConfig c = twin_config(method, global, budget);
  Objective obj(c.space, test::twin_target(), {}, fake_model(noise), twin_options(budget));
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

// The refine stage against a known truth: the fake model at "calib" carries a systematic
// phi error of -1.5 deg (a stand-in for a reduced level's bias), at "standard" none, and the
// target is the truth at "standard". The fit at calib then lands off the truth (mu too high,
// to make up the missing phi); refined at standard with the fit's Jacobian, it must come back
// to the truth within 1 %, in at most 4 evaluations (the start and one a step), none of them
// counted against the budget. Reference: the truth the target was made from.
TEST(TwinExperiment, RefineAtALargerLevelRemovesTheSmallerLevelsBias) {
  CalibrationConfig c = twin_config("ceres", "none", 80);
  c.fidelity = "calib";
  ObjectiveOptions o = twin_options(80);
  o.fidelity = "calib";
  auto fake = std::make_shared<FakeModel>(
      FakeModelOptions{.noise = 0.0, .failure = {}, .delay_seconds = 0.0,
                       .phi_bias_deg = {{"calib", -1.5}}});
  Objective obj(c.space, test::twin_target(), {}, as_batch_model(fake), o);
  const CalibrationResult fit = run_calibration(obj, c);
  ASSERT_TRUE(fit.ok);
  const Point t = test::truth();
  EXPECT_GT(fit.best.x[0] / t[0], 1.03) << "the bias should move the fit's mu off the truth";
  const long asked = obj.points_asked();
  Jacobian jac = unit_jacobian(obj, fit.best.x, c.optimizer.fd_step, "uncertainty", false);
  const RefineResult r = run_refine_stage(obj, fit.best.x, jac, "standard", 3);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.best.fidelity, "standard");
  EXPECT_LT(r.best.objective, 1e-3 * r.start.objective) << r.message;
  for (std::size_t i = 0; i < t.size(); ++i)
    EXPECT_NEAR(r.best.x[i] / t[i], 1.0, 0.01) << "parameter " << i << ", " << r.message;
  EXPECT_LE(r.evaluations, 4);
  EXPECT_EQ(obj.points_asked(), asked);
  // The same through the config: run_calibration refines when refine_fidelity is set.
  c.refine_fidelity = "standard";
  Objective obj2(c.space, test::twin_target(), {}, as_batch_model(fake), o);
  const CalibrationResult both = run_calibration(obj2, c);
  ASSERT_TRUE(both.refine.ok);
  EXPECT_EQ(both.refine.best.x, r.best.x);
}

// Reference: the trust-region method's own accounting. A trial step needs the objective at
// one point; only an accepted step needs the Jacobian there (its 2n perturbed points, the
// centre being cached). So after the Jacobian at the start, every batch the model sees holds 1
// or 2n new points. Ceres' projected line search on bounded problems (disabled in the Ceres
// stage) asked for the gradient at each trial step: a batch of 2n + 1 every time.
TEST(TwinExperiment, CeresTrialStepsCostOneEvaluationEach) {
  const CalibrationConfig c = twin_config("ceres", "none", 200);
  const BatchModel inner = fake_model(0.002);
  std::mutex m;
  std::vector<std::size_t> sizes;
  const BatchModel recording = [&](const std::vector<ModelInput>& in) {
    {
      std::lock_guard<std::mutex> lock(m);
      sizes.push_back(in.size());
    }
    return inner(in);
  };
  Objective obj(c.space, test::twin_target(), {}, recording, twin_options(200));
  const CalibrationResult r = run_calibration(obj, c);
  ASSERT_TRUE(r.ok);
  const std::size_t n = c.space.size();
  std::size_t full = 0, single = 0, jacobians = 0;
  std::string all;
  for (std::size_t s : sizes) {
    all += std::to_string(s) + " ";
    full += s == 2 * n + 1;
    single += s == 1;
    jacobians += s == 2 * n;
    EXPECT_TRUE(s == 1 || s == 2 * n || s == 2 * n + 1) << "batch of " << s;
  }
  EXPECT_LE(full, 1u) << "batches: " << all;  // the Jacobian at the start only
  EXPECT_GE(single, jacobians) << "batches: " << all;  // each accepted step was tried alone first
  EXPECT_GT(jacobians, 0u) << "batches: " << all;
  std::printf("ceres on the twin: %zu trial points, %zu Jacobians after the start's\n", single,
              jacobians);
}
