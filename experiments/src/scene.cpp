// Scene parsing: YAML document -> validated Scene, every problem reported with its path, and
// the fidelity levels that reduce the paper's full-scale specimen.
#include "demcal/exp/scene.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <utility>

#include "demcal/exp/contact_law_config.hpp"
#include "demcal/io/config_node.hpp"
#include "demcal/io/units.hpp"
#include "demcal/io/yaml_path.hpp"

namespace demcal::exp {

using io::Dim;
using io::Range;

namespace {

// The levels. Each keeps the specimen's 1:2 shape and the grading shape; reductions are a
// smaller specimen, coarser matrix balls (finer gravel is lumped into them too) and a
// grading truncated at about D/5 (particles above it are counted at the cap size).
// Expected ball counts at porosity 0.2 with the Toukoshan grading are in the comments;
// tests/experiments checks them against generated specimens.
const std::vector<Fidelity>& levels() {
  static const std::vector<Fidelity> table = {
      // name, D, H, matrix d, max d, inertial-number limit, solid-fraction scale
      // [, shear overlap fraction]
      {"ci", 0.08, 0.16, 10e-3, 16e-3, 2.5e-3, 0.80},     // ~ 500 balls
      // The calibration level. Its solid-fraction, bond-gap and wall-friction factors were
      // picked in session 28 against the `full` references at group B's Table 1 point and at
      // the session-27 main-job fit, from three small grids (reports/fidelity/full_s28/).
      // Before session 28 they were 0.82, 1.5 and 0.8, picked against `standard` (sessions 21
      // and 24), which is 11-22 % weaker than `full` in q_f. Its overlap guard while shearing
      // is full's 1.0: at this density a sound pair (a 10 mm and an 11.5 mm ball) passed 0.5
      // of their mean radius at 1.6 MPa (seed 116 at the main-job fit, q rising smoothly).
      {.name = "calib", .specimen_diameter = 0.10, .specimen_height = 0.20,
       .matrix_ball_diameter = 10e-3, .max_ball_diameter = 20e-3, .max_inertial_number = 3e-3,
       .solid_fraction_scale = 0.89375, .shear_overlap_fraction = 1.0, .bond_gap_scale = 3.5,
       .wall_friction_scale = 1.1,
       .checked_friction_min = 0.5, .checked_friction_max = 0.68,
       .checked_note =
           "at the two points checked there, on group B's scene (its Table 1 point, ball friction "
           "0.5, and session 27's main-job fit, 0.678), calib's phi was within 0.46 deg and its c within "
           "5.5 kPa of full's, on 48 seeds that chose nothing; outside that range it has not "
           "been checked against full (reports/fidelity/full_s28/README.md)"},  // ~ 1,100 balls
      {"fast", 0.12, 0.24, 10e-3, 24e-3, 3e-3, 0.82},     // ~ 1,700 balls
      {"standard", 0.20, 0.40, 8e-3, 33e-3, 1e-3, 0.88},  // ~ 13,000 balls
      {"high", 0.305, 0.61, 7e-3, 51.2e-3, 1e-3, 0.95},   // ~ 68,000 balls
      {"full", 0.305, 0.61, 4.7e-3, 51.2e-3, 1e-3, 1.0, 1.0},  // ~ 197,000 (paper: 194,232)
  };
  return table;
}

Grading parse_grading(const io::ConfigNode& g) {
  Grading out;
  out.name = g.string("name");
  out.matrix_cut = g.quantity("matrix_cut", Dim::Length, Range::positive());
  out.matrix_ball_diameter = g.quantity("matrix_ball_diameter", Dim::Length, Range::positive());
  const auto len = [](double v) { return io::format_quantity(v, Dim::Length); };
  if (out.matrix_cut > 0 && out.matrix_ball_diameter > out.matrix_cut)
    g.diagnostics().error(g.path_of("matrix_ball_diameter"), "must not exceed matrix_cut (" +
                                                                 len(out.matrix_cut) + "), got " +
                                                                 len(out.matrix_ball_diameter));
  const std::vector<io::ConfigNode> curve = g.list("curve");
  for (const io::ConfigNode& p : curve) {
    out.diameter.push_back(p.quantity("diameter", Dim::Length, Range::positive()));
    out.percent_passing.push_back(p.number("passing", Range::closed(0.0, 100.0)));
  }
  if (g.has("curve") && curve.size() < 2)
    g.diagnostics().error(g.path_of("curve"),
                          "needs at least two points, got " + std::to_string(curve.size()));
  for (std::size_t k = 1; k < out.diameter.size(); ++k) {
    const std::string at = g.path_of("curve") + "[" + std::to_string(k) + "]";
    if (!(out.diameter[k] > out.diameter[k - 1]))
      g.diagnostics().error(at + ".diameter", "diameters must increase along the curve, got " +
                                                  len(out.diameter[k]) + " after " +
                                                  len(out.diameter[k - 1]));
    if (out.percent_passing[k] < out.percent_passing[k - 1])
      g.diagnostics().error(
          at + ".passing", "percent passing must not decrease along the curve, got " +
                               io::format_quantity(out.percent_passing[k], Dim::Dimensionless) +
                               " after " +
                               io::format_quantity(out.percent_passing[k - 1], Dim::Dimensionless));
  }
  if (!out.percent_passing.empty() && out.percent_passing.back() != 100.0)
    g.diagnostics().error(g.path_of("curve"),
                          "the last point must pass 100 %, got " +
                              io::format_quantity(out.percent_passing.back(), Dim::Dimensionless));
  if (!out.diameter.empty() && std::abs(out.diameter.front() - out.matrix_cut) > 1e-9)
    g.diagnostics().error(g.path_of("curve"), "the curve must start at the matrix cut size (" +
                                                  len(out.matrix_cut) + "), got " +
                                                  len(out.diameter.front()));
  return out;
}

}  // namespace

std::string fidelity_range_warning(const Scene& scene) {
  const Fidelity& f = scene.specimen.fidelity;
  const double mu = scene.materials.ball_ball.friction;
  if (!(f.checked_friction_max > 0.0)) return "";
  if (mu >= f.checked_friction_min && mu <= f.checked_friction_max) return "";
  char range[96];
  std::snprintf(range, sizeof range, "ball friction %.4g is outside %.3g-%.3g", mu,
                f.checked_friction_min, f.checked_friction_max);
  return std::string(range) + ", the range over which the fidelity level `" + f.name +
         "` was checked against `full`: " + f.checked_note +
         ". Check this result at `full` (triaxial --fidelity full with the fitted values; on 2 "
         "cores 6-16 min to generate, then 5-25 min a pressure).";
}

std::vector<std::string> fidelity_names() {
  std::vector<std::string> names;
  for (const Fidelity& f : levels()) names.push_back(f.name);
  return names;
}

Fidelity fidelity_level(const std::string& name) {
  for (const Fidelity& f : levels())
    if (f.name == name) return f;
  std::string known;
  for (const Fidelity& f : levels()) known += (known.empty() ? "" : ", ") + f.name;
  throw io::ConfigError("unknown fidelity \"" + name + "\" (known: " + known + ")");
}

std::string study_scene_file(const io::ConfigNode& root, const std::string& study_file,
                             io::Diagnostics& diag) {
  const std::string scene = root.string("scene");
  if (scene.empty()) return "";
  const std::string path =
      (std::filesystem::path(study_file).parent_path() / scene).lexically_normal().string();
  if (!std::filesystem::exists(path))
    diag.error(root.path_of("scene"),
               "no scene file \"" + path + "\" (the path is relative to the study file)");
  return path;
}

std::string default_config_root() {
  if (const char* env = std::getenv("DEMCAL_CONFIG_DIR")) return env;
#ifdef DEMCAL_SOURCE_CONFIG_DIR
  return DEMCAL_SOURCE_CONFIG_DIR;
#else
  return "configs";
#endif
}

Scene parse_scene(const YAML::Node& document, const std::string& source_name,
                  const std::string& config_root) {
  io::Diagnostics diag;
  io::ConfigNode root(document, diag, source_name);
  Scene s;
  s.name = root.string("name");
  {
    YAML::Emitter out;
    out << document;
    s.source_yaml = out.c_str();
  }

  const io::ConfigNode m = root.child("materials");
  s.materials.density = m.quantity("density", Dim::Density, Range::positive());
  const io::ConfigNode bb = m.child("ball_ball");
  const std::string model = bb.choice("model", {"linear", "linear_pbond"});
  s.materials.ball_ball = parse_linear_law(bb);
  s.materials.bonded = model == "linear_pbond";
  if (s.materials.bonded) {
    const io::ConfigNode b = bb.child("bond");
    s.materials.bond = parse_bond_law(b);
    s.materials.bond_gap = b.quantity("gap", Dim::Length, Range::non_negative());
  } else if (bb.has("bond")) {
    bb.diagnostics().error(bb.path_of("bond"), "a bond needs model: linear_pbond");
  }
  s.materials.ball_facet = parse_linear_law(m.child("ball_facet"));

  const io::ConfigNode sp = root.child("specimen");
  s.specimen.grading_name = sp.string("grading");
  s.specimen.porosity = sp.number("porosity", Range{0.05, 0.6, false, false});
  s.specimen.generation_friction = sp.number_or("generation_friction", 0.5, Range::closed(0, 2));
  s.specimen.fidelity_name = sp.choice_or("fidelity", fidelity_names(), "ci");
  s.specimen.generation_modulus =
      sp.quantity_or("generation_modulus", Dim::Pressure, 100e6, Range::positive());
  s.specimen.gravel_aspect_ratio =
      sp.number_or("gravel_aspect_ratio", 1.0, Range::closed(1.0, 3.0));

  const io::ConfigNode pr = root.child("protocol");
  s.protocol.confining_pressures =
      pr.quantity_list("confining_pressures", Dim::Pressure, Range::positive());
  if (s.protocol.confining_pressures.empty())
    pr.diagnostics().error(pr.path_of("confining_pressures"), "at least one pressure is needed");
  s.protocol.max_axial_strain =
      pr.number_or("max_axial_strain", 0.15, Range{0.0, 0.5, true, false});
  if (pr.has("cycle_fractions")) {
    s.protocol.cycle_fractions = pr.number_list("cycle_fractions", Range{0.0, 1.0, true, true});
    const std::vector<double>& f = s.protocol.cycle_fractions;
    for (std::size_t k = 1; k < f.size(); ++k)
      if (!(f[k] > f[k - 1]))
        pr.diagnostics().error(pr.path_of("cycle_fractions") + "[" + std::to_string(k) + "]",
                               "the fractions of the peak must increase, got " +
                                   io::format_quantity(f[k], Dim::Dimensionless) + " after " +
                                   io::format_quantity(f[k - 1], Dim::Dimensionless));
  }
  s.protocol.cycle_unload_fraction =
      pr.number_or("cycle_unload_fraction", 0.7, Range{0.0, 1.0, false, true});
  s.protocol.cycle_speed_fraction =
      pr.number_or("cycle_speed_fraction", decltype(s.protocol){}.cycle_speed_fraction,
                   Range{0.0, 1.0, true, false});
  s.protocol.cycle_ramp_strain =
      pr.number_or("cycle_ramp_strain", decltype(s.protocol){}.cycle_ramp_strain,
                   Range::closed(0.0, 0.05));
  s.protocol.consolidation_tolerance =
      pr.number_or("consolidation_tolerance", 0.005, Range{0.0, 0.1, true, false});
  s.protocol.consolidation_ufr =
      pr.number_or("consolidation_ufr", 0.01, Range{0.0, 1.0, true, false});
  s.protocol.consolidation_max_steps =
      pr.integer_or("consolidation_max_steps", 400000, Range::closed(1, 1e9));
  s.protocol.servo_gain = pr.number_or("servo_gain", decltype(s.protocol){}.servo_gain,
                                       Range{0.0, 1.0, true, false});
  s.protocol.stop_margin_strain = pr.number_or("stop_margin_strain", 0.01, Range::non_negative());
  s.protocol.stop_drop_fraction = pr.number_or("stop_drop_fraction", 0.02, Range::non_negative());
  s.protocol.sample_every = pr.integer_or("sample_every", 100, Range::closed(1, 1e6));
  if (pr.has("inertial_number"))
    s.protocol.inertial_number = pr.number("inertial_number", Range{0.0, 1.0, true, false});

  if (auto nu = root.optional_child("numerics")) {
    s.numerics.local_damping = nu->number_or("local_damping", 0.7, Range::closed(0.0, 0.99));
    s.numerics.timestep_safety =
        nu->number_or("timestep_safety", 0.8, Range{0.0, kMaxTimestepSafety, true, false});
    s.numerics.generation_timestep_safety =
        nu->number_or("generation_timestep_safety", s.numerics.timestep_safety,
                      Range{0.0, kMaxTimestepSafety, true, false});
    s.numerics.seed = nu->integer_or("seed", 1, Range::non_negative());
    s.numerics.threads = static_cast<int>(nu->integer_or("threads", 0, Range::closed(0, 1024)));
    s.numerics.max_overlap_fraction =
        nu->number_or("max_overlap_fraction", 0.0, Range::closed(0.0, 1.0));
    s.numerics.density_scaling = nu->number_or("density_scaling", 1.0, Range::closed(1.0, 20.0));
    s.numerics.generation_density_scaling = nu->number_or(
        "generation_density_scaling", s.numerics.density_scaling, Range::closed(1.0, 20.0));
    s.numerics.resort_every = nu->integer_or("resort_every", 2000, Range::closed(0, 1e9));
    s.numerics.skin_fraction = nu->number_or("skin_fraction", 0.4, Range{0.0, 4.0, true, false});
    s.numerics.affine_rebuild = nu->boolean_or("affine_rebuild", true);
    // The engine does not scale clumps: either factor is refused with clump gravel (the
    // generation's only where it is given; otherwise it is density_scaling's).
    const std::pair<const char*, double> factors[] = {
        {"density_scaling", s.numerics.density_scaling},
        {"generation_density_scaling",
         nu->has("generation_density_scaling") ? s.numerics.generation_density_scaling : 1.0}};
    // With a scaling factor every small ball sits right at the stability limit, and above a
    // safety of about 1.1 some ring: at standard (f 3, seed 3, 1.6 MPa) the unbalanced-force
    // ratio of consolidation fell to 1e-5 within 400 steps at 1.0, 1.1 and 1.15 (3e-4), but
    // stayed at 0.010-0.013 for 4,000 steps at 1.2, and at 1.5 no consolidation ended. (One
    // tangential spring on a sphere has omega^2 = k (1/m + r^2/I) = 3.5 k/m, so leapfrog needs
    // dt < 1.07 sqrt(m/k); a ball's k_sum over several contacts is what leaves the margin.)
    // A generation safety not given is timestep_safety's and is reported there; a value out
    // of the plain range has its own error already.
    const auto check_scaled = [&](const char* key, double safety, double factor) {
      if (factor > 1.0 && safety > kMaxScaledTimestepSafety && safety <= kMaxTimestepSafety)
        nu->diagnostics().error(
            nu->path_of(key),
            "must be at most " + io::format_quantity(kMaxScaledTimestepSafety, Dim::Dimensionless) +
                " with density scaling (factor " +
                io::format_quantity(factor, Dim::Dimensionless) + "), got " +
                io::format_quantity(safety, Dim::Dimensionless) +
                ": the scaled balls sit at the stability limit and ring above it");
    };
    check_scaled("timestep_safety", s.numerics.timestep_safety, s.numerics.density_scaling);
    if (nu->has("generation_timestep_safety"))
      check_scaled("generation_timestep_safety", s.numerics.generation_timestep_safety,
                   s.numerics.generation_density_scaling);
    else if (!(s.numerics.density_scaling > 1.0))
      check_scaled("timestep_safety", s.numerics.timestep_safety,
                   s.numerics.generation_density_scaling);
    for (const auto& [key, factor] : factors)
      if (factor != 1.0 && s.specimen.gravel_aspect_ratio != 1.0)
        nu->diagnostics().error(nu->path_of(key),
                                "must be 1 with clump gravel (specimen.gravel_aspect_ratio " +
                                    io::format_quantity(s.specimen.gravel_aspect_ratio,
                                                        Dim::Dimensionless) +
                                    "): density scaling does not support clumps");
  }
  root.finish();

  // The grading file is its own document with its own paths.
  if (!s.specimen.grading_name.empty()) {
    const std::string file = config_root + "/gradings/" + s.specimen.grading_name + ".yaml";
    if (!std::filesystem::exists(file)) {
      std::string known;
      std::error_code ec;
      for (const auto& e : std::filesystem::directory_iterator(config_root + "/gradings", ec))
        if (e.path().extension() == ".yaml")
          known += (known.empty() ? "" : ", ") + e.path().stem().string();
      diag.error("specimen.grading", "no grading \"" + s.specimen.grading_name + "\" (looked for " +
                                         file + "; known: " + (known.empty() ? "none" : known) +
                                         ")");
    } else {
      io::Diagnostics gdiag;
      io::ConfigNode g = io::load_config_file(file, gdiag);
      s.specimen.grading = parse_grading(g);
      g.finish();
      io::throw_if_errors(gdiag, file);
    }
  }
  io::throw_if_errors(diag, source_name);
  s.specimen.fidelity = fidelity_level(s.specimen.fidelity_name);
  return s;
}

Scene load_scene(const std::string& file, const std::map<std::string, std::string>& overrides) {
  if (!std::filesystem::exists(file)) throw io::ConfigError("scene file not found: " + file);
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw io::ConfigError(file + ": YAML syntax error: " + e.what());
  }
  YAML::Node copy = YAML::Clone(doc);
  for (const auto& [path, value] : overrides) io::set_or_add_scalar_by_path(copy, path, value);
  std::string root = default_config_root();
  // A scene under <root>/scenes/ finds its gradings beside it.
  const std::filesystem::path p = std::filesystem::absolute(file);
  if (p.parent_path().filename() == "scenes" &&
      std::filesystem::exists(p.parent_path().parent_path() / "gradings"))
    root = p.parent_path().parent_path().string();
  return parse_scene(copy, file, root);
}

}  // namespace demcal::exp
