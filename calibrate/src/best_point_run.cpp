// The fitted point rerun with cycles to the final strain (best_point_run.hpp).
#include "demcal/cal/best_point_run.hpp"

#include <algorithm>
#include <atomic>
#include <map>
#include <thread>

#include "demcal/cal/residuals.hpp"
#include "demcal/exp/triaxial.hpp"
#include "demcal/exp/triaxial_output.hpp"

namespace demcal::cal {

std::string write_best_point_run(const std::string& dir, const CalibrationConfig& config,
                                 const Objective& objective, const CalibrationResult& result,
                                 const io::Provenance& provenance) {
  // The overrides the objective applied to this point (Objective::model_input).
  std::map<std::string, std::string> overrides = config.fixed;
  const ParameterSpace& space = objective.space();
  for (std::size_t i = 0; i < space.size(); ++i)
    overrides[space[i].path] = space.scene_text(i, result.best.x.at(i));
  overrides["specimen.fidelity"] = config.fidelity;
  overrides["numerics.seed"] = std::to_string(result.best.seed);
  exp::Scene scene = exp::load_scene(config.scene_file, overrides);
  scene.numerics.threads = 1;  // the tests run side by side below
  const auto specimen = exp::generate_specimen(scene);

  const std::vector<TestRequest> requests = test_requests(objective.target(), config.weights);
  std::vector<exp::TriaxialResult> results(requests.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t k; (k = next++) < requests.size();) {
      exp::TriaxialRequest r;
      r.sigma_3 = requests[k].sigma_3;
      r.peak_estimate = requests[k].peak_estimate;
      r.cycles = !scene.protocol.cycle_fractions.empty();
      r.stop_after_peak = false;
      results[k] = exp::run_triaxial(scene, r, specimen);
    }
  };
  const unsigned workers =
      std::min<std::size_t>(requests.size(), std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  exp::write_triaxial_results(dir, scene, results, provenance);
  return exp::summary_table(results);
}

}  // namespace demcal::cal
