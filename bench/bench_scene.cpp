// Packing files, the timed scene and the servo compaction that makes a packing (the engine's
// version of the peers' pack_yade.py).
#include "bench_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <numeric>
#include <ostream>
#include <random>
#include <sstream>
#include <stdexcept>

#include "demcal/dem/neighbor_search.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/diagnostics.hpp"

namespace demcal::bench {

using dem::LinearLaw;
using dem::PlaneWall;
using dem::Vec3;
using dem::World;

double Packing::solid_volume() const {
  double v = 0.0;
  for (double r : radius) v += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return v;
}

double Packing::porosity() const {
  const double box_volume = (box[1] - box[0]) * (box[3] - box[2]) * (box[5] - box[4]);
  return 1.0 - solid_volume() / box_volume;
}

Packing read_packing(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw io::ConfigError("cannot open packing file " + path);
  Packing p;
  bool have_box = false;
  std::string line;
  long line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    if (line.rfind("# box", 0) == 0) {
      std::istringstream s(line.substr(5));
      for (double& v : p.box) s >> v;
      if (!s) throw io::ConfigError(path + ":" + std::to_string(line_no) + ": bad box line");
      have_box = true;
      continue;
    }
    if (line[0] == '#') {
      if (p.header.empty()) p.header = line;
      continue;
    }
    std::istringstream s(line);
    double x, y, z, r;
    if (!(s >> x >> y >> z >> r) || !(r > 0.0))
      throw io::ConfigError(path + ":" + std::to_string(line_no) +
                            ": expected 'x y z r' with r > 0");
    p.pos.push_back({x, y, z});
    p.radius.push_back(r);
  }
  if (!have_box) throw io::ConfigError(path + ": no '# box xlo xhi ylo yhi zlo zhi' line");
  if (p.pos.empty()) throw io::ConfigError(path + ": no balls");
  return p;
}

void write_packing(const std::string& path, const Packing& p) {
  std::string text = (p.header.empty() ? "# demcal packing" : p.header) + "\n";
  char line[160];
  std::snprintf(line, sizeof line, "# box %.9e %.9e %.9e %.9e %.9e %.9e\n", p.box[0], p.box[1],
                p.box[2], p.box[3], p.box[4], p.box[5]);
  text += line;
  for (std::size_t b = 0; b < p.size(); ++b) {
    std::snprintf(line, sizeof line, "%.9e %.9e %.9e %.9e\n", p.pos[b].x, p.pos[b].y, p.pos[b].z,
                  p.radius[b]);
    text += line;
  }
  io::write_text_atomic(path, text);  // a killed run leaves no half-written packing
}

namespace {

LinearLaw wall_law(const SceneParams& q) {
  LinearLaw w;
  w.direct_stiffness = true;
  w.kn_direct = q.kn;
  w.ks_direct = q.kn * q.ks_over_kn;
  w.friction = 0.0;
  w.beta_n = q.beta_n_wall;
  return w;
}

LinearLaw ball_law(const SceneParams& q, double mu) {
  LinearLaw b;
  b.direct_stiffness = true;
  b.kn_direct = q.kn;
  b.ks_direct = q.kn * q.ks_over_kn;
  b.friction = mu;
  b.beta_n = q.beta_n;
  b.beta_s = q.beta_s;
  return b;
}

void add_box(World& w, const std::array<double, 6>& box, const SceneParams& q) {
  const Vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int k = 0; k < 6; ++k) {
    PlaneWall p;
    p.normal = normals[k];
    const double c = box[k];
    p.point = Vec3{k / 2 == 0 ? c : 0.0, k / 2 == 1 ? c : 0.0, k / 2 == 2 ? c : 0.0};
    p.law = wall_law(q);
    w.planes.push_back(p);
  }
}

// Current wall faces from the planes of add_box.
std::array<double, 6> box_of(const World& w) {
  std::array<double, 6> b{};
  for (int k = 0; k < 6; ++k) b[k] = w.planes[k].point[k / 2];
  return b;
}

// Each plane's area from the current positions of the four planes around it.
void update_areas(World& w) {
  const auto b = box_of(w);
  const double lx = b[1] - b[0], ly = b[3] - b[2], lz = b[5] - b[4];
  const double area[3] = {ly * lz, lx * lz, lx * ly};
  for (int k = 0; k < 6; ++k) w.planes[k].area = area[k / 2];
}

}  // namespace

void morton_sort(Packing& p) {
  const std::vector<std::size_t> order = dem::morton_order(p.pos);
  Packing s = p;
  for (std::size_t k = 0; k < order.size(); ++k) {
    s.pos[k] = p.pos[order[k]];
    s.radius[k] = p.radius[order[k]];
  }
  p = std::move(s);
}

const char* model_name(Model m) {
  return m == Model::Linear ? "linear" : "linear_pbond";
}

World make_world(const Packing& packing, Model model, const SceneParams& q, long* bonds) {
  World w;
  w.bodies.reserve(packing.size());
  for (std::size_t b = 0; b < packing.size(); ++b)
    w.bodies.add_sphere(packing.pos[b], packing.radius[b], q.density);
  w.ball_law = ball_law(q, q.mu);
  add_box(w, packing.box, q);
  update_areas(w);
  w.planes[kTopPlane].speed = q.top_speed;
  w.settings.local_damping = 0.0;  // the peers' scene: viscous dashpots only
  w.settings.fixed_dt = q.dt;
  w.settings.skin = q.skin;
  w.settings.rotation = true;
  w.stage = "bench";
  if (model == Model::LinearPbond) {
    dem::ParallelBondLaw b;
    b.effective_modulus = q.bond_modulus;
    b.kappa = q.bond_kappa;
    b.tensile_strength = q.bond_strength;
    b.cohesion = q.bond_strength;
    b.friction_angle = q.bond_friction_deg * std::numbers::pi / 180.0;
    w.bond_law = b;
    const long n = w.install_bonds(0.0);
    if (bonds) *bonds = n;
  } else if (bonds) {
    *bonds = 0;
  }
  return w;
}

Packing make_packing(int n, unsigned seed, const SceneParams& q, std::ostream& log) {
  constexpr double kRMin = 2.5e-3, kRMax = 5.0e-3, kTarget = 1.0e5;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> radius_dist(kRMin, kRMax);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double spacing = 2.0 * kRMax + 0.2e-3;
  const int side = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(n)) - 1e-9));
  const double L = side * spacing;
  World w;
  w.bodies.reserve(n);
  for (int k = 0; k < n; ++k) {
    const int ix = k % side, iy = (k / side) % side, iz = k / (side * side);
    const double r = radius_dist(rng);
    const double room = 0.5 * spacing - r;
    const Vec3 x{(ix + 0.5) * spacing + room * unit(rng), (iy + 0.5) * spacing + room * unit(rng),
                 (iz + 0.5) * spacing + room * unit(rng)};
    w.bodies.add_sphere(x, r, q.density);
  }
  w.ball_law = ball_law(q, 0.0);
  add_box(w, {0.0, L, 0.0, L, 0.0, L}, q);
  for (PlaneWall& p : w.planes) {
    p.servo.enabled = true;
    p.servo.target_stress = kTarget;
    p.servo.max_speed = 0.5;
    // The engine's default gain (a = 0.5) sets a wall speed that would close the whole stress
    // error in one step; against a packed bed that overshoots and the walls chatter at about
    // 75 % of the target (measured, 500 balls). a = 0.05 converges.
    p.servo.gain_factor = 0.05;
  }
  w.settings.local_damping = 0.7;  // quasi-static compaction: settle fast
  w.settings.skin = q.skin;
  w.settings.fixed_dt = 0.0;  // automatic critical step, safety 0.8
  w.stage = "packing";
  auto mean_stress = [&] {
    double s = 0.0;
    for (const PlaneWall& p : w.planes) s += p.stress;
    return s / 6.0;
  };
  auto balanced = [&](double tol_unbalanced) {
    for (const PlaneWall& p : w.planes)
      if (std::abs(p.stress - kTarget) > 0.01 * kTarget) return false;
    return w.unbalanced_force_ratio() < tol_unbalanced;
  };
  auto run_until = [&](const char* phase, double tol_unbalanced, long max_steps) {
    long steps = 0;
    while (steps < max_steps) {
      for (int k = 0; k < 10; ++k) {
        update_areas(w);
        w.step(100);
      }
      steps += 1000;
      if (steps % 10000 == 0 || balanced(tol_unbalanced)) {
        Packing now;
        now.box = box_of(w);
        now.radius = w.bodies.radius;
        log << "  " << phase << " step " << w.step_count() << " dt " << w.dt() << " mean stress "
            << mean_stress() << " Pa, unbalanced " << w.unbalanced_force_ratio() << ", porosity "
            << now.porosity() << ", Z " << w.coordination_number() << std::endl;
      }
      if (balanced(tol_unbalanced)) return;
    }
    log << "  " << phase << ": stopped at the cap of " << max_steps << " steps" << std::endl;
  };
  log << "packing " << n << " balls, seed " << seed << ", lattice " << side << "^3, L0 " << L
      << " m" << std::endl;
  run_until("compaction (mu 0)", 0.01, 400000);
  w.set_ball_law(ball_law(q, q.mu));
  run_until("relaxation (mu 0.5)", 0.005, 200000);
  Packing p;
  p.box = box_of(w);
  p.pos = w.bodies.pos;
  p.radius = w.bodies.radius;
  std::ostringstream h;
  h << "# N " << n << " seed " << seed << " demcal dem_bench --make-pack (servo compaction, "
    << "100 kPa, mu 0 then 0.5); porosity " << p.porosity() << ", Z " << w.coordination_number();
  p.header = h.str();
  log << "packing done: " << w.step_count() << " steps, porosity " << p.porosity() << ", Z "
      << w.coordination_number() << std::endl;
  return p;
}

}  // namespace demcal::bench
