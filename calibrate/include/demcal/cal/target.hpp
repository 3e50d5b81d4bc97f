// What a calibration fits: a target file of configs/targets/ with its confining pressures and,
// at each, the measured or reconstructed macro values (q_f, eps_1_f, eps_v_end, G) with their
// uncertainties, optional whole curves, and the envelope (phi, c) it was built from.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

namespace demcal::cal {

enum class ValueKind { measured, reconstructed };

// One target number, SI. Its residual is (simulated - value) / uncertainty.
struct TargetValue {
  double value = 0;
  double uncertainty = 1;  // > 0
  ValueKind kind = ValueKind::measured;
  std::string source;
};

// A measured curve of one test, fitted point by point over [strain_min, strain_max] of eps_1.
// File: CSV with columns eps_1, q_Pa, eps_v (compression positive, engineering strain).
struct TargetCurve {
  std::string file;                     // as resolved (absolute or relative to the target file)
  std::vector<double> eps_1, q, eps_v;  // only the samples inside the window
  double strain_min = 0;
  double strain_max = 1;
  double q_uncertainty = 1;      // Pa
  double eps_v_uncertainty = 1;  // strain; fitted only when the CSV has eps_v
  bool has_eps_v = false;
};

struct TargetTest {
  double sigma_3 = 0;  // Pa
  std::optional<TargetValue> q_f, eps_1_f, eps_v_end, G;
  std::optional<TargetCurve> curve;

  // Whether the test must run past the peak to the final strain (eps_v_end or a curve).
  bool needs_full_test() const { return eps_v_end.has_value() || curve.has_value(); }
  bool needs_cycles() const { return G.has_value(); }
};

struct Target {
  std::string name;
  std::string description;
  std::string source;
  std::optional<TargetValue> phi, c;  // rad, Pa: the envelope (reported beside the fit)
  std::vector<TargetTest> tests;      // increasing sigma_3
  std::string source_yaml;            // the file verbatim, for the log's provenance

  std::vector<double> pressures() const;
};

// Parses and validates a target document; every problem is collected and thrown at once as
// io::ConfigError with its YAML path. Curve files are read relative to `base_dir`.
Target parse_target(const YAML::Node& document, const std::string& source_name,
                    const std::string& base_dir);
Target load_target_file(const std::string& file);

// configs/ of the source tree, or $DEMCAL_CONFIG_DIR when set.
std::string config_root();
// Names of the targets in <config_root>/targets (file names without .yaml), sorted.
std::vector<std::string> known_targets(const std::string& root = config_root());
// The file of a target given by name or by path; an unknown name throws io::ConfigError
// listing the known targets.
std::string resolve_target(const std::string& name_or_file,
                           const std::string& root = config_root());

std::string to_string(ValueKind kind);

}  // namespace demcal::cal
