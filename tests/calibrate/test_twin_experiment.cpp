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

// The main job's two parameters (ball friction, bond modulus on a log scale 0.05-5 MPa),
// starting where it starts, with its finite-difference step and iteration cap.
static CalibrationConfig main_job_shaped_config(long budget) {
  CalibrationConfig c = twin_config("ceres", "none", budget);
  c.space = ParameterSpace(std::vector<Parameter>{
      {"materials.ball_ball.friction", "mu", io::Dim::Dimensionless, 0.1, 1.0, 0.5, Scale::linear},
      {"materials.ball_ball.bond.effective_modulus", "Eb", io::Dim::Pressure, 0.05e6, 5e6,
       0.35e6, Scale::log}});
  c.optimizer.fd_step = 0.05;
  c.optimizer.max_iterations = 8;
  return c;
}

// Every point a model was run at, in the two parameters of main_job_shaped_config.
struct RunRecord {
  std::mutex m;
  std::vector<Point> runs;
  // How many runs were within 1e-12 (relative) of x in both parameters.
  std::size_t near(const Point& x) {
    std::lock_guard<std::mutex> lock(m);
    std::size_t n = 0;
    for (const Point& r : runs)
      n += std::abs(r[0] / x[0] - 1) < 1e-12 && std::abs(r[1] / x[1] - 1) < 1e-12;
    return n;
  }
};

// The fake model with seed noise, recording into `record` every point it runs.
static BatchModel recording_model(const ParameterSpace& space, double noise, RunRecord& record) {
  const BatchModel inner = fake_model(noise);
  return [inner, &space, &record](const std::vector<ModelInput>& in) {
    {
      std::lock_guard<std::mutex> lock(record.m);
      for (const auto& i : in)
        record.runs.push_back({i.values.at(space[0].path), i.values.at(space[1].path)});
    }
    return inner(in);
  };
}

// Ceres stops at the objective's noise floor (ceres_stage.cpp): the first rejected step after an
// accepted one, promised under 1 % of the objective and overturned by more than 10x that,
// ends the solve. Shaped like the main job, with a twin target that has a misfit no parameters
// remove (q_f at 0.8 MPa 10 % high, 5 uncertainties), as a measured target has, and seed
// noise 0.002. Reference: the same run with the rule off (predicted_tolerance 0), which
// rejects more trial steps until the iteration cap and ends at the same best point. (Over
// noise 0.002-0.01, misfits 0-20 % and steps 0.02-0.05 the rule fired in 5 of 18 runs; in one
// of them, noise 0.005, misfit 10 %, step 0.05, the fit ended 2 % higher in objective than
// with the rule off: 21.17 against 20.71.)
TEST(TwinExperiment, CeresStopsAtTheNoiseFloor) {
  Target target = test::twin_target();
  target.tests[2].q_f->value *= 1.1;
  const auto run = [&](double tolerance) {
    CalibrationConfig c = main_job_shaped_config(120);
    c.optimizer.predicted_tolerance = tolerance;
    Objective obj(c.space, target, {}, fake_model(0.002), twin_options(120));
    return run_calibration(obj, c);
  };
  const CalibrationResult on = run(1e-2), off = run(0);
  ASSERT_EQ(on.stages.size(), 1u);
  ASSERT_EQ(off.stages.size(), 1u);
  EXPECT_NE(on.stages[0].message.find("stopped at the noise floor"), std::string::npos)
      << on.stages[0].message;
  EXPECT_EQ(off.stages[0].message.find("noise floor"), std::string::npos) << off.stages[0].message;
  EXPECT_LT(on.stages[0].points, off.stages[0].points)
      << on.stages[0].message << " | " << off.stages[0].message;
  EXPECT_EQ(on.chi2, off.chi2);
  EXPECT_EQ(on.best.x, off.best.x);
  std::printf("noise floor stop: %ld points (objective %.5g), without it %ld (%.5g)\n",
              on.stages[0].points, on.chi2, off.stages[0].points, off.chi2);
}

// The start is evaluated where the stages first ask for it (through the unit cube), so it is
// one evaluation, not two that differ in their last bits. The main job's bond modulus (log
// scale 0.05-5 MPa, start 0.35 MPa) is a start the round trip changes.
TEST(TwinExperiment, TheStartIsOneEvaluation) {
  const CalibrationConfig c = main_job_shaped_config(60);
  const Point start = c.space.start();
  ASSERT_NE(c.space.from_unit(c.space.to_unit(start))[1], start[1])
      << "the round trip keeps this start's bits: the test would show nothing";
  RunRecord record;
  Objective obj(c.space, test::twin_target(), {}, recording_model(c.space, 0.002, record),
                twin_options(60));
  ASSERT_TRUE(run_calibration(obj, c).ok);
  const std::size_t at_start = record.near(start);
  EXPECT_EQ(at_start, 1u) << "the start was run " << at_start << " times";
}

// A global stage hands its best point to Ceres at unit coordinates that map back to its bits
// (ParameterSpace::to_unit_exact), so Ceres' first point is that evaluation, from the cache,
// not a second run a few ulps away (as it was until session 27). Reference: the count of model
// runs within 1e-12 of the hand-off point.
TEST(TwinExperiment, TheGlobalStagesBestIsOneEvaluation) {
  CalibrationConfig c = main_job_shaped_config(80);
  // A start away from the twin's truth, so that the global stage finds a better point.
  c.space = ParameterSpace(std::vector<Parameter>{
      {c.space[0].path, "mu", io::Dim::Dimensionless, 0.1, 1.0, 0.9, Scale::linear},
      {c.space[1].path, "Eb", io::Dim::Pressure, 0.05e6, 5e6, 3e6, Scale::log}});
  c.optimizer.global_stage = "direct_l";
  c.optimizer.global_evaluations = 20;
  RunRecord record;
  Objective obj(c.space, test::twin_target(), {}, recording_model(c.space, 0.002, record),
                twin_options(80));
  // The hand-off point: the best evaluation of the start and the global stage.
  Point best;
  double best_objective = 0;
  obj.set_observer([&](const Evaluation& e, bool) {
    if ((e.stage == "start" || e.stage == "direct_l") && e.ok &&
        (best.empty() || e.objective < best_objective))
      best = e.x, best_objective = e.objective;
  });
  const CalibrationResult r = run_calibration(obj, c);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.stages.size(), 2u);
  ASSERT_FALSE(best.empty());
  const Point handoff = best;
  ASSERT_NE(c.space.from_unit(c.space.to_unit(handoff)), handoff)
      << "the plain round trip keeps the hand-off point's bits: the test would show nothing";
  const std::size_t near = record.near(handoff);
  EXPECT_EQ(near, 1u) << "the global stage's best point was run " << near << " times";
  // And Ceres started there: its first Jacobian's stencil (jacobian.cpp) around the hand-off.
  ASSERT_NE(handoff, c.space.from_unit(c.space.to_unit(c.space.start())))
      << "the global stage found nothing better than the start: the test would show nothing";
  std::vector<double> up = c.space.to_unit(handoff);
  up[0] = std::min(1.0, up[0] + c.optimizer.fd_step);
  const Point stencil = c.space.from_unit(up);
  EXPECT_EQ(record.near(stencil), 1u) << "Ceres did not start at the global stage's best point";
}

// The noise-floor rule on the steps it was made for (Ceres' IterationSummary values, printed
// from the runs of session 26). Reference: what the later path of each run found.
TEST(NoiseFloor, StopsOnANoiseStepAndNotOnAMissedPromise) {
  // The main job's step after its last Jacobian: promised 0.22 % of the cost 0.0695, raised it
  // by 113 %. The five steps that followed it were all rejected too.
  const RejectedStep main_job{.cost = 0.0694507, .cost_change = -0.0786184,
                              .relative_decrease = -514.0};
  const std::string why = noise_floor_reached(main_job, 1e-2);
  EXPECT_NE(why.find("promised 0.22 % of the objective changed it by +113 %"), std::string::npos)
      << why;
  // fast_G's step at cost 13.89: promised 0.81 %, raised it by 1.4 %. Its path went on from
  // objective 27.8 to 20.7, so this is a missed promise, not noise.
  EXPECT_EQ(noise_floor_reached({.cost = 13.8888, .cost_change = -0.1944,
                                 .relative_decrease = -0.1944 / 0.1129},
                                1e-2),
            "");
  // A large promise (an overshoot far from the optimum) goes on, however far it missed.
  EXPECT_EQ(noise_floor_reached({.cost = 10.0, .cost_change = -50.0,
                                 .relative_decrease = -50.0 / 2.0},
                                1e-2),
            "");
  // A small promise (0.5 %) met by a small decrease that Ceres still rejected goes on: the
  // objective did not rise.
  EXPECT_EQ(noise_floor_reached({.cost = 1.0, .cost_change = 1e-6,
                                 .relative_decrease = 1e-6 / 5e-3},
                                1e-2),
            "");
  // The main job's step goes on if its trial point failed (a penalty is a rise, not noise), if
  // it is not the first rejection since an accepted step (the trust region shrank the promise),
  // or with the rule off.
  RejectedStep failed = main_job;
  failed.trial_ok = false;
  EXPECT_EQ(noise_floor_reached(failed, 1e-2), "");
  RejectedStep second = main_job;
  second.first_since_accepted = false;
  EXPECT_EQ(noise_floor_reached(second, 1e-2), "");
  EXPECT_EQ(noise_floor_reached(main_job, 0), "");
}
