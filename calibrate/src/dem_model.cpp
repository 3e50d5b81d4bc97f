// The DEM BatchModel (dem_model.hpp): scene overrides, one executor job per triaxial test
// (exp/triaxial_jobs.hpp, which also reuses specimens), the macro analysis on the root.
#include "demcal/cal/dem_model.hpp"

#include <chrono>
#include <cmath>

#include "demcal/exp/analysis/elastic_moduli.hpp"
#include "demcal/exp/analysis/failure_point.hpp"
#include "demcal/exp/analysis/loading_path.hpp"
#include "demcal/exp/scene.hpp"
#include "demcal/exp/triaxial_jobs.hpp"

namespace demcal::cal {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

TestOutcome analyse(const exp::TriaxialResult& run, const TestRequest& req) {
  TestOutcome t;
  t.sigma_3 = req.sigma_3;
  t.ok = run.ok;
  t.failure = run.failure;
  t.wall_seconds = run.summary.wall_seconds;
  if (!run.ok) return t;
  const auto& s = run.series;
  const auto failure = exp::analysis::find_failure(s);
  t.q_f = failure.q_f;
  t.eps_1_f = failure.eps_1_f;
  t.eps_v_end = s.size() ? s.eps_v.back() : kNaN;
  if (req.cycles) {
    double sum = 0;
    int n = 0;
    for (const auto& m : exp::analysis::loop_moduli(s)) {
      if (std::isfinite(m.G) && m.G > 0) {
        sum += m.G;
        ++n;
      }
    }
    t.G = n ? sum / n : kNaN;
  }
  if (req.want_series) {
    const auto path = exp::analysis::monotonic_indices(s);
    for (std::size_t i : path) {
      if (!t.eps_1.empty() && !(s.eps_1[i] > t.eps_1.back())) continue;
      t.eps_1.push_back(s.eps_1[i]);
      t.q.push_back(s.sigma_1[i] - s.sigma_3[i]);
      t.eps_v.push_back(s.eps_v[i]);
    }
  }
  return t;
}

struct DemModel {
  DemModelOptions options;
  ens::Executor* executor = nullptr;
  std::unique_ptr<ens::Executor> own;  // when made without an executor

  std::vector<MacroResult> operator()(const std::vector<ModelInput>& inputs) {
    const auto t0 = Clock::now();
    std::vector<MacroResult> out(inputs.size());
    std::vector<exp::TriaxialJob> jobs;
    struct Slot {
      std::size_t input, test;
    };
    std::vector<Slot> slots;
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      const ModelInput& in = inputs[k];
      out[k].tests.resize(in.tests.size());
      for (std::size_t j = 0; j < in.tests.size(); ++j)
        out[k].tests[j].sigma_3 = in.tests[j].sigma_3;
      try {
        // Checked here so that a bad override costs no job and no DEM run.
        exp::load_scene(options.scene_file, in.overrides);
        exp::fidelity_level(in.fidelity);
      } catch (const std::exception& e) {
        for (auto& t : out[k].tests) t.failure = std::string("scene: ") + e.what();
        continue;
      }
      out[k].dem_runs = static_cast<int>(in.tests.size());
      for (std::size_t j = 0; j < in.tests.size(); ++j) {
        exp::TriaxialJob job{options.scene_file, in.overrides, in.fidelity, in.seed, {}};
        job.request.sigma_3 = in.tests[j].sigma_3;
        job.request.cycles = in.tests[j].cycles;
        job.request.peak_estimate = in.tests[j].peak_estimate;
        job.request.stop_after_peak = in.tests[j].stop_after_peak;
        job.request.progress = options.progress;
        jobs.push_back(std::move(job));
        slots.push_back({k, j});
      }
    }
    const std::vector<exp::TriaxialResult> runs = exp::run_triaxial_jobs(*executor, jobs);
    for (std::size_t m = 0; m < slots.size(); ++m) {
      const auto [k, j] = slots[m];
      out[k].tests[j] = analyse(runs[m], inputs[k].tests[j]);
    }
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      finish_macro(out[k]);
      out[k].wall_seconds = seconds_since(t0) / double(inputs.size());
    }
    return out;
  }
};

}  // namespace

void add_dem_jobs(ens::Executor& executor) {
  exp::add_triaxial_jobs(executor);
}

BatchModel make_dem_model(const DemModelOptions& options, ens::Executor& executor) {
  add_dem_jobs(executor);
  auto model = std::make_shared<DemModel>();
  model->options = options;
  model->executor = &executor;
  return [model](const std::vector<ModelInput>& inputs) { return (*model)(inputs); };
}

BatchModel make_dem_model(const DemModelOptions& options) {
  auto model = std::make_shared<DemModel>();
  model->options = options;
  model->own = ens::make_executor(
      {.choice = ens::ExecutorOptions::Choice::threads, .threads = options.threads});
  add_dem_jobs(*model->own);
  model->executor = model->own.get();
  return [model](const std::vector<ModelInput>& inputs) { return (*model)(inputs); };
}

bool dem_model_available() {
  return true;
}

}  // namespace demcal::cal
