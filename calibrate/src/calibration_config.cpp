// Parsing and validation of calibration configs (calibration_config.hpp).
#include "demcal/cal/calibration_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "demcal/exp/scene.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/config_node.hpp"

namespace demcal::cal {
namespace fs = std::filesystem;

std::vector<std::string> optimizer_methods() {
  return {"ceres", "bobyqa", "sbplx", "crs2", "direct_l"};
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
  const auto q = [&](double v) { return io::format_quantity(v, p.dim); };
  // The start strictly inside: a start on a bound leaves the optimizers a one-sided first step.
  if (ok && !(p.lower < p.upper)) {
    node.diagnostics().error(node.path_of("upper"),
                             "must be above lower (" + q(p.lower) + "), got " + q(p.upper));
    ok = false;
  } else if (ok && !(p.start > p.lower && p.start < p.upper)) {
    node.diagnostics().error(node.path_of("start"), "must lie strictly between lower and upper (" +
                                                        q(p.lower) + ", " + q(p.upper) + "), got " +
                                                        q(p.start));
    ok = false;
  }
  if (ok && p.scale == Scale::log && !(p.lower > 0)) {
    node.diagnostics().error(node.path_of("scale"),
                             "log scale needs lower > 0, got lower " + q(p.lower));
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

// The scene must be valid wherever the optimizer may go: parsed with the fixed values and each
// parameter at its lower bound, start and upper bound, so that a bound the scene refuses
// (a friction below 0, a porosity the specimen rules do not allow) is reported here, with the
// scene's own rule, instead of failing every evaluation that reaches it.
void check_scene_at_bounds(const CalibrationConfig& c, const std::vector<io::ConfigNode>& nodes,
                           const io::ConfigNode& root, io::Diagnostics& diag) {
  const auto parse = [&](const std::map<std::string, std::string>& overrides) {
    try {
      exp::load_scene(c.scene_file, overrides);
    } catch (const io::ConfigError& e) {
      return e.problems();
    } catch (const std::exception& e) {
      return std::vector<io::Problem>{{"", e.what()}};
    }
    return std::vector<io::Problem>{};
  };
  std::map<std::string, std::string> base = c.fixed;
  for (std::size_t i = 0; i < c.space.size(); ++i)
    base[c.space[i].path] = c.space.scene_text(i, c.space[i].start);
  const std::vector<io::Problem> at_start = parse(base);
  for (const io::Problem& p : at_start)
    diag.error(root.path_of("scene"), "with the fixed values and the starts, " + c.scene_file +
                                          " is invalid: " + (p.path.empty() ? "" : p.path + ": ") +
                                          p.message);
  if (!at_start.empty()) return;
  for (std::size_t i = 0; i < c.space.size() && i < nodes.size(); ++i) {
    const Parameter& par = c.space[i];
    for (const char* bound : {"lower", "upper"}) {
      std::map<std::string, std::string> o = base;
      // The bound as written: scene_text prints 17 digits, which parse back to the same double
      // but make the message unreadable.
      o[par.path] = nodes[i].raw()[bound].as<std::string>();
      for (const io::Problem& p : parse(o))
        diag.error(nodes[i].path_of(bound), "the scene refuses this value: " +
                                                (p.path.empty() ? "" : p.path + ": ") + p.message);
    }
  }
}

}  // namespace

bool larger_level(const std::string& a, const std::string& b) {
  const std::vector<std::string> names = exp::fidelity_names();
  const auto at = [&](const std::string& x) { return std::find(names.begin(), names.end(), x); };
  return at(a) != names.end() && at(b) != names.end() && at(a) > at(b);
}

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
  c.fake_delay = root.quantity_or("fake_delay", io::Dim::Time, 0.0, io::Range::closed(0, 60));
  c.fidelity = root.choice_or("fidelity", exp::fidelity_names(), "ci");
  c.seeds.clear();
  const std::vector<double> seeds = root.number_list("seeds", io::Range::closed(0, 1e15));
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    if (seeds[k] != std::floor(seeds[k]))
      diag.error(
          root.path_of("seeds") + "[" + std::to_string(k) + "]",
          "expected a whole number, got " + io::format_quantity(seeds[k], io::Dim::Dimensionless));
    c.seeds.push_back(long(seeds[k]));
  }
  if (c.seeds.empty()) {
    if (root.has("seeds") && seeds.empty())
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

  if (scene_doc && diag.ok()) check_scene_at_bounds(c, list, root, diag);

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
    const ResidualWeights& g = c.weights;
    if (!(g.q_f > 0 || g.eps_1_f > 0 || g.eps_v_end > 0 || g.G > 0 || g.curve > 0 || g.phi > 0 ||
          g.c > 0))
      diag.error(w->path(), "at least one weight must be > 0 (all are 0: nothing to fit)");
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
    opt.predicted_tolerance =
        o->number_or("predicted_tolerance", opt.predicted_tolerance, io::Range::closed(0, 1));
    opt.xtol = o->number_or("xtol", opt.xtol, io::Range::positive());
    opt.initial_step = o->number_or("initial_step", opt.initial_step, io::Range::closed(1e-6, 1));
  }
  if (auto r = root.optional_child("refine")) {
    c.refine_fidelity = r->choice_or("fidelity", exp::fidelity_names(), "standard");
    c.refine_iterations =
        static_cast<int>(r->integer_or("iterations", c.refine_iterations, io::Range::closed(1, 10)));
    if (!larger_level(c.refine_fidelity, c.fidelity))
      diag.error(r->path_of("fidelity"), "must be a larger level than the calibration's "
                                             "fidelity " + c.fidelity + ", got " +
                                             c.refine_fidelity + ": the refine stage corrects a "
                                             "fit made at a smaller level");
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
