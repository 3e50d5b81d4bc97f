// `dem`: runs a generic DEM scene (dem_scene.hpp) stage by stage and writes the requested
// time series (body states, wall forces and stresses, energies) to DIR/dem.h5 and CSV. This is
// how verification cases run without C++; the scene format is in configs/scenes/verification/.
//   dem run SCENE.yaml [--out DIR] [--quiet]
// Exit codes (docs/exit_codes.md): 0 ok, 1 the run stopped on an engine guard (output up to
// then is written), 2 bad input, 3 the output cannot be written (checked before the run).
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "demcal/exp/dem_scene.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/csv.hpp"
#include "demcal/io/exit_code.hpp"
#include "demcal/io/hdf5_file.hpp"
#include "demcal/io/provenance.hpp"

using namespace demcal;

namespace {

constexpr const char* kConventions =
    "SI units; time from the start of the run; positions at time t, velocities and spins at the "
    "half step t - dt/2 (central differences), forces of the step that ended at t; wall normal "
    "force and stress compression positive; gravity_potential relative to the initial state";

int usage(const std::string& why) {
  std::cerr << "dem: " << why << "\n"
            << "usage: dem run SCENE.yaml [--out DIR] [--quiet]\n";
  return io::kExitBadInput;
}

// Named columns growing one row per sample.
struct Series {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  explicit Series(std::vector<std::string> n) : names(std::move(n)), columns(names.size()) {}
  void add(const std::vector<double>& row) {
    for (std::size_t c = 0; c < columns.size(); ++c) columns[c].push_back(row[c]);
  }
};

const std::vector<std::string> kBodyColumns = {
    "time_s", "step",     "stage",    "id",       "x_m",  "y_m",  "z_m",  "vx_m_s",  "vy_m_s",
    "vz_m_s", "wx_rad_s", "wy_rad_s", "wz_rad_s", "fx_N", "fy_N", "fz_N", "radius_m"};
const std::vector<std::string> kWallColumns = {
    "time_s",   "step",      "stage", "wall", "px_m", "py_m",           "pz_m",
    "radius_m", "speed_m_s", "fx_N",  "fy_N", "fz_N", "normal_force_N", "stress_Pa"};
const std::vector<std::string> kEnergyColumns = {
    "time_s", "step", "stage", "kinetic_J", "strain_J", "gravity_potential_J", "total_J"};

// Samples the world's state as the output request asks.
class Recorder {
 public:
  Recorder(const exp::DemScene& scene, const dem::World& world) : scene_(scene) {
    if (scene.output.all_bodies)
      for (std::size_t i = 0; i < world.bodies.size(); ++i) ids_.push_back(long(i));
    else
      ids_ = scene.output.body_ids;
    for (std::size_t i = 0; i < ids_.size(); ++i) bodies_.emplace_back(kBodyColumns);
    for (std::size_t i = 0; i < world.planes.size() + (world.cylinder ? 1 : 0); ++i)
      walls_.emplace_back(kWallColumns);
    pos0_ = world.bodies.pos;
  }

  void sample(const dem::World& w, std::size_t stage) {
    if (w.step_count() == last_step_) return;
    last_step_ = w.step_count();
    const double t = w.time(), step = double(w.step_count()), st = double(stage);
    const dem::Bodies& b = w.bodies;
    for (std::size_t k = 0; k < ids_.size(); ++k) {
      const std::size_t i = std::size_t(ids_[k]);
      bodies_[k].add({t, step, st, double(i), b.pos[i].x, b.pos[i].y, b.pos[i].z, b.vel[i].x,
                      b.vel[i].y, b.vel[i].z, b.omega[i].x, b.omega[i].y, b.omega[i].z,
                      b.force[i].x, b.force[i].y, b.force[i].z, b.radius[i]});
    }
    if (scene_.output.walls) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      for (std::size_t k = 0; k < w.planes.size(); ++k) {
        const dem::PlaneWall& p = w.planes[k];
        walls_[k].add({t, step, st, double(k), p.point.x, p.point.y, p.point.z, nan, p.speed,
                       p.force.x, p.force.y, p.force.z, p.normal_force, p.stress});
      }
      if (w.cylinder) {
        const dem::CylinderWall& c = *w.cylinder;
        walls_.back().add({t, step, st, double(w.planes.size()), c.cx, c.cy, nan, c.radius, c.speed,
                           nan, nan, nan, c.normal_force, c.stress});
      }
    }
    if (scene_.output.energies) {
      const dem::Energies e = w.energies();
      double pot = 0.0;
      for (std::size_t i = 0; i < b.size(); ++i)
        pot -= b.mass[i] * dem::dot(w.settings.gravity, b.pos[i] - pos0_[i]);
      energies_.add({t, step, st, e.kinetic, e.strain, pot, e.kinetic + e.strain + pot});
    }
  }

  void write(const std::string& dir, const dem::World& w, io::Provenance prov,
             const std::vector<std::vector<std::string>>& stage_log,
             const std::string& failure) const {
    io::ensure_directory(dir);
    io::H5Writer h5(dir + "/dem.h5");
    prov.input_yaml = scene_.source_yaml;
    prov.seed = scene_.seed;
    io::write_provenance(h5, "/provenance", prov);
    h5.write_attr("/", "scene", scene_.name);
    h5.write_attr("/", "description", scene_.description);
    h5.write_attr("/", "conventions", kConventions);
    h5.write_attr("/", "failure", failure);
    h5.write_attr("/", "bodies", static_cast<long long>(w.bodies.size()));
    for (std::size_t k = 0; k < stage_log.size(); ++k) {
      const std::string g = "/stages/" + std::to_string(k);
      h5.write_attr(g, "name", stage_log[k][0]);
      h5.write_attr(g, "end", stage_log[k][1]);
    }
    for (std::size_t k = 0; k < ids_.size(); ++k)
      h5.write_table("/bodies", std::to_string(ids_[k]), bodies_[k].names, bodies_[k].columns);
    if (scene_.output.walls) {
      for (std::size_t k = 0; k < scene_.planes.size(); ++k)
        h5.write_table("/walls", scene_.planes[k].name, walls_[k].names, walls_[k].columns);
      if (scene_.cylinder)
        h5.write_table("/walls", scene_.cylinder->name, walls_.back().names, walls_.back().columns);
    }
    if (scene_.output.energies) h5.write_table("/", "energies", energies_.names, energies_.columns);
    h5.commit();

    std::string head = "# demcal dem " + scene_.name + "; " + kConventions + "\n# stage:";
    for (std::size_t k = 0; k < stage_log.size(); ++k)
      head += " " + std::to_string(k) + " = " + stage_log[k][0];
    head += "\n";
    if (!ids_.empty()) {
      Series all(kBodyColumns);
      for (const Series& s : bodies_)
        for (std::size_t c = 0; c < s.columns.size(); ++c)
          all.columns[c].insert(all.columns[c].end(), s.columns[c].begin(), s.columns[c].end());
      io::write_text_atomic(dir + "/bodies.csv", head + io::to_csv(all.names, all.columns));
    }
    if (scene_.output.walls && !walls_.empty()) {
      std::string names = "# wall:";
      for (std::size_t k = 0; k < scene_.planes.size(); ++k)
        names += " " + std::to_string(k) + " = " + scene_.planes[k].name;
      if (scene_.cylinder)
        names += " " + std::to_string(scene_.planes.size()) + " = " + scene_.cylinder->name;
      Series all(kWallColumns);
      for (const Series& s : walls_)
        for (std::size_t c = 0; c < s.columns.size(); ++c)
          all.columns[c].insert(all.columns[c].end(), s.columns[c].begin(), s.columns[c].end());
      io::write_text_atomic(dir + "/walls.csv",
                            head + names + "\n" + io::to_csv(all.names, all.columns));
    }
    if (scene_.output.energies)
      io::write_text_atomic(dir + "/energies.csv",
                            head + io::to_csv(energies_.names, energies_.columns));
  }

 private:
  const exp::DemScene& scene_;
  std::vector<long> ids_;
  std::vector<Series> bodies_, walls_;
  Series energies_{kEnergyColumns};
  std::vector<dem::Vec3> pos0_;
  long last_step_ = -1;
};

bool any_contact(const dem::World& w) {
  for (double fn : w.contacts().fn)
    if (fn > 0.0) return true;
  for (const dem::PlaneWall& p : w.planes)
    if (p.normal_force != 0.0) return true;
  return w.cylinder && w.cylinder->normal_force != 0.0;
}

bool servo_within(const dem::World& w, double tol) {
  auto ok = [&](const dem::Servo& s, double stress) {
    return !s.enabled || std::abs(stress - s.target_stress) <= tol * std::abs(s.target_stress);
  };
  for (const dem::PlaneWall& p : w.planes)
    if (!ok(p.servo, p.stress)) return false;
  return !w.cylinder || ok(w.cylinder->servo, w.cylinder->stress);
}

// Runs one stage; returns why it ended.
std::string run_stage(dem::World& w, const exp::DemStageSpec& st, std::size_t index, Recorder& rec,
                      long every) {
  w.stage = st.name;
  if (st.install_bonds_gap) {
    const long n = w.install_bonds(*st.install_bonds_gap);
    std::printf("  %s: installed %ld bonds (gap %g m)\n", st.name.c_str(), n,
                *st.install_bonds_gap);
  }
  rec.sample(w, index);
  const long step_end = st.steps > 0 ? w.step_count() + st.steps : -1;
  const double t_end = st.time > 0.0 ? w.time() + st.time : -1.0;
  bool touched = false;
  for (long k = 1;; ++k) {
    w.step(1);
    if (w.step_count() % every == 0) rec.sample(w, index);
    if (step_end >= 0 && w.step_count() >= step_end) return "steps";
    // Half a step of tolerance so that time = n dt is not missed by rounding.
    if (t_end >= 0.0 && w.time() >= t_end - 0.5 * w.dt()) return "time";
    if (st.stop_when_separated) {
      const bool c = any_contact(w);
      if (c) touched = true;
      if (touched && !c) return "separated";
    }
    if (k % st.check_every != 0) continue;
    if (st.stop_unbalanced_force_below) {
      const double r = w.unbalanced_force_ratio();
      if (std::isfinite(r) && r < *st.stop_unbalanced_force_below) return "unbalanced_force";
    }
    if (st.stop_kinetic_energy_below && w.kinetic_energy() < *st.stop_kinetic_energy_below)
      return "kinetic_energy";
    if (st.stop_servo_within && servo_within(w, *st.stop_servo_within)) return "servo";
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::cout << io::version_line("dem") << std::endl;
  if (argc < 2) return usage("a command is required");
  if (std::string(argv[1]) != "run") return usage("unknown command " + std::string(argv[1]));
  std::string scene_file, out_dir;
  bool quiet = false;
  for (int k = 2; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--out") {
      if (k + 1 >= argc) return usage("--out needs a value");
      out_dir = argv[++k];
    } else if (a == "--quiet") {
      quiet = true;
    } else if (a.starts_with("--") || !scene_file.empty()) {
      return usage("unexpected argument " + a);
    } else {
      scene_file = a;
    }
  }
  if (scene_file.empty()) return usage("SCENE.yaml is required");

  exp::DemScene scene;
  dem::World world;
  try {
    scene = exp::load_dem_scene(scene_file);
    exp::build_world(scene, world);
  } catch (const std::exception& e) {
    std::cerr << "dem: " << e.what() << "\n";
    return io::kExitBadInput;
  }
  try {
    if (!out_dir.empty()) io::ensure_directory(out_dir);  // before the run, not after it
  } catch (const std::exception& e) {
    std::cerr << "dem: " << e.what() << "\n";
    return io::exit_code_for(e);
  }
  if (scene.threads > 0) omp_set_num_threads(scene.threads);
  std::printf("scene %s: %zu bodies, %zu planes%s, %zu stage(s)\n", scene.name.c_str(),
              world.bodies.size(), world.planes.size(), world.cylinder ? " + cylinder" : "",
              scene.stages.size());

  Recorder rec(scene, world);
  std::vector<std::vector<std::string>> stage_log;
  std::string failure;
  int rc = io::kExitOk;
  for (std::size_t k = 0; k < scene.stages.size(); ++k) {
    const exp::DemStageSpec& st = scene.stages[k];
    const long s0 = world.step_count();
    try {
      const std::string why = run_stage(world, st, k, rec, scene.output.every);
      rec.sample(world, k);
      stage_log.push_back({st.name, why});
      if (!quiet)
        std::printf("  stage %-12s %9ld steps  t = %.6g s  dt = %.4g s  ended by %s\n",
                    st.name.c_str(), world.step_count() - s0, world.time(), world.dt(),
                    why.c_str());
    } catch (const std::exception& e) {
      failure = e.what();
      stage_log.push_back({st.name, "error"});
      std::cerr << "dem: stage " << st.name << ": " << failure << "\n";
      rc = io::kExitRunFailed;
      break;
    }
  }
  if (!quiet && rc == 0) {
    const dem::Energies e = world.energies();
    std::printf("end: kinetic %.6g J, strain %.6g J, %ld contacts slots, %ld rebuilds\n", e.kinetic,
                e.strain, long(world.contacts().size()), world.rebuilds());
    for (std::size_t k = 0; k < world.planes.size(); ++k)
      std::printf("  wall %-10s normal force %.6g N, stress %.6g Pa\n",
                  scene.planes[k].name.c_str(), world.planes[k].normal_force,
                  world.planes[k].stress);
    if (world.cylinder)
      std::printf("  wall %-10s radius %.6g m, stress %.6g Pa\n", scene.cylinder->name.c_str(),
                  world.cylinder->radius, world.cylinder->stress);
  }
  if (out_dir.empty()) {
    std::cout << "no --out: nothing written\n";
    return rc;
  }
  try {
    rec.write(out_dir, world, io::make_provenance("dem", argc, argv), stage_log, failure);
    std::cout << "wrote " << out_dir << "/dem.h5\n";
  } catch (const std::exception& e) {
    std::cerr << "dem: cannot write output: " << e.what() << "\n";
    return io::kExitIoError;
  }
  return rc;
}
