// The fitted point rerun with cycles to the final strain (best_point_run.hpp).
#include "demcal/cal/best_point_run.hpp"

#include <map>
#include <optional>

#include "demcal/cal/residuals.hpp"
#include "demcal/exp/triaxial_jobs.hpp"
#include "demcal/exp/triaxial_output.hpp"
#include "demcal/io/units.hpp"

namespace demcal::cal {

std::map<std::string, std::string> best_point_overrides(const CalibrationConfig& config,
                                                        const Objective& objective,
                                                        const CalibrationResult& result) {
  // The overrides the objective applied to this point (Objective::model_input).
  std::map<std::string, std::string> overrides = config.fixed;
  const ParameterSpace& space = objective.space();
  for (std::size_t i = 0; i < space.size(); ++i)
    overrides[space[i].path] = space.scene_text(i, result.best.x.at(i));
  overrides["specimen.fidelity"] = config.fidelity;
  overrides["numerics.seed"] = std::to_string(result.best.seed);
  return overrides;
}

std::string best_point_fidelity_warning(const CalibrationConfig& config,
                                        const Objective& objective,
                                        const CalibrationResult& result) {
  if (config.model != "dem" || !result.ok) return "";
  const std::map<std::string, std::string> overrides =
      best_point_overrides(config, objective, result);
  const std::string warning =
      exp::fidelity_range_warning(exp::load_scene(config.scene_file, overrides));
  if (warning.empty()) return "";
  if (result.refine.ok)
    return warning + " This calibration refined its fit at `" + result.refine.fidelity +
           "`: see that result.";
  // The check at `full`, as a command: the fitted point's overrides but its level, at the
  // target's pressures, strength only, with the shortcuts the full-scale reference sets used
  // (reports/fidelity/full_s28/).
  std::string command = "triaxial --scene '" + config.scene_file +
                        "' --fidelity full --stop-after-peak --set numerics.density_scaling=3 "
                        "--set numerics.timestep_safety=1.1 --set "
                        "numerics.generation_timestep_safety=0.8";
  for (const TestRequest& req : test_requests(objective.target(), config.weights))
    command += " --confining '" + io::format_quantity(req.sigma_3, io::Dim::Pressure) + "'";
  for (const auto& [path, value] : overrides)
    if (path != "specimen.fidelity") command += " --set '" + path + "=" + value + "'";
  return warning + " That command here: `" + command + "`";
}

std::string write_best_point_run(const std::string& dir, const CalibrationConfig& config,
                                 const Objective& objective, const CalibrationResult& result,
                                 const io::Provenance& provenance, ens::Executor& executor) {
  const std::map<std::string, std::string> overrides =
      best_point_overrides(config, objective, result);
  const exp::Scene scene = exp::load_scene(config.scene_file, overrides);

  std::vector<exp::TriaxialJob> jobs;
  for (const TestRequest& req : test_requests(objective.target(), config.weights)) {
    exp::TriaxialJob job{config.scene_file, overrides, "", std::nullopt, {}};
    job.request.sigma_3 = req.sigma_3;
    job.request.peak_estimate = req.peak_estimate;
    job.request.cycles = !scene.protocol.cycle_fractions.empty();
    job.request.stop_after_peak = false;
    jobs.push_back(std::move(job));
  }
  const std::vector<exp::TriaxialResult> results = exp::run_triaxial_jobs(executor, jobs);
  exp::write_triaxial_results(dir, scene, results, provenance);
  return exp::summary_table(results);
}

}  // namespace demcal::cal
