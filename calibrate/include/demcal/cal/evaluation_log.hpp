// The HDF5 log of a calibration: every evaluation, rewritten whole (temp file + rename) as
// each one finishes, so a kill leaves the previous complete log, and read back to resume.
// Rows are in the order the evaluations finished; `index` is the order the optimizer asked.
#pragma once

#include <string>
#include <vector>

#include "demcal/cal/evaluation.hpp"

namespace demcal::cal {

// Layout of log.h5 (readable from h5py):
//   /                   attributes: version_line, target, fidelity, n_parameters, n_tests,
//                       n_residuals, parameter_paths (";"-joined), residual_names (";"-joined)
//   /evaluations        table: index, seed, ok, counted, objective, wall_seconds, dem_runs, phi_rad,
//                       c_Pa, x_<i> (SI), then per test j: ok_<j>, sigma_3_<j>, q_f_<j>,
//                       eps_1_f_<j>, eps_v_end_<j>, G_<j>, then r_<k> per residual
//   /text/fidelity, /text/failure, /text/stage, /text/test_failure_<j>: one line per evaluation
//   /provenance         io::write_provenance of the calibrate program, with the config text
struct LogHeader {
  std::string target;
  std::vector<std::string> parameter_paths;
  std::vector<std::string> residual_names;
  std::size_t n_tests = 0;
  std::string version_line;
  std::string input_yaml;  // the calibration config, "\n---\n", the target
  std::string scene_yaml;  // the scene file's text (DEM model; empty for the fake model)
  std::string command_line;
};

// Why the log at `path` may not be resumed by a run with `expected`'s header, or "" when it
// may: a log written by another build (version line) or from other inputs (the calibration
// config and the target, header.input_yaml; the scene, header.scene_yaml). Its evaluations need
// not hold for this build or these inputs, so the caller sets the log aside instead.
std::string log_resume_mismatch(const std::string& path, const LogHeader& expected);

class EvaluationLog {
 public:
  EvaluationLog(std::string path, LogHeader header);
  // Adds evaluations and rewrites the whole file atomically.
  void append(const std::vector<Evaluation>& evaluations);
  const std::vector<Evaluation>& evaluations() const { return evaluations_; }
  const std::string& path() const { return path_; }

 private:
  void write() const;
  std::string path_;
  LogHeader header_;
  std::vector<Evaluation> evaluations_;
};

// Reads a log written by EvaluationLog. Throws io::ConfigError if the file's parameter paths
// or residual layout differ from `expected` (a different calibration in the same --out dir).
std::vector<Evaluation> read_evaluation_log(const std::string& path, const LogHeader& expected);

}  // namespace demcal::cal
