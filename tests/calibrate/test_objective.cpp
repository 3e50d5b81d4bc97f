// Objective: cache identity, batching, failed runs penalised and logged, log round trip and
// resume without repeated evaluations, bounds never left.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "demcal/cal/calibration.hpp"
#include "demcal/dem/errors.hpp"
#include "fake_setup.hpp"

using namespace demcal;
using namespace demcal::cal;

namespace {

std::string temp_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("demcal_cal_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

ObjectiveOptions options(long budget) {
  ObjectiveOptions o;
  o.max_evaluations = budget;
  o.seed = 7;
  return o;
}

CalibrationConfig config(const std::string& method, long budget) {
  CalibrationConfig c;
  c.name = "test";
  c.model = "fake";
  c.space = test::twin_space();
  c.optimizer.method = method;
  c.max_evaluations = budget;
  c.seeds = {7};
  return c;
}

LogHeader header(const Objective& o) {
  LogHeader h;
  h.target = o.target().name;
  for (const auto& p : o.space().parameters()) h.parameter_paths.push_back(p.path);
  h.residual_names = o.residual_names();
  h.n_tests = o.target().tests.size();
  return h;
}

// Runs calibration `c` on the fake model with its log at dir/log.h5, resuming from that log
// when it exists, as calibrate does. *calls: the model's runs. Returns the result and the
// number of evaluations the log then holds.
std::pair<CalibrationResult, std::size_t> run_with_log(const std::string& dir,
                                                       const CalibrationConfig& c, long budget,
                                                       long* calls) {
  auto fake = std::make_shared<FakeModel>(FakeModelOptions{.noise = 0.002, .failure = {}});
  Objective obj(c.space, test::twin_target(), {}, as_batch_model(fake), options(budget));
  const std::string path = dir + "/log.h5";
  auto log = std::make_shared<EvaluationLog>(path, header(obj));
  if (std::filesystem::exists(path)) {
    const auto previous = read_evaluation_log(path, header(obj));
    log->append(previous);
    obj.prefill(previous);
  }
  obj.set_log(log);
  CalibrationResult res = run_calibration(obj, c);
  *calls = fake->calls();
  return {std::move(res), log->evaluations().size()};
}

}  // namespace

TEST(Objective, CacheReturnsIdenticalValues) {
  auto fake = std::make_shared<FakeModel>(FakeModelOptions{.noise = 0.01, .failure = {}});
  Objective obj(test::twin_space(), test::twin_target(), {}, as_batch_model(fake), options(100));
  const Point x{0.42, 2.5e8, 0.3e6, 0.21};
  const Evaluation a = obj.evaluate(x, "t");
  const Evaluation b = obj.evaluate(x, "t");
  EXPECT_EQ(fake->calls(), 1);
  ASSERT_EQ(a.residuals.size(), b.residuals.size());
  for (std::size_t i = 0; i < a.residuals.size(); ++i) EXPECT_EQ(a.residuals[i], b.residuals[i]);
  // A different seed is a different evaluation with different noise.
  const Evaluation c = obj.evaluate_at_seed(x, 8, "t");
  EXPECT_EQ(fake->calls(), 2);
  EXPECT_NE(c.residuals[0], a.residuals[0]);
  // A fresh model gives bitwise the same value (the noise is seeded).
  Objective again(
      test::twin_space(), test::twin_target(), {},
      as_batch_model(std::make_shared<FakeModel>(FakeModelOptions{.noise = 0.01, .failure = {}})),
      options(100));
  EXPECT_EQ(again.evaluate(x, "t").objective, a.objective);
}

TEST(Objective, JacobianPointsRunAsOneBatch) {
  auto fake = std::make_shared<FakeModel>();
  Objective obj(test::twin_space(), test::twin_target(), {}, as_batch_model(fake), options(100));
  unit_jacobian(obj, test::twin_space().start(), 0.02, "t", true);
  EXPECT_EQ(fake->batches(), 1);
  EXPECT_EQ(fake->calls(), 9);  // centre + 2 per parameter
}

// The seed spread's points go to the model as one batch (so the executor spreads them) and
// give what one-at-a-time evaluation gives (the reference: evaluate_at_seed on a fresh
// objective), in seed order.
TEST(Objective, SeedsRunAsOneBatchLikeOneAtATime) {
  const FakeModelOptions fo{.noise = 0.01, .failure = {}};
  auto fake = std::make_shared<FakeModel>(fo);
  Objective obj(test::twin_space(), test::twin_target(), {}, as_batch_model(fake), options(100));
  Objective single(test::twin_space(), test::twin_target(), {},
                   as_batch_model(std::make_shared<FakeModel>(fo)), options(100));
  const Point x{0.42, 2.5e8, 0.3e6, 0.21};
  const std::vector<long> seeds{3, 9, 4};
  const auto batch = obj.evaluate_at_seeds(x, seeds, "seed_spread");
  EXPECT_EQ(fake->batches(), 1);
  EXPECT_EQ(fake->calls(), 3);
  EXPECT_EQ(obj.points_asked(), 0);  // not counted against the budget
  ASSERT_EQ(batch.size(), seeds.size());
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    const Evaluation one = single.evaluate_at_seed(x, seeds[k], "seed_spread");
    EXPECT_EQ(batch[k].seed, seeds[k]);
    EXPECT_EQ(batch[k].index, static_cast<long>(k));
    EXPECT_EQ(batch[k].residuals, one.residuals);
    EXPECT_EQ(batch[k].objective, one.objective);
  }
}

TEST(Objective, FailedRunIsRecordedPenalisedAndTheOptimizerGoesOn) {
  // Friction above 0.6 is "unstable": those runs fail, the optimizer must still find the truth.
  FakeModelOptions fo;
  fo.failure = [](const ModelInput& in) -> std::string {
    return in.values.at("materials.ball_ball.friction") > 0.6 ? "overlap beyond 5 % of radius" : "";
  };
  auto fake = std::make_shared<FakeModel>(fo);
  Objective obj(test::twin_space(), test::twin_target(), {}, as_batch_model(fake), options(300));
  const std::string dir = temp_dir("failure");
  auto log = std::make_shared<EvaluationLog>(dir + "/log.h5", header(obj));
  obj.set_log(log);
  const Evaluation bad = obj.evaluate({0.9, 2e8, 0.35e6, 0.2}, "probe");
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.failure.find("overlap"), std::string::npos);
  for (double r : bad.residuals) {
    EXPECT_TRUE(std::isfinite(r));
    EXPECT_EQ(r, obj.options().penalty);
  }
  const CalibrationResult res = run_calibration(obj, config("bobyqa", 300));
  ASSERT_TRUE(res.ok);
  EXPECT_NEAR(res.best.x[0], 0.5, 0.025);
  const auto logged = read_evaluation_log(dir + "/log.h5", header(obj));
  bool found_failure = false;
  for (const auto& e : logged)
    if (!e.ok && e.failure.find("overlap") != std::string::npos) found_failure = true;
  EXPECT_TRUE(found_failure);
}

// A model that throws the engine's DemError (as a DEM run does when a guard stops it) must not
// end the calibration: the batch is logged as failed with the DemError's message, penalised,
// and the optimizer goes on to the truth. Reference: the fake model's known truth (mu 0.5).
TEST(Objective, ThrownDemErrorIsLoggedAsFailedWithItsReason) {
  auto fake = std::make_shared<FakeModel>(FakeModelOptions{.noise = 0.0, .failure = {}});
  long thrown = 0;
  BatchModel model = [&](const std::vector<ModelInput>& inputs) {
    for (const auto& in : inputs)
      if (in.values.at("materials.ball_ball.friction") > 0.6) {
        ++thrown;
        throw dem::DemError(dem::DemError::Kind::NonFinite,
                            "non-finite velocity of body 12 at step 345 (stage shearing)");
      }
    return (*fake)(inputs);
  };
  Objective obj(test::twin_space(), test::twin_target(), {}, model, options(300));
  const std::string dir = temp_dir("thrown");
  auto log = std::make_shared<EvaluationLog>(dir + "/log.h5", header(obj));
  obj.set_log(log);
  const Evaluation bad = obj.evaluate({0.9, 2e8, 0.35e6, 0.2}, "probe");
  EXPECT_FALSE(bad.ok);
  EXPECT_EQ(bad.failure,
            "the model failed: non-finite velocity of body 12 at step 345 (stage shearing)");
  ASSERT_EQ(bad.macro.tests.size(), 5u);
  EXPECT_EQ(bad.macro.tests[2].failure, bad.failure);
  ASSERT_FALSE(bad.residuals.empty());
  for (double r : bad.residuals) EXPECT_EQ(r, obj.options().penalty);

  const CalibrationResult res = run_calibration(obj, config("bobyqa", 300));
  ASSERT_TRUE(res.ok);
  EXPECT_NEAR(res.best.x[0], 0.5, 0.025);
  EXPECT_GE(thrown, 1);
  // Read back from the file: the failed evaluation is there, with its reason and penalty.
  const auto logged = read_evaluation_log(dir + "/log.h5", header(obj));
  ASSERT_FALSE(logged.empty());
  EXPECT_FALSE(logged.front().ok);
  EXPECT_EQ(logged.front().failure, bad.failure);
  EXPECT_EQ(logged.front().objective, bad.objective);
  EXPECT_EQ(logged.front().macro.tests[0].failure, bad.failure);
}

// Each point of a batch is on disk as soon as the model has finished it, before the batch
// returns: what a SIGKILL in the middle of a long DEM batch would leave. Reference: the log
// read back from the file inside the model, after its second of five points.
TEST(Objective, EachPointOfABatchIsLoggedAsItFinishes) {
  auto fake = std::make_shared<FakeModel>(FakeModelOptions{.noise = 0.0, .failure = {}});
  const std::string dir = temp_dir("per_point");
  std::size_t on_disk_after_two = 0;
  std::shared_ptr<EvaluationLog> log;
  LogHeader h;
  BatchModel model = [&](const std::vector<ModelInput>& inputs) {
    std::vector<MacroResult> out;
    for (std::size_t m = 0; m < inputs.size(); ++m) {
      out.push_back(fake->evaluate(inputs[m]));
      inputs[m].on_done(out.back());
      if (m == 1) on_disk_after_two = read_evaluation_log(dir + "/log.h5", h).size();
    }
    return out;
  };
  Objective obj(test::twin_space(), test::twin_target(), {}, model, options(100));
  h = header(obj);
  log = std::make_shared<EvaluationLog>(dir + "/log.h5", h);
  obj.set_log(log);
  const Point x = test::truth();
  std::vector<Point> batch;
  for (int k = 0; k < 5; ++k) {
    Point p = x;
    p[0] += 0.01 * k;
    batch.push_back(p);
  }
  const auto evals = obj.evaluate_batch(batch, "ceres");
  EXPECT_EQ(on_disk_after_two, 2u);
  const auto logged = read_evaluation_log(dir + "/log.h5", h);
  ASSERT_EQ(logged.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(evals[k].index, static_cast<long>(k));  // indices in asking order
    EXPECT_EQ(logged[k].objective, evals[k].objective);
  }
}

TEST(Objective, BoundsAreNeverLeft) {
  for (const char* method : {"ceres", "bobyqa", "sbplx", "crs2", "direct_l"}) {
    const ParameterSpace space = test::twin_space();
    FakeModelOptions fo;
    fo.failure = [&space](const ModelInput& in) -> std::string {
      for (const auto& p : space.parameters()) {
        const double v = in.values.at(p.path);
        if (v < p.lower || v > p.upper) ADD_FAILURE() << p.path << " = " << v << " out of bounds";
      }
      return "";
    };
    // A target far outside what the bounds allow pushes every optimizer against them.
    Target target = test::twin_target();
    for (auto& t : target.tests) t.q_f->value *= 3;
    Objective obj(space, target, {}, as_batch_model(std::make_shared<FakeModel>(fo)), options(80));
    const auto res = run_calibration(obj, config(method, 80));
    ASSERT_TRUE(res.ok) << method;
    for (std::size_t i = 0; i < space.size(); ++i) {
      EXPECT_GE(res.best.x[i], space[i].lower) << method;
      EXPECT_LE(res.best.x[i], space[i].upper) << method;
    }
  }
}

TEST(Objective, KillAndRestartResumesWithoutRepeatingEvaluations) {
  for (const char* method : {"ceres", "bobyqa"}) {
    const std::string dir = temp_dir(std::string("resume_") + method);
    const auto run = [&](long budget, long* calls) {
      return run_with_log(dir, config(method, budget), budget, calls);
    };
    long calls_short = 0, calls_resumed = 0, calls_full = 0;
    const auto [short_res, logged_short] = run(12, &calls_short);
    const auto [resumed, logged_resumed] = run(60, &calls_resumed);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const auto [full, logged_full] = run(60, &calls_full);
    // Every model call is logged once: the resumed run recomputes nothing the short one did,
    // and follows the uninterrupted run's path (its extra points are the short run's final
    // uncertainty Jacobian, reused rather than repeated).
    EXPECT_EQ(calls_short + calls_resumed, static_cast<long>(logged_resumed)) << method;
    EXPECT_LE(calls_resumed, calls_full) << method;
    EXPECT_EQ(calls_full, static_cast<long>(logged_full)) << method;
    EXPECT_EQ(resumed.best.objective, full.best.objective) << method;
    // No key twice in the log.
    const auto ev = read_evaluation_log(
        dir + "/log.h5",
        LogHeader{"twin",
                  {"materials.ball_ball.friction", "materials.ball_ball.effective_modulus",
                   "materials.ball_ball.bond.effective_modulus", "specimen.porosity"},
                  residual_names(test::twin_target(), {}),
                  5,
                  "",
                  "",
                  "",
                  ""});
    std::set<std::string> keys;
    for (const auto& e : ev)
      EXPECT_TRUE(keys.insert(evaluation_key(e.x, e.fidelity, e.seed)).second);
  }
}

// A run resumed from its whole log replays the uninterrupted path exactly, with a global stage
// too: best() follows the points as they are asked for again, not the whole log, so the global
// stage hands the next stage the point it handed over the first time. Reference: the
// uninterrupted run; the resumed one must run the model 0 times and end at the same bits.
// (Until session 27 prefill set best() from the whole log: the hand-off was Ceres' best point,
// and the resumed run went a new way.)
TEST(Objective, AResumeFromTheWholeLogReplaysAGlobalStagesPath) {
  const std::string dir = temp_dir("resume_global");
  CalibrationConfig c = config("ceres", 80);
  c.optimizer.global_stage = "direct_l";
  c.optimizer.global_evaluations = 20;
  const auto run = [&](long* calls) { return run_with_log(dir, c, 80, calls).first; };
  long calls_first = 0, calls_resumed = 0;
  const CalibrationResult first = run(&calls_first), resumed = run(&calls_resumed);
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(first.ok);
  ASSERT_EQ(first.stages.size(), 2u);
  EXPECT_GT(calls_first, 0);
  EXPECT_EQ(calls_resumed, 0) << "the resumed run left the uninterrupted run's path";
  EXPECT_EQ(resumed.best.x, first.best.x);
  EXPECT_EQ(resumed.chi2, first.chi2);
  ASSERT_EQ(resumed.parameters.size(), first.parameters.size());
  for (std::size_t i = 0; i < first.parameters.size(); ++i)
    EXPECT_EQ(std::isnan(resumed.parameters[i].std_error)
                  ? std::isnan(first.parameters[i].std_error)
                  : resumed.parameters[i].std_error == first.parameters[i].std_error,
              true)
        << first.parameters[i].name;
  EXPECT_EQ(resumed.stages[0].points, first.stages[0].points);
  EXPECT_EQ(resumed.stages[1].points, first.stages[1].points);
}

// Reference: the header the log was written with. A log may be resumed only under the same
// version line, calibration config + target (input_yaml) and scene text (scene_yaml); each
// difference is named, the version first.
TEST(EvaluationLog, ResumeMismatchNamesWhatDiffers) {
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("demcal_resume_mismatch_" + std::to_string(::getpid())))
                              .string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/log.h5";
  LogHeader h;
  h.target = "t";
  h.parameter_paths = {"materials.ball_ball.friction"};
  h.n_tests = 0;
  h.version_line = "demcal calibrate 0.1.0 (git 0123456789ab, Release)";
  h.input_yaml = "name: c\n---\nname: t";
  h.scene_yaml = "name: scene A";
  Evaluation e;
  e.x = {0.5};
  e.fidelity = "ci";
  e.ok = true;
  EvaluationLog(path, h).append({e});

  EXPECT_EQ(log_resume_mismatch(path, h), "");
  LogHeader other = h;
  other.scene_yaml = "name: scene B";
  EXPECT_NE(log_resume_mismatch(path, other).find("another scene"), std::string::npos);
  other = h;
  other.input_yaml = "name: c\n---\nname: t2";
  EXPECT_NE(log_resume_mismatch(path, other).find("another calibration config or target"),
            std::string::npos);
  other.version_line = "demcal calibrate 0.1.0 (git ba9876543210, Release)";
  const std::string why = log_resume_mismatch(path, other);
  EXPECT_NE(why.find("written by " + h.version_line), std::string::npos) << why;
  std::filesystem::remove_all(dir);
}
