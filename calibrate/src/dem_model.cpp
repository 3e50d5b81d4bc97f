// The DEM BatchModel (dem_model.hpp): scene overrides, specimen reuse, parallel triaxial runs.
#include "demcal/cal/dem_model.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "demcal/exp/analysis/elastic_moduli.hpp"
#include "demcal/exp/analysis/failure_point.hpp"
#include "demcal/exp/analysis/loading_path.hpp"
#include "demcal/exp/scene.hpp"
#include "demcal/exp/triaxial.hpp"

namespace demcal::cal {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

template <class F>
void parallel_for(std::size_t n, int threads, F&& f) {
  const std::size_t workers = std::min<std::size_t>(n, std::max(1, threads));
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i; (i = next++) < n;) f(i);
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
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
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<const exp::Specimen>> specimens;  // by specimen_key

  std::vector<MacroResult> operator()(const std::vector<ModelInput>& inputs) {
    const auto t0 = Clock::now();
    const int threads =
        options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
    std::vector<MacroResult> out(inputs.size());
    std::vector<std::optional<exp::Scene>> scenes(inputs.size());
    std::vector<std::string> keys(inputs.size());
    std::size_t tasks = 0;
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      const ModelInput& in = inputs[k];
      out[k].tests.resize(in.tests.size());
      for (std::size_t j = 0; j < in.tests.size(); ++j)
        out[k].tests[j].sigma_3 = in.tests[j].sigma_3;
      try {
        exp::Scene scene = exp::load_scene(options.scene_file, in.overrides);
        scene.specimen.fidelity_name = in.fidelity;
        scene.specimen.fidelity = exp::fidelity_level(in.fidelity);
        scene.numerics.seed = in.seed;
        keys[k] = exp::specimen_key(scene);
        scenes[k] = std::move(scene);
        tasks += in.tests.size();
      } catch (const std::exception& e) {
        for (auto& t : out[k].tests) t.failure = std::string("scene: ") + e.what();
      }
    }
    const int engine_threads = tasks > 1 ? 1 : threads;

    // Specimens: one generation per distinct key not generated before, in parallel.
    std::vector<std::size_t> first;  // an input for each missing key
    {
      std::lock_guard lock(mutex);
      std::map<std::string, bool> seen;
      for (std::size_t k = 0; k < inputs.size(); ++k)
        if (scenes[k] && !specimens.count(keys[k]) && !seen[keys[k]]) {
          seen[keys[k]] = true;
          first.push_back(k);
        }
    }
    std::map<std::string, std::string> generation_failure;
    parallel_for(first.size(), threads, [&](std::size_t i) {
      exp::Scene scene = *scenes[first[i]];
      scene.numerics.threads = first.size() > 1 ? 1 : threads;
      try {
        auto specimen = exp::generate_specimen(scene);
        std::lock_guard lock(mutex);
        specimens[keys[first[i]]] = std::move(specimen);
      } catch (const std::exception& e) {
        std::lock_guard lock(mutex);
        generation_failure[keys[first[i]]] = std::string("specimen generation: ") + e.what();
      }
    });

    struct Task {
      std::size_t input, test;
    };
    std::vector<Task> list;
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      if (!scenes[k]) continue;
      if (auto it = generation_failure.find(keys[k]); it != generation_failure.end()) {
        for (auto& t : out[k].tests) t.failure = it->second;
        continue;
      }
      for (std::size_t j = 0; j < inputs[k].tests.size(); ++j) list.push_back({k, j});
    }
    // Tests still running per input: the last one to finish hands the input's result on.
    std::vector<std::size_t> remaining(inputs.size(), 0);
    for (const Task& t : list) ++remaining[t.input];
    std::mutex done_mutex;
    const auto finish_input = [&](std::size_t k) {
      out[k].dem_runs = static_cast<int>(inputs[k].tests.size());
      MacroResult r = out[k];
      finish_macro(r);
      r.wall_seconds = seconds_since(t0);
      if (inputs[k].on_done) inputs[k].on_done(r);
    };
    parallel_for(list.size(), threads, [&](std::size_t i) {
      const auto [k, j] = list[i];
      exp::Scene scene = *scenes[k];
      scene.numerics.threads = engine_threads;
      const TestRequest& req = inputs[k].tests[j];
      exp::TriaxialRequest r;
      r.sigma_3 = req.sigma_3;
      r.cycles = req.cycles;
      r.peak_estimate = req.peak_estimate;
      r.stop_after_peak = req.stop_after_peak;
      r.progress = options.progress;
      std::shared_ptr<const exp::Specimen> specimen;
      {
        std::lock_guard lock(mutex);
        specimen = specimens.at(keys[k]);
      }
      try {
        out[k].tests[j] = analyse(exp::run_triaxial(scene, r, specimen), req);
      } catch (const std::exception& e) {
        out[k].tests[j].ok = false;
        out[k].tests[j].failure = e.what();
      }
      std::lock_guard lock(done_mutex);
      if (--remaining[k] == 0) finish_input(k);
    });
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      out[k].dem_runs = scenes[k] ? static_cast<int>(inputs[k].tests.size()) : 0;
      finish_macro(out[k]);
      out[k].wall_seconds = seconds_since(t0) / double(inputs.size());
    }
    std::lock_guard lock(mutex);
    if (specimens.size() > 16) specimens.clear();  // porosity sweeps would otherwise grow it
    return out;
  }
};

}  // namespace

BatchModel make_dem_model(const DemModelOptions& options) {
  auto model = std::make_shared<DemModel>();
  model->options = options;
  return [model](const std::vector<ModelInput>& inputs) { return (*model)(inputs); };
}

bool dem_model_available() {
  return true;
}

}  // namespace demcal::cal
