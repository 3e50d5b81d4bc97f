// Parsing and validation of `dem run` scenes (dem_scene.hpp) and building a dem::World from
// one. Dimensions the io unit table lacks (acceleration, angular velocity, area, energy) are
// parsed here with the same rule: a number followed by a unit, never a bare number.
#include "demcal/exp/dem_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <numbers>
#include <random>
#include <stdexcept>

#include "demcal/exp/contact_law_config.hpp"
#include "demcal/exp/scene.hpp"
#include "demcal/io/config_node.hpp"

namespace demcal::exp {
namespace {

using io::ConfigNode;
using io::Dim;
using io::Range;

// Units of the dimensions parsed here, to SI.
struct ExtraDim {
  const char* name;
  const char* example;
  std::map<std::string, double> units;
};

const ExtraDim kAcceleration{"an acceleration",
                             "-9.81 m/s2",
                             {{"m/s2", 1.0}, {"m/s^2", 1.0}, {"mm/s2", 1e-3}, {"mm/s^2", 1e-3}}};
const ExtraDim kAngularVelocity{
    "an angular velocity",
    "10 rad/s",
    {{"rad/s", 1.0}, {"deg/s", std::numbers::pi / 180.0}, {"rpm", 2.0 * std::numbers::pi / 60.0}}};
const ExtraDim kArea{
    "an area",
    "0.01 m2",
    {{"m2", 1.0}, {"m^2", 1.0}, {"cm2", 1e-4}, {"cm^2", 1e-4}, {"mm2", 1e-6}, {"mm^2", 1e-6}}};
const ExtraDim kEnergy{
    "an energy", "1e-6 J", {{"J", 1.0}, {"mJ", 1e-3}, {"uJ", 1e-6}, {"kJ", 1e3}}};

std::optional<double> parse_extra(const std::string& text, const ExtraDim& d, std::string* why) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  std::string unit = end ? std::string(end) : "";
  unit.erase(0, unit.find_first_not_of(' '));
  unit.erase(unit.find_last_not_of(' ') + 1);
  const auto it = d.units.find(unit);
  if (end == begin || !std::isfinite(v) || it == d.units.end()) {
    std::string list;
    for (const auto& [u, f] : d.units) list += (list.empty() ? "" : ", ") + u;
    *why = std::string("expected ") + d.name + " like \"" + d.example + "\" (units " + list +
           "), got \"" + text + "\"";
    return std::nullopt;
  }
  return v * it->second;
}

// A scalar of an ExtraDim; nullopt (and a reported problem if it is malformed) when absent.
std::optional<double> extra_quantity(const ConfigNode& n, const std::string& key,
                                     const ExtraDim& d) {
  if (!n.has(key)) return std::nullopt;
  const YAML::Node v = n.raw()[key];
  std::string why;
  if (!v.IsScalar()) {
    n.diagnostics().error(n.path_of(key),
                          std::string("expected ") + d.name + " like \"" + d.example + "\"");
    return std::nullopt;
  }
  auto q = parse_extra(v.as<std::string>(), d, &why);
  if (!q) n.diagnostics().error(n.path_of(key), why);
  return q;
}

// A 3-vector of an ExtraDim ([x, y, z], each with its unit); {} when absent.
dem::Vec3 extra_vector(const ConfigNode& n, const std::string& key, const ExtraDim& d) {
  if (!n.has(key)) return {};
  const YAML::Node v = n.raw()[key];
  if (!v.IsSequence() || v.size() != 3) {
    n.diagnostics().error(n.path_of(key), std::string("expected a list of three values, each ") +
                                              d.name + " like \"" + d.example + "\"");
    return {};
  }
  double c[3] = {0, 0, 0};
  for (std::size_t k = 0; k < 3; ++k) {
    std::string why;
    const auto q = v[k].IsScalar() ? parse_extra(v[k].as<std::string>(), d, &why) : std::nullopt;
    if (!q)
      n.diagnostics().error(n.path_of(key) + "[" + std::to_string(k) + "]",
                            why.empty() ? std::string("expected ") + d.name : why);
    else
      c[k] = *q;
  }
  return {c[0], c[1], c[2]};
}

dem::Vec3 vec3_of(const std::vector<double>& v, const ConfigNode& n, const std::string& key) {
  if (v.size() != 3) {
    if (n.has(key))
      n.diagnostics().error(n.path_of(key),
                            "expected three components [x, y, z], got " + std::to_string(v.size()));
    return {};
  }
  return {v[0], v[1], v[2]};
}

dem::Vec3 quantity_vector(const ConfigNode& n, const std::string& key, Dim dim) {
  return vec3_of(n.quantity_list(key, dim), n, key);
}
dem::Vec3 quantity_vector_or_zero(const ConfigNode& n, const std::string& key, Dim dim) {
  if (!n.has(key)) return {};
  return quantity_vector(n, key, dim);
}

// A linear law: {effective_modulus, kappa} or {kn, ks}; friction; optional dashpot ratios.

dem::Servo parse_servo(const ConfigNode& s) {
  dem::Servo servo;
  servo.enabled = true;
  servo.target_stress = s.quantity("target_stress", Dim::Pressure, Range::non_negative());
  servo.gain_factor = s.number_or("gain", 0.5, Range{0.0, 1.0, true, false});
  servo.max_speed = s.quantity_or("max_speed", Dim::Velocity, 0.1, Range::positive());
  return servo;
}

std::uint8_t parse_fixed(const ConfigNode& n) {
  const std::string f = n.choice_or("fixed", {"none", "translation", "rotation", "all"}, "none");
  if (f == "translation") return dem::kFixTranslation;
  if (f == "rotation") return dem::kFixRotation;
  if (f == "all") return dem::kFixTranslation | dem::kFixRotation;
  return dem::kFree;
}

DemBodySpec parse_body(const ConfigNode& n) {
  DemBodySpec b;
  b.position = quantity_vector(n, "position", Dim::Length);
  b.radius = n.quantity("radius", Dim::Length, Range::positive());
  b.density = n.quantity("density", Dim::Density, Range::positive());
  b.velocity = quantity_vector_or_zero(n, "velocity", Dim::Velocity);
  b.spin = extra_vector(n, "spin", kAngularVelocity);
  b.flags = parse_fixed(n);
  return b;
}

DemPackingSpec parse_packing(const ConfigNode& n) {
  DemPackingSpec p;
  p.count = n.integer("count", Range::closed(1, 1e6));
  const std::vector<double> r = n.quantity_list("radius", Dim::Length, Range::positive());
  if (r.size() == 2 && r[0] <= r[1]) {
    p.radius_min = r[0];
    p.radius_max = r[1];
  } else if (r.size() == 2) {
    n.diagnostics().error(n.path_of("radius"), "expected [min, max] with min <= max, got min " +
                                                   io::format_quantity(r[0], Dim::Length) +
                                                   " above max " +
                                                   io::format_quantity(r[1], Dim::Length));
  } else if (n.has("radius")) {
    n.diagnostics().error(n.path_of("radius"), "expected [min, max] with min <= max, got " +
                                                   std::to_string(r.size()) + " value(s)");
  }
  const ConfigNode box = n.child("box");
  p.box_min = quantity_vector(box, "min", Dim::Length);
  p.box_max = quantity_vector(box, "max", Dim::Length);
  for (int k = 0; k < 3; ++k) {
    const double width = p.box_max[k] - p.box_min[k];
    if (width < 2.0 * p.radius_max) {
      box.diagnostics().error(box.path(), std::string("the box must be wider than the largest "
                                                      "ball (diameter ") +
                                              io::format_quantity(2.0 * p.radius_max, Dim::Length) +
                                              ") in x, y and z; it is " +
                                              io::format_quantity(width, Dim::Length) + " in " +
                                              "xyz"[k]);
      break;
    }
  }
  p.density = n.quantity("density", Dim::Density, Range::positive());
  p.seed = n.integer("seed", Range::non_negative());
  return p;
}

dem::Vec3 unit_normal(const ConfigNode& n) {
  const dem::Vec3 v = vec3_of(n.number_list("normal"), n, "normal");
  const double len = dem::norm(v);
  if (!(len > 0.0)) {
    if (n.has("normal")) n.diagnostics().error(n.path_of("normal"), "must not be the zero vector");
    return {0, 0, 1};
  }
  return v * (1.0 / len);
}

DemStageSpec parse_stage(const ConfigNode& n, std::size_t index) {
  DemStageSpec s;
  s.name = n.string_or("name", "stage" + std::to_string(index));
  const bool has_steps = n.has("steps"), has_time = n.has("time");
  if (has_steps == has_time) n.diagnostics().error(n.path(), "give exactly one of steps and time");
  if (has_steps) s.steps = n.integer("steps", Range::closed(1, 1e12));
  if (has_time) s.time = n.quantity("time", Dim::Time, Range::positive());
  s.install_bonds_gap = n.optional_quantity("install_bonds", Dim::Length, Range::non_negative());
  s.check_every = n.integer_or("check_every", 1, Range::closed(1, 1e9));
  if (const auto stop = n.optional_child("stop")) {
    s.stop_when_separated = stop->boolean_or("separated", false);
    if (stop->has("unbalanced_force_below"))
      s.stop_unbalanced_force_below = stop->number("unbalanced_force_below", Range::positive());
    s.stop_kinetic_energy_below = extra_quantity(*stop, "kinetic_energy_below", kEnergy);
    if (stop->has("servo_within"))
      s.stop_servo_within = stop->number("servo_within", Range::positive());
  }
  return s;
}

}  // namespace

DemScene parse_dem_scene(const YAML::Node& document, const std::string& source_name) {
  io::Diagnostics diag;
  const ConfigNode root(document, diag, source_name);
  DemScene s;
  s.name = root.string("name");
  s.description = root.string_or("description", "");
  {
    YAML::Emitter out;
    out << document;
    s.source_yaml = out.c_str();
  }

  // Numerics: dynamics by default (no local damping), unlike the quasi-static protocols.
  if (const auto nu = root.optional_child("numerics")) {
    s.settings.local_damping = nu->number_or("local_damping", 0.0, Range::closed(0.0, 0.99));
    s.settings.dt_safety =
        nu->number_or("timestep_safety", 0.8, Range{0.0, kMaxTimestepSafety, true, false});
    s.settings.fixed_dt = nu->quantity_or("fixed_dt", Dim::Time, 0.0, Range::non_negative());
    s.settings.rotation = nu->boolean_or("rotation", true);
    s.settings.skin = nu->quantity_or("skin", Dim::Length, 0.0, Range::non_negative());
    s.settings.max_overlap_fraction =
        nu->number_or("max_overlap_fraction", 0.5, Range{0.0, 1.0, true, false});
    s.threads = static_cast<int>(nu->integer_or("threads", 0, Range::closed(0, 1024)));
  } else {
    s.settings.local_damping = 0.0;
  }
  s.settings.gravity = extra_vector(root, "gravity", kAcceleration);

  const ConfigNode contacts = root.child("contacts");
  const ConfigNode bb = contacts.child("ball_ball");
  const std::string model = bb.choice("model", {"linear", "linear_pbond"});
  s.ball_ball = exp::parse_linear_law(bb);
  if (model == "linear_pbond")
    s.bond = exp::parse_bond_law(bb.child("bond"));
  else if (bb.has("bond"))
    bb.diagnostics().error(bb.path_of("bond"), "a bond needs model: linear_pbond");
  std::optional<dem::LinearLaw> ball_wall;
  if (const auto bw = contacts.optional_child("ball_wall")) {
    bw->choice("model", {"linear"});
    ball_wall = exp::parse_linear_law(*bw);
  }
  // A wall's law: its own `contact`, else contacts.ball_wall.
  auto wall_law = [&](const ConfigNode& w) {
    if (const auto c = w.optional_child("contact")) {
      c->choice("model", {"linear"});
      return exp::parse_linear_law(*c);
    }
    if (!ball_wall)
      w.diagnostics().error(w.path(), "no contact law: give contact here or contacts.ball_wall");
    return ball_wall.value_or(dem::LinearLaw{});
  };

  for (const ConfigNode& b : root.list_or_empty("bodies")) s.bodies.push_back(parse_body(b));
  if (const auto p = root.optional_child("packing")) {
    s.packing = parse_packing(*p);
    s.seed = s.packing->seed;
  }
  if (s.bodies.empty() && !s.packing)
    diag.error("bodies", "the scene has no bodies: give bodies, packing or both");

  if (const auto walls = root.optional_child("walls")) {
    std::size_t k = 0;
    for (const ConfigNode& w : walls->list_or_empty("planes")) {
      DemPlaneSpec p;
      p.name = w.string_or("name", "plane" + std::to_string(k++));
      p.wall.point = quantity_vector(w, "point", Dim::Length);
      p.wall.normal = unit_normal(w);
      p.wall.speed = w.quantity_or("speed", Dim::Velocity, 0.0);
      p.wall.law = wall_law(w);
      p.wall.area = extra_quantity(w, "area", kArea).value_or(0.0);
      if (const auto sv = w.optional_child("servo")) {
        p.wall.servo = parse_servo(*sv);
        if (w.has("speed")) w.diagnostics().error(w.path_of("speed"), "a servo wall has no speed");
      }
      for (const DemPlaneSpec& q : s.planes)
        if (q.name == p.name) w.diagnostics().error(w.path_of("name"), "duplicate wall name");
      s.planes.push_back(p);
    }
    if (const auto c = walls->optional_child("cylinder")) {
      DemCylinderSpec cyl;
      cyl.name = c->string_or("name", "cylinder");
      const std::vector<double> centre = c->quantity_list("center", Dim::Length);
      if (centre.size() == 2) {
        cyl.wall.cx = centre[0];
        cyl.wall.cy = centre[1];
      } else if (c->has("center")) {
        c->diagnostics().error(c->path_of("center"), "expected [x, y] of the vertical axis");
      }
      cyl.wall.radius = c->quantity("radius", Dim::Length, Range::positive());
      cyl.wall.speed = c->quantity_or("speed", Dim::Velocity, 0.0);
      cyl.wall.law = wall_law(*c);
      if (c->has("height_between")) {
        const YAML::Node hb = c->raw()["height_between"];
        if (hb.IsSequence() && hb.size() == 2 && hb[0].IsScalar() && hb[1].IsScalar()) {
          cyl.height_between_a = hb[0].as<std::string>();
          cyl.height_between_b = hb[1].as<std::string>();
          for (const std::string& nm : {cyl.height_between_a, cyl.height_between_b})
            if (std::none_of(s.planes.begin(), s.planes.end(),
                             [&](const DemPlaneSpec& p) { return p.name == nm; }))
              c->diagnostics().error(c->path_of("height_between"), "no plane named \"" + nm + "\"");
        } else {
          c->diagnostics().error(c->path_of("height_between"), "expected [plane_a, plane_b]");
        }
      } else {
        cyl.wall.height = c->quantity("height", Dim::Length, Range::positive());
      }
      if (const auto sv = c->optional_child("servo")) cyl.wall.servo = parse_servo(*sv);
      s.cylinder = cyl;
    }
  }

  const std::vector<ConfigNode> stages = root.list("stages");
  for (std::size_t k = 0; k < stages.size(); ++k) s.stages.push_back(parse_stage(stages[k], k));
  if (stages.empty()) diag.error("stages", "at least one stage is required");
  const bool any_servo = std::any_of(s.planes.begin(), s.planes.end(),
                                     [](const DemPlaneSpec& p) { return p.wall.servo.enabled; }) ||
                         (s.cylinder && s.cylinder->wall.servo.enabled);
  for (std::size_t k = 0; k < s.stages.size(); ++k) {
    const std::string at = "stages[" + std::to_string(k) + "]";
    if (s.stages[k].install_bonds_gap && !s.bond)
      diag.error(at + ".install_bonds", "needs contacts.ball_ball.model: linear_pbond");
    if (s.stages[k].stop_servo_within && !any_servo)
      diag.error(at + ".stop.servo_within", "the scene has no servo wall");
  }

  if (const auto out = root.optional_child("output")) {
    s.output.every = out->integer_or("every", 100, Range::closed(1, 1e12));
    if (out->has("bodies")) {
      const YAML::Node b = out->raw()["bodies"];
      if (b.IsScalar() && b.as<std::string>() == "all") {
        s.output.all_bodies = true;
      } else if (b.IsSequence()) {
        for (std::size_t k = 0; k < b.size(); ++k) {
          long id = -1;
          try {
            id = b[k].as<long>();
          } catch (const YAML::Exception&) {
          }
          if (id < 0)
            out->diagnostics().error(out->path_of("bodies") + "[" + std::to_string(k) + "]",
                                     "expected a body id (0, 1, ...)");
          else
            s.output.body_ids.push_back(id);
        }
      } else {
        out->diagnostics().error(out->path_of("bodies"), "expected \"all\" or a list of body ids");
      }
    }
    s.output.walls = out->boolean_or("walls", false);
    s.output.energies = out->boolean_or("energies", false);
  }

  root.finish();
  io::throw_if_errors(diag, source_name);
  return s;
}

DemScene load_dem_scene(const std::string& file) {
  io::Diagnostics diag;
  const ConfigNode root = io::load_config_file(file, diag);
  return parse_dem_scene(root.raw(), file);
}

void build_world(const DemScene& scene, dem::World& world) {
  world.settings = scene.settings;
  world.ball_law = scene.ball_ball;
  if (scene.bond) world.bond_law = *scene.bond;
  for (const DemPlaneSpec& p : scene.planes) world.planes.push_back(p.wall);
  if (scene.cylinder) {
    dem::CylinderWall c = scene.cylinder->wall;
    for (std::size_t k = 0; k < scene.planes.size(); ++k) {
      if (scene.planes[k].name == scene.cylinder->height_between_a) c.height_plane_a = int(k);
      if (scene.planes[k].name == scene.cylinder->height_between_b) c.height_plane_b = int(k);
    }
    world.cylinder = c;
  }
  for (const DemBodySpec& b : scene.bodies)
    world.bodies.add_sphere(b.position, b.radius, b.density, b.velocity, b.spin, b.flags);

  if (scene.packing) {
    const DemPackingSpec& p = *scene.packing;
    std::mt19937_64 rng(static_cast<std::uint64_t>(p.seed));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> radii(static_cast<std::size_t>(p.count));
    for (double& r : radii) r = p.radius_min + (p.radius_max - p.radius_min) * u(rng);
    // Largest first: small balls fill the gaps the large ones leave.
    std::sort(radii.begin(), radii.end(), std::greater<>());
    const std::size_t first = world.bodies.size();
    for (std::size_t k = 0; k < radii.size(); ++k) {
      const double r = radii[k];
      bool placed = false;
      for (int attempt = 0; attempt < 10000 && !placed; ++attempt) {
        dem::Vec3 x;
        for (int d = 0; d < 3; ++d) {
          const double lo = p.box_min[d] + r, hi = p.box_max[d] - r;
          (d == 0 ? x.x : d == 1 ? x.y : x.z) = lo + (hi - lo) * u(rng);
        }
        placed = true;
        if (world.cylinder) {
          const double dx = x.x - world.cylinder->cx, dy = x.y - world.cylinder->cy;
          placed = std::sqrt(dx * dx + dy * dy) <= world.cylinder->radius - r;
        }
        for (std::size_t j = 0; j < world.bodies.size() && placed; ++j)
          placed = dem::norm(world.bodies.pos[j] - x) > world.bodies.radius[j] + r;
        if (placed) world.bodies.add_sphere(x, r, p.density);
      }
      if (!placed)
        throw std::runtime_error(
            "packing: placed only " + std::to_string(world.bodies.size() - first) + " of " +
            std::to_string(p.count) + " balls without overlap; enlarge the box or lower the count");
    }
  }
  for (long id : scene.output.body_ids)
    if (id >= static_cast<long>(world.bodies.size()))
      throw std::runtime_error("output.bodies: no body " + std::to_string(id) + " (the scene has " +
                               std::to_string(world.bodies.size()) + ")");
}

}  // namespace demcal::exp
