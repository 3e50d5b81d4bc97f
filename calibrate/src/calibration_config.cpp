// Parsing and validation of calibration configs (calibration_config.hpp).
#include "demcal/cal/calibration_config.hpp"

#include <filesystem>

#include "demcal/io/atomic_file.hpp"
#include "demcal/io/config_node.hpp"

namespace demcal::cal {
namespace fs = std::filesystem;

std::vector<std::string> optimizer_methods() {
  return {"ceres", "bobyqa", "sbplx", "crs2", "direct_l"};
}
std::vector<std::string> fidelity_level_names() {
  return {"ci", "fast", "standard", "high", "full"};
}

namespace {

std::optional<Parameter> read_parameter(const io::ConfigNode& node, const YAML::Node* scene,
                                        const std::string& scene_file) {
  const std::size_t problems_before = node.diagnostics().problems().size();
  Parameter p;
  p.path = node.string("path");
  p.name = node.string_or("name", "");
  p.scale =
      node.choice_or("scale", {"linear", "log"}, "linear") == "log" ? Scale::log : Scale::linear;
  const std::string lower = node.string("lower");
  const auto dim = infer_dim(lower);
  if (!dim) {
    node.diagnostics().error(node.path_of("lower"),
                             "\"" + lower +
                                 "\" is neither a plain number nor a quantity with a "
                                 "known unit (e.g. \"200 MPa\")");
    node.string("upper");
    node.string("start");
    return std::nullopt;
  }
  p.dim = *dim;
  p.lower = node.quantity("lower", p.dim);
  p.upper = node.quantity("upper", p.dim);
  p.start = node.quantity("start", p.dim);
  bool ok = node.diagnostics().problems().size() == problems_before;
  if (!(p.lower < p.upper)) {
    node.diagnostics().error(node.path_of("upper"), "must be above lower (" + lower + ")");
    ok = false;
  } else if (!(p.start >= p.lower && p.start <= p.upper)) {
    node.diagnostics().error(node.path_of("start"), "must lie within [lower, upper]");
    ok = false;
  }
  if (p.scale == Scale::log && !(p.lower > 0)) {
    node.diagnostics().error(node.path_of("scale"), "log scale needs lower > 0");
    ok = false;
  }
  if (scene && !p.path.empty()) {
    try {
      io::get_scalar_by_path(*scene, p.path);
    } catch (const std::exception& e) {
      node.diagnostics().error(node.path_of("path"),
                               "not a scalar of scene " + scene_file + ": " + e.what());
      ok = false;
    }
  }
  return ok ? std::optional<Parameter>(p) : std::nullopt;
}

}  // namespace

CalibrationConfig parse_calibration_config(const YAML::Node& document,
                                           const std::string& source_name,
                                           const std::string& config_root) {
  io::Diagnostics diag;
  io::ConfigNode root(document, diag, source_name);
  CalibrationConfig c;
  c.name = root.string("name");
  const std::string scene = root.string("scene");
  c.scene_file = fs::path(scene).is_absolute() ? scene : (fs::path(config_root) / scene).string();
  c.target = root.string("target");
  c.model = root.choice_or("model", {"dem", "fake"}, "dem");
  c.fake_noise = root.number_or("fake_noise", 0.0, io::Range::closed(0, 0.5));
  c.fidelity = root.choice_or("fidelity", fidelity_level_names(), "ci");
  c.seeds.clear();
  for (double s : root.number_list("seeds", io::Range::at_least(0))) c.seeds.push_back(long(s));
  if (c.seeds.empty()) {
    diag.error(root.path_of("seeds"), "needs at least one seed");
    c.seeds.push_back(1);
  }

  std::optional<YAML::Node> scene_doc;
  if (c.model == "dem") {
    if (!fs::exists(c.scene_file)) {
      diag.error(root.path_of("scene"), "file " + c.scene_file + " does not exist");
    } else {
      try {
        scene_doc = YAML::LoadFile(c.scene_file);
      } catch (const std::exception& e) {
        diag.error(root.path_of("scene"), e.what());
      }
    }
  }
  std::vector<Parameter> params;
  const auto list = root.list("parameters");
  if (list.empty()) diag.error(root.path_of("parameters"), "needs at least one free parameter");
  for (const auto& node : list) {
    if (auto p = read_parameter(node, scene_doc ? &*scene_doc : nullptr, c.scene_file))
      params.push_back(*p);
  }
  try {
    c.space = ParameterSpace(params);
  } catch (const std::exception& e) {
    diag.error(root.path_of("parameters"), e.what());
  }

  if (auto f = root.optional_child("fixed")) {
    for (const std::string& key : f->keys()) {
      const std::string value = f->string(key);
      if (scene_doc) {
        try {
          io::get_scalar_by_path(*scene_doc, key);
        } catch (const std::exception& e) {
          diag.error(f->path_of(key), "not a scalar of scene " + c.scene_file + ": " + e.what());
        }
      }
      c.fixed[key] = value;
    }
  }

  if (auto w = root.optional_child("weights")) {
    const auto weight = [&](const char* key, double def) {
      return w->number_or(key, def, io::Range::non_negative());
    };
    c.weights.q_f = weight("q_f", 1);
    c.weights.eps_1_f = weight("eps_1_f", 1);
    c.weights.eps_v_end = weight("eps_v_end", 1);
    c.weights.G = weight("G", 1);
    c.weights.curve = weight("curve", 1);
    c.weights.phi = weight("phi", 0);
    c.weights.c = weight("c", 0);
  }
  if (auto o = root.optional_child("optimizer")) {
    OptimizerOptions& opt = c.optimizer;
    opt.method = o->choice_or("method", optimizer_methods(), opt.method);
    opt.global_stage = o->choice_or("global_stage", {"none", "crs2", "direct_l"}, "none");
    opt.global_evaluations =
        o->integer_or("global_evaluations", opt.global_evaluations, io::Range::at_least(1));
    opt.fd_step = o->number_or("fd_step", opt.fd_step, io::Range::closed(1e-6, 0.25));
    opt.max_iterations =
        o->integer_or("max_iterations", opt.max_iterations, io::Range::at_least(1));
    opt.function_tolerance =
        o->number_or("function_tolerance", opt.function_tolerance, io::Range::positive());
    opt.parameter_tolerance =
        o->number_or("parameter_tolerance", opt.parameter_tolerance, io::Range::positive());
    opt.xtol = o->number_or("xtol", opt.xtol, io::Range::positive());
    opt.initial_step = o->number_or("initial_step", opt.initial_step, io::Range::closed(1e-6, 1));
  }
  c.penalty = root.number_or("penalty", c.penalty, io::Range::positive());
  if (auto b = root.optional_child("budget")) {
    c.max_evaluations = b->integer_or("evaluations", c.max_evaluations, io::Range::at_least(1));
    c.max_wall_seconds =
        b->quantity_or("wall_time", io::Dim::Time, c.max_wall_seconds, io::Range::positive());
  }
  root.finish();
  io::throw_if_errors(diag, source_name);
  c.source_yaml = YAML::Dump(document);
  return c;
}

CalibrationConfig load_calibration_config(const std::string& file, const std::string& config_root) {
  io::Diagnostics diag;
  io::ConfigNode root = io::load_config_file(file, diag);
  CalibrationConfig c = parse_calibration_config(root.raw(), file, config_root);
  c.source_yaml = io::read_text_file(file);
  return c;
}

}  // namespace demcal::cal
