// A calibration config of configs/calibrations/: scene, target, free parameters, residual
// weights, optimizer and its options, fidelity, seeds and budget, parsed and validated with
// every problem reported at once by YAML path.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

#include "demcal/cal/parameter_space.hpp"
#include "demcal/cal/residuals.hpp"

namespace demcal::cal {

// Optimizer choice and options. Documented defaults; check with validate() messages in parse.
struct OptimizerOptions {
  std::string method = "ceres";       // ceres | bobyqa | sbplx | crs2 | direct_l
  std::string global_stage = "none";  // none | crs2 | direct_l: a first global stage
  long global_evaluations = 30;       // budget of the global stage (points)
  double fd_step = 0.02;              // Ceres central-difference step, unit-cube units
  long max_iterations = 50;           // Ceres iterations
  double function_tolerance = 1e-6;   // Ceres relative cost change to stop
  double parameter_tolerance = 1e-5;  // Ceres relative step to stop
  // Ceres stops when a step is rejected that its model had promised less than this fraction
  // of the objective, and the objective rose by more than ten times the promise: the gain is
  // below the objective's noise (noise_floor_reached, optimizer_stage.hpp). 0: off.
  double predicted_tolerance = 1e-2;
  double xtol = 1e-4;                 // NLopt absolute x tolerance, unit-cube units
  double initial_step = 0.1;          // NLopt initial step, unit-cube units
};

std::vector<std::string> optimizer_methods();     // the allowed `method` values

struct CalibrationConfig {
  std::string name;
  std::string scene_file;     // resolved path
  std::string target;         // target name (configs/targets/<name>.yaml) or file
  std::string model = "dem";  // dem | fake (the analytic stand-in, for twin experiments)
  double fake_noise = 0.0;    // relative noise of the fake model
  double fake_delay = 0.0;    // s, wall time of one fake evaluation (kill-and-resume test)
  std::string fidelity = "ci";
  std::vector<long> seeds{1};  // the first is fitted; the others give the seed spread
  ParameterSpace space;
  // Scene values the calibration sets but does not fit (scene path -> YAML scalar text).
  std::map<std::string, std::string> fixed;
  ResidualWeights weights;
  OptimizerOptions optimizer;
  double penalty = 1e3;
  long max_evaluations = 100;
  double max_wall_seconds = 3600;
  // The refine stage (calibration.hpp, run_refine_stage): after the fit, Gauss-Newton steps
  // with the fit's Jacobian on the residuals at this larger level; empty: none.
  std::string refine_fidelity;
  int refine_iterations = 3;
  std::string source_yaml;
};

// Whether fidelity level a is larger than b (exp::fidelity_names() runs from small to large).
bool larger_level(const std::string& a, const std::string& b);

// Parses a config document. Relative scene paths are taken against `config_root` (configs/).
// When the scene file exists, every parameter path is checked to name a scalar in it.
CalibrationConfig parse_calibration_config(const YAML::Node& document,
                                           const std::string& source_name,
                                           const std::string& config_root);
CalibrationConfig load_calibration_config(const std::string& file, const std::string& config_root);

}  // namespace demcal::cal
