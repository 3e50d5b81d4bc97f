// Parsing and validation of target files and the directory of known targets (target.hpp).
#include "demcal/cal/target.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "demcal/io/atomic_file.hpp"
#include "demcal/io/config_node.hpp"
#include "demcal/io/csv.hpp"

#ifndef DEMCAL_CAL_CONFIG_DIR
#define DEMCAL_CAL_CONFIG_DIR "configs"
#endif

namespace demcal::cal {
namespace fs = std::filesystem;
namespace {

std::optional<TargetValue> read_value(const io::ConfigNode& parent, const std::string& key,
                                      io::Dim dim, io::Range range) {
  auto node = parent.optional_child(key);
  if (!node) return std::nullopt;
  TargetValue v;
  v.value = node->quantity("value", dim, range);
  v.uncertainty = node->quantity("uncertainty", dim, io::Range::positive());
  v.kind = node->choice("kind", {"measured", "reconstructed"}) == "measured"
               ? ValueKind::measured
               : ValueKind::reconstructed;
  v.source = node->string("source");
  return v;
}

std::optional<TargetCurve> read_curve(const io::ConfigNode& test, const std::string& base_dir) {
  auto node = test.optional_child("curve");
  if (!node) return std::nullopt;
  TargetCurve curve;
  const std::string file = node->string("file");
  curve.strain_min = node->number_or("strain_min", 0.0, io::Range::closed(0, 1));
  curve.strain_max = node->number_or("strain_max", 1.0, io::Range::closed(0, 1));
  curve.q_uncertainty = node->quantity("q_uncertainty", io::Dim::Pressure, io::Range::positive());
  curve.eps_v_uncertainty = node->number_or("eps_v_uncertainty", 0.005, io::Range::positive());
  if (curve.strain_min >= curve.strain_max)
    node->diagnostics().error(node->path_of("strain_max"),
                              "must be above strain_min (" +
                                  io::format_quantity(curve.strain_min, io::Dim::Dimensionless) +
                                  "), got " +
                                  io::format_quantity(curve.strain_max, io::Dim::Dimensionless));
  if (file.empty()) return curve;
  curve.file = fs::path(file).is_absolute() ? file : (fs::path(base_dir) / file).string();
  try {
    const io::Table table = io::read_csv(curve.file);
    const auto& e = table.column("eps_1");
    const auto& q = table.column("q_Pa");
    curve.has_eps_v = table.has_column("eps_v");
    for (std::size_t i = 0; i < e.size(); ++i) {
      if (e[i] < curve.strain_min || e[i] > curve.strain_max) continue;
      if (!curve.eps_1.empty() && !(e[i] > curve.eps_1.back())) {
        node->diagnostics().error(node->path_of("file"),
                                  "eps_1 must increase along the curve in " + curve.file);
        break;
      }
      curve.eps_1.push_back(e[i]);
      curve.q.push_back(q[i]);
      if (curve.has_eps_v) curve.eps_v.push_back(table.column("eps_v")[i]);
    }
    if (curve.eps_1.empty())
      node->diagnostics().error(node->path_of("file"), "no sample inside the strain window");
  } catch (const std::exception& e) {
    node->diagnostics().error(node->path_of("file"), e.what());
  }
  return curve;
}

}  // namespace

std::vector<double> Target::pressures() const {
  std::vector<double> p;
  for (const auto& t : tests) p.push_back(t.sigma_3);
  return p;
}

std::string to_string(ValueKind kind) {
  return kind == ValueKind::measured ? "measured" : "reconstructed";
}

Target parse_target(const YAML::Node& document, const std::string& source_name,
                    const std::string& base_dir) {
  io::Diagnostics diag;
  io::ConfigNode root(document, diag, source_name);
  Target t;
  t.name = root.string("name");
  t.description = root.string_or("description", "");
  t.source = root.string("source");
  if (auto env = root.optional_child("envelope")) {
    t.phi = read_value(*env, "phi", io::Dim::Angle, io::Range::closed(0, 1.5707963267948966));
    t.c = read_value(*env, "c", io::Dim::Pressure, io::Range::non_negative());
  }
  auto tests = root.list("tests");
  if (tests.empty()) diag.error(root.path_of("tests"), "needs at least one test");
  for (const auto& node : tests) {
    TargetTest test;
    test.sigma_3 = node.quantity("sigma_3", io::Dim::Pressure, io::Range::positive());
    test.q_f = read_value(node, "q_f", io::Dim::Pressure, io::Range::positive());
    test.eps_1_f = read_value(node, "eps_1_f", io::Dim::Dimensionless, io::Range::closed(0, 1));
    test.eps_v_end =
        read_value(node, "eps_v_end", io::Dim::Dimensionless, io::Range::closed(-1, 1));
    test.G = read_value(node, "G", io::Dim::Pressure, io::Range::positive());
    test.curve = read_curve(node, base_dir);
    if (!test.q_f && !test.eps_1_f && !test.eps_v_end && !test.G && !test.curve)
      diag.error(node.path(), "a test needs at least one of q_f, eps_1_f, eps_v_end, G, curve");
    if (!t.tests.empty() && !(test.sigma_3 > t.tests.back().sigma_3))
      diag.error(node.path_of("sigma_3"), "confining pressures must increase from test to test");
    t.tests.push_back(std::move(test));
  }
  root.finish();
  io::throw_if_errors(diag, source_name);
  t.source_yaml = YAML::Dump(document);
  return t;
}

Target load_target_file(const std::string& file) {
  io::Diagnostics diag;
  io::ConfigNode root = io::load_config_file(file, diag);
  Target t = parse_target(root.raw(), file, fs::path(file).parent_path().string());
  t.source_yaml = io::read_text_file(file);
  return t;
}

std::string config_root() {
  if (const char* env = std::getenv("DEMCAL_CONFIG_DIR"); env && *env) return env;
  return DEMCAL_CAL_CONFIG_DIR;
}

std::vector<std::string> known_targets(const std::string& root) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(fs::path(root) / "targets", ec)) {
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string resolve_target(const std::string& name_or_file, const std::string& root) {
  if (name_or_file.find('/') != std::string::npos || name_or_file.ends_with(".yaml")) {
    if (!fs::exists(name_or_file))
      throw io::ConfigError("target file \"" + name_or_file + "\" does not exist");
    return name_or_file;
  }
  const auto names = known_targets(root);
  if (std::find(names.begin(), names.end(), name_or_file) == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw io::ConfigError("unknown target \"" + name_or_file + "\" (known targets: " +
                          (list.empty() ? "none in " + root + "/targets" : list) + ")");
  }
  return (fs::path(root) / "targets" / (name_or_file + ".yaml")).string();
}

}  // namespace demcal::cal
