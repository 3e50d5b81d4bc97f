// stability_map: where the engine stays stable and accurate. A small seeded box test (a dense
// packing between six planes, the top platen pressing in at constant speed, the four lateral
// walls under servo at 100 kPa) is run for the linear and the parallel-bond model over the
// timestep safety factor crossed with one-at-a-time sweeps of the stiffness ratio, the radius
// ratio, kappa*, the local damping, the servo gain and the platen speed. Each point records
// whether the run finished (no guard fired), the energy balance, the servo error and the platen
// stress against the same point at safety 0.2. Writes a CSV and the Markdown report;
// `--check CSV` reruns a small slice and fails if a point the CSV calls stable is not.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "demcal/dem/world.hpp"
#include "demcal/exp/scene.hpp"
#include "demcal/exp/triaxial.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/provenance.hpp"

namespace {

using namespace demcal;
using dem::Vec3;
using dem::World;

constexpr double kPi = std::numbers::pi;
constexpr double kRho = 2150.0;
constexpr double kSigma = 1e5;     // Pa, the lateral servo target and the packing's pressure
constexpr double kModulus = 1e8;   // Pa, ball-ball E*
constexpr double kRmax = 0.006;    // m, the largest ball
constexpr int kBalls = 160;        // per packing
constexpr double kStrain = 0.004;  // axial strain of each test
constexpr double kRefSafety = 0.2;

enum class Model { Linear, Pbond };
const char* model_name(Model m) {
  return m == Model::Linear ? "linear" : "linear_pbond";
}

// One point of the map.
struct Point {
  Model model = Model::Linear;
  std::string sweep = "base";  // the parameter varied (besides the safety factor)
  double safety = 0.8;
  double stiffness_ratio = 1.0;  // linear: wall E* / ball E*; pbond: bond E* / ball E*
  double radius_ratio = 2.0;     // r_max / r_min
  double kappa = 1.0;
  double damping = 0.7;
  double servo_gain = 0.5;
  double inertial = 1e-3;  // platen speed as the inertial number eps_dot d50 sqrt(rho / p)
  bool elastic = false;    // mu = 0 and no damping: the energy must be conserved
};

struct Outcome {
  bool finished = false;
  std::string failure;
  long steps = 0;
  double dt = 0;
  double stress = 0;          // mean top-platen stress over the last fifth of the test, Pa
  double servo_error = 0;     // worst lateral |sigma / target - 1| over the second half
  double energy_created = 0;  // max(E - E0 - W) / (E0 + max |W|), >= 0
  double energy_drift = 0;    // max |E - E0 - W| / (E0 + max |W|) (meaningful when elastic)
  double seconds = 0;
};

// A dense packing for a radius ratio: random loose placement, then frictionless damped
// compaction by three servo walls to kSigma. Seeded; shared by every point of that ratio.
struct Packing {
  World world;
  double d50 = 0;  // m, by mass
  double box = 0;  // m
};

Packing make_packing(double radius_ratio, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double rmin = kRmax / radius_ratio;
  std::vector<double> radii(kBalls);
  for (double& r : radii) r = rmin * std::pow(radius_ratio, u(rng));
  std::sort(radii.begin(), radii.end(), std::greater<>());
  double vs = 0;
  for (double r : radii) vs += 4.0 / 3.0 * kPi * r * r * r;
  Packing p;
  p.box = std::cbrt(vs / 0.25);
  // d50 by mass.
  {
    double acc = 0;
    for (auto it = radii.rbegin(); it != radii.rend(); ++it) {
      acc += std::pow(*it, 3);
      if (acc >= 0.5 * vs / (4.0 / 3.0 * kPi)) {
        p.d50 = 2 * *it;
        break;
      }
    }
  }
  World& w = p.world;
  w.settings.local_damping = 0.7;
  w.ball_law.effective_modulus = kModulus;
  w.ball_law.friction = 0.0;
  const double L = p.box;
  const Vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const Vec3& n : normals) {
    dem::PlaneWall pl;
    pl.normal = n;
    pl.point = Vec3{n.x < 0 ? L : 0.0, n.y < 0 ? L : 0.0, n.z < 0 ? L : 0.0};
    pl.law = w.ball_law;
    pl.area = L * L;
    w.planes.push_back(pl);
  }
  for (double r : radii) {
    for (int attempt = 0; attempt < 5000; ++attempt) {
      const Vec3 x{r + (L - 2 * r) * u(rng), r + (L - 2 * r) * u(rng), r + (L - 2 * r) * u(rng)};
      bool ok = true;
      for (std::size_t k = 0; k < w.bodies.size() && ok; ++k)
        ok = dem::norm(w.bodies.pos[k] - x) > w.bodies.radius[k] + r;
      if (ok) {
        w.bodies.add_sphere(x, r, kRho);
        break;
      }
    }
  }
  w.stage = "packing";
  for (int k : {1, 3, 5}) {
    w.planes[k].servo.enabled = true;
    w.planes[k].servo.target_stress = kSigma;
    w.planes[k].servo.max_speed = 0.5;
  }
  for (int round = 0; round < 60; ++round) {
    w.step(500);
    double worst = 0;
    for (int k : {1, 3, 5}) worst = std::max(worst, std::abs(w.planes[k].stress / kSigma - 1));
    if (round >= 10 && worst < 0.01 && w.unbalanced_force_ratio() < 0.01) break;
  }
  for (dem::PlaneWall& pl : w.planes) {
    pl.servo.enabled = false;
    pl.speed = 0;
  }
  for (Vec3& v : w.bodies.vel) v = {};
  for (Vec3& v : w.bodies.omega) v = {};
  return p;
}

Outcome run_point(const Packing& pack, const Point& pt) {
  const auto t0 = std::chrono::steady_clock::now();
  Outcome out;
  World w = pack.world;
  w.stage = "stability map";
  w.settings.dt_safety = pt.safety;
  w.settings.local_damping = pt.elastic ? 0.0 : pt.damping;
  // The guards that stop a run are the map's subject: overlap, non-finite and energy stay on.
  w.ball_law.effective_modulus = kModulus;
  w.ball_law.kappa = pt.kappa;
  w.ball_law.friction = pt.elastic ? 0.0 : 0.5;
  dem::LinearLaw wall = w.ball_law;
  wall.friction = 0.0;
  if (pt.model == Model::Linear) wall.effective_modulus = kModulus * pt.stiffness_ratio;
  for (dem::PlaneWall& pl : w.planes) pl.law = wall;
  w.set_ball_law(w.ball_law);
  try {
    if (pt.model == Model::Pbond) {
      dem::ParallelBondLaw b;
      b.effective_modulus = kModulus * pt.stiffness_ratio;
      b.kappa = pt.kappa;
      b.tensile_strength = b.cohesion = 1e12;  // no breakage: the bonded springs are measured
      w.bond_law = b;
      w.install_bonds(0.0);
    }
    const double L = pack.box;
    const double eps_dot = pt.inertial * std::sqrt(kSigma / kRho) / pack.d50;
    const double v_platen = eps_dot * L;
    const double vmax = std::max(0.05, 20.0 * eps_dot * L);  // the protocol's servo cap rule
    for (int k : {0, 1, 2, 3}) {
      dem::Servo& s = w.planes[k].servo;
      s.enabled = true;
      s.target_stress = kSigma;
      s.gain_factor = pt.servo_gain;
      s.max_speed = vmax;
    }
    w.planes[5].speed = v_platen;
    w.step(1);  // sets dt
    const long steps = std::max(10L, std::lround(kStrain / (eps_dot * w.dt())));
    const long every = std::max(1L, steps / 200);
    const dem::Energies e0 = w.energies();
    const double w0 = w.guards().external_work();
    const double E0 = e0.kinetic + e0.strain;
    double max_work = 0, max_created = -1e300, max_abs = 0;
    double stress_sum = 0;
    long stress_n = 0;
    for (long done = 0; done < steps;) {
      const long chunk = std::min(every, steps - done);
      w.step(chunk);
      done += chunk;
      const dem::Energies e = w.energies();
      const double work = w.guards().external_work() - w0;
      max_work = std::max(max_work, std::abs(work));
      const double bal = e.kinetic + e.strain - E0 - work;
      max_created = std::max(max_created, bal);
      max_abs = std::max(max_abs, std::abs(bal));
      if (done >= steps / 2)
        for (int k : {0, 1, 2, 3})
          out.servo_error = std::max(out.servo_error, std::abs(w.planes[k].stress / kSigma - 1.0));
      if (done >= 4 * steps / 5) {
        stress_sum += w.planes[5].stress;
        ++stress_n;
      }
    }
    const double scale = E0 + max_work;
    out.energy_created = std::max(0.0, max_created) / scale;
    out.energy_drift = max_abs / scale;
    out.stress = stress_n ? stress_sum / static_cast<double>(stress_n) : 0.0;
    out.finished = true;
  } catch (const dem::DemError& e) {
    out.failure = e.what();
  }
  out.steps = w.step_count() - pack.world.step_count();
  out.dt = w.dt();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

// The sweeps, each crossed with the safety factors. Base values: the engine's defaults and
// the `dem` scenes' (damping 0.7, servo gain 0.5, kappa* 1, inertial number 1e-3).
std::vector<Point> full_map(const std::vector<double>& safeties) {
  std::vector<Point> pts;
  for (Model m : {Model::Linear, Model::Pbond}) {
    auto add = [&](const std::string& sweep, auto set, const std::vector<double>& values) {
      for (double v : values)
        for (double s : safeties) {
          Point p;
          p.model = m;
          p.sweep = sweep;
          p.safety = s;
          set(p, v);
          pts.push_back(p);
        }
    };
    add("base", [](Point&, double) {}, {0.0});
    add("elastic", [](Point& p, double) { p.elastic = true; }, {0.0});
    add(
        "stiffness_ratio", [](Point& p, double v) { p.stiffness_ratio = v; },
        m == Model::Linear ? std::vector<double>{10, 100, 1000}
                           : std::vector<double>{0.00175, 0.1, 10, 100});
    add("radius_ratio", [](Point& p, double v) { p.radius_ratio = v; }, {1.0, 5.0, 11.0});
    add("kappa", [](Point& p, double v) { p.kappa = v; }, {0.5, 2.0, 4.0});
    add("damping", [](Point& p, double v) { p.damping = v; }, {0.0, 0.3, 0.9});
    add("servo_gain", [](Point& p, double v) { p.servo_gain = v; }, {0.1, 1.0, 1.5, 2.0, 4.0});
    add("inertial_number", [](Point& p, double v) { p.inertial = v; }, {1e-4, 3e-3, 1e-2, 1e-1});
  }
  return pts;
}

std::string key(const Point& p) {
  std::ostringstream k;
  k << model_name(p.model) << "|" << p.sweep << "|" << p.stiffness_ratio << "|" << p.radius_ratio
    << "|" << p.kappa << "|" << p.damping << "|" << p.servo_gain << "|" << p.inertial << "|"
    << p.elastic;
  return k.str();
}

// The rules (stated in the report). Stable: no guard stopped the run and it created at most
// 5 % energy (of E0 plus the largest wall work); a bounded instability, held down by damping
// or by contacts opening, shows there first. Accurate: stable, at most 1 % energy created
// (2 % drift when elastic), the lateral stress within 5 % of the target over the second half,
// and the platen stress within 2 % of the same point at safety 0.2.
constexpr double kStableCreated = 0.05, kAccurateCreated = 0.01, kElasticDrift = 0.02;
constexpr double kServoTolerance = 0.05, kStressTolerance = 0.02;

struct Verdict {
  bool stable = false, accurate = false;
  double stress_error = 0;
  std::string why;  // what broke
};

Verdict judge(const Point& p, const Outcome& o, const Outcome* ref) {
  Verdict v;
  if (!o.finished) {
    const std::string& f = o.failure;
    v.why = f.find("overlap") != std::string::npos          ? "overlap guard"
            : f.find("non-finite") != std::string::npos     ? "non-finite"
            : f.find("kinetic energy") != std::string::npos ? "energy guard"
            : f.find("servo") != std::string::npos          ? "servo guard"
            : f.find("escaped") != std::string::npos        ? "escape guard"
                                                            : "error";
    return v;
  }
  if (o.energy_created > kStableCreated) {
    v.why = "energy created";
    return v;
  }
  v.stable = true;
  if (ref && ref->finished && ref->stress != 0)
    v.stress_error = std::abs(o.stress / ref->stress - 1.0);
  std::vector<std::string> bad;
  if (o.energy_created > kAccurateCreated) bad.push_back("energy created");
  if (p.elastic && o.energy_drift > kElasticDrift) bad.push_back("energy drift");
  // Undamped and frictionless, the lateral stress rings with elastic waves that no step
  // cures (3.1 % at safety 0.5 in the linear elastic row): the servo rule is for damped runs.
  if (!p.elastic && o.servo_error > kServoTolerance) bad.push_back("servo error");
  if (!ref || !ref->finished)
    bad.push_back("no reference");
  else if (v.stress_error > kStressTolerance)
    bad.push_back("stress");
  v.accurate = bad.empty();
  for (const std::string& b : bad) v.why += (v.why.empty() ? "" : "+") + b;
  return v;
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

struct Row {
  Point p;
  Outcome o;
  Verdict v;
};

std::string csv_text(const std::vector<Row>& rows) {
  std::ostringstream c;
  c << "model,sweep,safety,stiffness_ratio,radius_ratio,kappa,damping,servo_gain,"
       "inertial_number,elastic,stable,accurate,why,steps,dt_s,stress_Pa,stress_error,"
       "servo_error,energy_created,energy_drift,seconds\n";
  for (const Row& r : rows)
    c << model_name(r.p.model) << ',' << r.p.sweep << ',' << r.p.safety << ','
      << r.p.stiffness_ratio << ',' << r.p.radius_ratio << ',' << r.p.kappa << ',' << r.p.damping
      << ',' << r.p.servo_gain << ',' << r.p.inertial << ',' << r.p.elastic << ',' << r.v.stable
      << ',' << r.v.accurate << ',' << r.v.why << ',' << r.o.steps << ',' << r.o.dt << ','
      << r.o.stress << ',' << r.v.stress_error << ',' << r.o.servo_error << ','
      << r.o.energy_created << ',' << r.o.energy_drift << ',' << r.o.seconds << '\n';
  return c.str();
}

struct Map {
  std::vector<Row> rows;
  double seconds = 0;
};

Map run_map(const std::vector<Point>& pts, bool verbose) {
  const auto t0 = std::chrono::steady_clock::now();
  std::map<double, Packing> packs;
  std::map<std::string, Outcome> refs;
  Map map;
  for (const Point& p : pts) {
    if (!packs.count(p.radius_ratio))
      packs.emplace(p.radius_ratio, make_packing(p.radius_ratio, 7));
    const Packing& pack = packs.at(p.radius_ratio);
    const std::string k = key(p);
    if (!refs.count(k)) {
      Point r = p;
      r.safety = kRefSafety;
      refs[k] = run_point(pack, r);
    }
    Row row{p, run_point(pack, p), {}};
    row.v = judge(p, row.o, &refs[k]);
    if (verbose)
      std::fprintf(stderr, "%-12s %-16s safety %.2f  %s  %s\n", model_name(p.model),
                   p.sweep.c_str(), p.safety,
                   row.v.accurate ? "accurate"
                   : row.v.stable ? "stable  "
                                  : "UNSTABLE",
                   row.v.why.c_str());
    map.rows.push_back(row);
  }
  map.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return map;
}

// The value of the parameter a point sweeps, as text ("" for base and elastic).
std::string swept(const Point& p) {
  std::ostringstream v;
  if (p.sweep == "stiffness_ratio") v << p.stiffness_ratio;
  if (p.sweep == "radius_ratio") v << p.radius_ratio;
  if (p.sweep == "kappa") v << p.kappa;
  if (p.sweep == "damping") v << p.damping;
  if (p.sweep == "servo_gain") v << p.servo_gain;
  if (p.sweep == "inertial_number") v << p.inertial;
  return v.str();
}

// The CSV row key of a point (its parameters as the CSV prints them).
std::string row_key(const Point& p) {
  std::ostringstream k;
  k << model_name(p.model) << ',' << p.sweep << ',' << p.safety << ',' << p.stiffness_ratio << ','
    << p.radius_ratio << ',' << p.kappa << ',' << p.damping << ',' << p.servo_gain << ','
    << p.inertial << ',' << p.elastic;
  return k.str();
}

struct Config {  // one row of the tables: a model, a sweep and its value, over the safeties
  Model model;
  std::string sweep, value;
  std::vector<const Row*> rows;  // by increasing safety
};

std::vector<Config> configs(const Map& map) {
  std::vector<Config> out;
  for (const Row& r : map.rows) {
    const std::string v = swept(r.p);
    if (out.empty() || out.back().model != r.p.model || out.back().sweep != r.p.sweep ||
        out.back().value != v)
      out.push_back({r.p.model, r.p.sweep, v, {}});
    out.back().rows.push_back(&r);
  }
  return out;
}

// The largest safety factor up to which every run of a config is stable (accurate); 0: none.
double largest(const Config& c, bool accurate) {
  double s = 0;
  for (const Row* r : c.rows) {
    if (!(accurate ? r->v.accurate : r->v.stable)) break;
    s = r->p.safety;
  }
  return s;
}

std::string cell(const Row& r) {
  if (r.v.accurate) return "A";
  if (r.v.stable) return "s: " + r.v.why;
  return "**U**: " + r.v.why;
}

std::string report_text(const Map& map, const std::vector<double>& safeties,
                        const std::string& command, double total_seconds, double cpu_seconds) {
  std::ostringstream m;
  const std::vector<Config> cs = configs(map);
  m << "# Stability map of the engine\n\n"
    << "Regenerate (one thread; this run took " << fmt("%.0f", cpu_seconds) << " CPU seconds, "
    << fmt("%.0f", total_seconds)
    << " s wall on a 2-core host shared with other jobs; of the wall time "
    << fmt("%.0f", map.seconds) << " s for the box map's " << map.rows.size()
    << " points plus one reference per row, the rest for the triaxial slice):\n\n```sh\n"
    << command << "\n```\n\n"
    << "It writes `stability_map.csv` (every point and figure) and this file; "
       "`stability_map --check reports/stability/stability_map.csv` reruns a slice and fails "
       "when a point called stable here is not (CTest `stability_map_slice`).\n\n"
    << "## The test\n\n"
    << "A seeded dense packing of " << kBalls << " balls (radii log-uniform over the radius ratio, "
    << "the largest " << 1e3 * kRmax << " mm, density " << kRho
    << " kg/m3), made by frictionless "
       "servo compaction to "
    << kSigma / 1e3
    << " kPa in a box of six planes. Each point then sets its parameters, "
       "holds the four lateral walls at "
    << kSigma / 1e3 << " kPa by servo and presses the top platen in at constant speed to "
    << 100 * kStrain
    << " % axial strain. Base values (the engine's and the dem scenes' "
       "defaults): ball E* "
    << kModulus / 1e6
    << " MPa, mu 0.5, kappa* 1, local damping 0.7, servo gain 0.5 (speed cap "
       "max(0.05 m/s, 20 eps_dot H) as in the protocol), radius ratio 2, walls as stiff as the "
       "balls, platen speed from the inertial number I = eps_dot d50 sqrt(rho / p) = 1e-3. "
       "`elastic`: mu 0 and no damping, where the energy balance must close. The parallel-bond "
       "model bonds every touching pair (bond E* = ball E*, kappa* 1, strengths 1e12 Pa so no "
       "bond breaks: the bonded springs are what is measured).\n\n"
    << "Swept one at a time, each against the timestep safety factor (dt = safety * min "
       "sqrt(m / k_sum), the engine's automatic step; default 0.8):\n\n"
    << "- `stiffness_ratio`: linear, wall E* / ball E* (the ball-wall kn is twice that ratio "
       "times the ball-ball kn of equal balls); parallel bond, bond E* / ball E* (the paper's "
       "0.35 MPa / 200 MPa is 0.00175).\n"
    << "- `radius_ratio` r_max / r_min, 1 to 11 (the paper's grading spans 11).\n"
    << "- `kappa` = kn / ks (also the bond's kappa* for the bonded model).\n"
    << "- `damping`: local damping alpha.\n"
    << "- `servo_gain`: a in G = a A / (k_wall dt). One step moves the wall by a (F_target - F) "
       "/ k_wall, so a = 1 closes the error in one step and a >= 2 overshoots by as much as it "
       "corrects: the servo's own limit.\n"
    << "- `inertial_number`: the platen speed. The fidelity levels allow I up to 2.5e-3 (ci), "
       "3e-3 (fast) and 1e-3 (standard and above).\n\n"
    << "## Rules\n\n"
    << "Energy balance: E = kinetic + strain energy, W = work done by the walls (integrated "
       "every step by the engine's guard monitor); created = max over the run of (E - E0 - W), "
       "over E0 + max |W|. Damping and sliding only take energy, so a positive value is "
       "numerical.\n\n"
    << "- **stable**: no guard stopped the run (overlap, non-finite, energy, escape) and at most "
    << 100 * kStableCreated << " % energy was created.\n"
    << "- **accurate (A)**: stable, at most " << 100 * kAccurateCreated
    << " % energy created (elastic points: |E - E0 - W| at most " << 100 * kElasticDrift
    << " %), the worst lateral |sigma / target - 1| over the second half at most "
    << 100 * kServoTolerance
    << " % (not for elastic points, where undamped elastic waves make the lateral stress ring), "
       "and the platen stress over the last fifth within "
    << 100 * kStressTolerance << " % of the same point at safety " << kRefSafety
    << " (the conservative reference).\n\n"
    << "Cells: `A` accurate; `s: why` stable but not accurate; `**U**: why` unstable.\n\n";

  m << "## Main figures\n\n";
  for (Model model : {Model::Linear, Model::Pbond}) {
    const Config* base = nullptr;
    double map_stable = 1e9, map_accurate = 1e9;
    std::string stable_by, accurate_by;
    std::map<std::string, int> first_break;
    for (const Config& c : cs) {
      if (c.model != model) continue;
      if (c.sweep == "base") base = &c;
      const double ls = largest(c, false), la = largest(c, true);
      // A config unstable (inaccurate) at every safety fails for a reason other than the step.
      if (ls > 0 && ls < map_stable) {
        map_stable = ls;
        stable_by = c.sweep + " " + c.value;
      }
      if (la > 0 && la < map_accurate) {
        map_accurate = la;
        accurate_by = c.sweep + " " + c.value;
      }
      for (const Row* r : c.rows)
        if (!r->v.stable) {
          ++first_break[r->v.why];
          break;
        }
    }
    // The quasi-static rows: the fidelity levels' loading rates and servo gains below the
    // servo's own limit, with walls at most 10 times as stiff as the balls.
    double qs_stable = 1e9, qs_accurate = 1e9;
    std::string qs_stable_by, qs_accurate_by;
    for (const Config& c : cs) {
      if (c.model != model) continue;
      const Point& p = c.rows.front()->p;
      if (p.inertial > 3e-3 || p.servo_gain >= 2.0 ||
          (model == Model::Linear && p.stiffness_ratio > 10))
        continue;
      const double ls = largest(c, false), la = largest(c, true);
      if (ls < qs_stable) {
        qs_stable = ls;
        qs_stable_by = c.sweep + " " + c.value;
      }
      if (la < qs_accurate) {
        qs_accurate = la;
        qs_accurate_by = c.sweep + " " + c.value;
      }
    }
    m << "**" << model_name(model) << "**: at the base point stable up to safety "
      << largest(*base, false) << " and accurate up to " << largest(*base, true)
      << "; over the whole map (each row's largest safety with every smaller one stable) stable "
         "up to "
      << map_stable << " (set by " << stable_by << ") and accurate up to " << map_accurate
      << " (set by " << accurate_by
      << "). What breaks first, counted over the rows that go "
         "unstable:";
    for (const auto& [why, n] : first_break) m << " " << why << " " << n << ";";
    m << " Over the quasi-static rows (inertial number <= 3e-3, servo gain < 2"
      << (model == Model::Linear ? ", wall/ball stiffness ratio <= 10" : "") << "): stable up to "
      << qs_stable << " (set by " << qs_stable_by << "), accurate up to " << qs_accurate
      << " (set by " << qs_accurate_by << ").\n\n";
  }
  // The automatic step: every point at the default safety.
  int n08 = 0, stable08 = 0, accurate08 = 0;
  std::ostringstream bad08;
  for (const Row& r : map.rows) {
    if (std::abs(r.p.safety - 0.8) > 1e-12) continue;
    ++n08;
    stable08 += r.v.stable;
    accurate08 += r.v.accurate;
    if (!r.v.accurate)
      bad08 << "- " << model_name(r.p.model) << " " << r.p.sweep << " " << swept(r.p) << ": "
            << cell(r) << "\n";
  }
  // A point unstable at 0.8 whose row is unstable at the smallest safety too fails for a reason
  // the step does not cure (the servo's own limit): the automatic step did not cause it.
  int step_caused = 0;
  for (const Config& c : cs)
    for (const Row* r : c.rows)
      if (std::abs(r->p.safety - 0.8) < 1e-12 && !r->v.stable && c.rows.front()->v.stable)
        ++step_caused;
  m << "**The automatic timestep (safety 0.8)**: " << stable08 << " of " << n08
    << " points stable, " << accurate08 << " accurate; " << step_caused
    << " unstable points whose row is stable at safety " << safeties.front()
    << " (i.e. instabilities the automatic step causes; the others are unstable at every "
       "safety). Those not accurate:\n\n"
    << bad08.str() << "\n";

  for (Model model : {Model::Linear, Model::Pbond}) {
    m << "## The map: " << model_name(model) << "\n\n| sweep | value |";
    for (double sf : safeties) m << " " << sf << " |";
    m << " largest stable | largest accurate |\n|---|---|";
    for (std::size_t k = 0; k < safeties.size(); ++k) m << "---|";
    m << "---|---|\n";
    for (const Config& c : cs) {
      if (c.model != model) continue;
      m << "| " << c.sweep << " | " << c.value << " |";
      for (const Row* r : c.rows) m << " " << cell(*r) << " |";
      m << " " << largest(c, false) << " | " << largest(c, true) << " |\n";
    }
    m << "\n";
  }
  return m.str();
}

// The slice the CTest reruns: the defaults, the widest radius ratio, the stiffest bonds and
// the elastic case, at the default safety and at 1.5.
std::vector<Point> slice() {
  std::vector<Point> pts;
  for (Model m : {Model::Linear, Model::Pbond})
    for (double s : {0.8, 1.5}) {
      Point p;
      p.model = m;
      p.safety = s;
      pts.push_back(p);
      Point rr = p;
      rr.sweep = "radius_ratio";
      rr.radius_ratio = 11.0;
      pts.push_back(rr);
      Point el = p;
      el.sweep = "elastic";
      el.elastic = true;
      pts.push_back(el);
      if (m == Model::Pbond) {
        Point st = p;
        st.sweep = "stiffness_ratio";
        st.stiffness_ratio = 100;
        pts.push_back(st);
      }
    }
  return pts;
}

int check(const std::string& csv_path) {
  std::map<std::string, bool> stable;  // row key -> stable in the CSV
  {
    std::istringstream in(io::read_text_file(csv_path));
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::vector<std::string> f;
      std::stringstream ls(line);
      std::string item;
      while (std::getline(ls, item, ',')) f.push_back(item);
      if (f.size() < 11) continue;
      std::string k = f[0];
      for (int i = 1; i < 10; ++i) k += "," + f[i];
      stable[k] = f[10] == "1";
    }
  }
  int failures = 0, checked = 0;
  std::map<double, Packing> packs;
  for (const Point& p : slice()) {
    const auto it = stable.find(row_key(p));
    if (it == stable.end()) {
      std::printf("MISSING %s (not in %s)\n", row_key(p).c_str(), csv_path.c_str());
      ++failures;
      continue;
    }
    if (!packs.count(p.radius_ratio))
      packs.emplace(p.radius_ratio, make_packing(p.radius_ratio, 7));
    const Outcome o = run_point(packs.at(p.radius_ratio), p);
    const Verdict v = judge(p, o, nullptr);
    ++checked;
    const bool bad = it->second && !v.stable;
    failures += bad;
    std::printf("%s %s: report %s, now %s (%s) energy created %.2e, servo error %.4f, %ld steps\n",
                bad ? "FAIL" : "ok  ", row_key(p).c_str(), it->second ? "stable" : "unstable",
                v.stable ? "stable" : "unstable", v.why.c_str(), o.energy_created, o.servo_error,
                o.steps);
  }
  std::printf("%d passed, %d failed\n", checked - failures, failures);
  return failures == 0 ? 0 : 1;
}

// The real protocol at ci: group B (parallel bond) at sigma_3 = 0.8 MPa, sheared to 2 %
// axial strain, one specimen for every point. Checks the protocol's own defaults (servo gain,
// the ci level's inertial-number limit, its integral action on the lateral servo) beside the
// box map: q_f against the same point at safety 0.2 and the worst sigma_3 error while shearing.
struct TriaxialPoint {
  std::string sweep;
  double safety = 0.8, servo_gain = exp::Protocol{}.servo_gain, inertial = 0.0;  // 0: the level's limit
};
struct TriaxialRow {
  TriaxialPoint p;
  exp::TriaxialResult r, ref;
  double q_error = 0;
  bool accurate = false;
};

std::vector<TriaxialRow> triaxial_slice(double* seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  const exp::Scene base =
      exp::load_scene(exp::default_config_root() + "/scenes/weng2013_groupB.yaml",
                      {{"protocol.max_axial_strain", "0.02"}});
  const auto specimen = exp::generate_specimen(base);
  std::vector<TriaxialPoint> pts;
  // The safety factor at the ci level's loading rate and at the standard level's (1e-3): how
  // q_f converges as the step shrinks towards the reference.
  const double gain = exp::Protocol{}.servo_gain;  // the protocol's default
  for (double s : {0.3, 0.5, 0.8, 1.2, 1.6, 2.0}) pts.push_back({"safety", s, gain, 0.0});
  for (double s : {0.5, 1.6}) pts.push_back({"safety", s, gain, 1e-3});
  for (double g : {1.0, 1.5}) pts.push_back({"servo_gain", 0.8, g, 0.0});
  for (double i : {1e-3, 1e-2}) pts.push_back({"inertial_number", 0.8, gain, i});
  auto run = [&](const TriaxialPoint& p, double safety) {
    exp::Scene sc = base;
    sc.numerics.timestep_safety = safety;
    sc.protocol.servo_gain = p.servo_gain;
    sc.protocol.inertial_number = p.inertial;
    exp::TriaxialRequest req;
    req.sigma_3 = 0.8e6;
    return exp::run_triaxial(sc, req, specimen);
  };
  std::map<std::string, exp::TriaxialResult> refs;
  std::vector<TriaxialRow> rows;
  for (const TriaxialPoint& p : pts) {
    const std::string k = std::to_string(p.servo_gain) + "|" + std::to_string(p.inertial);
    if (!refs.count(k)) refs[k] = run(p, kRefSafety);
    TriaxialRow row{p, run(p, p.safety), refs[k]};
    if (row.r.ok && row.ref.ok && row.ref.summary.q_f > 0)
      row.q_error = std::abs(row.r.summary.q_f / row.ref.summary.q_f - 1.0);
    row.accurate = row.r.ok && row.ref.ok && row.q_error <= kStressTolerance &&
                   row.r.summary.sigma_3_max_error <= 0.01;
    std::fprintf(
        stderr, "triaxial %-16s safety %.2f gain %.2f I %.1e: %s q_f err %.4f s3 err %.4f\n",
        p.sweep.c_str(), p.safety, p.servo_gain, p.inertial,
        row.r.ok ? "ok" : row.r.failure.c_str(), row.q_error, row.r.summary.sigma_3_max_error);
    rows.push_back(row);
  }
  *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rows;
}

std::string triaxial_text(const std::vector<TriaxialRow>& rows, double seconds) {
  std::ostringstream m;
  m << "## The triaxial protocol at ci\n\n"
    << "Group B (parallel bond, `configs/scenes/weng2013_groupB.yaml`) at sigma_3 = 0.8 MPa, "
       "sheared to 2 % axial strain on one specimen (seed 1); q_f is the peak q up to there, "
       "against the same point at safety "
    << kRefSafety
    << ". The lateral servo has the protocol's integral action, so its goal is 1 % (the "
       "servo test's). Accurate: finished, q_f within "
    << 100 * kStressTolerance << " % of the reference, sigma_3 within 1 %. " << fmt("%.0f", seconds)
    << " s.\n\n"
    << "| sweep | safety | servo gain | inertial number | result | q_f MPa | ref q_f MPa | q_f "
       "error | worst sigma_3 error | steps | accurate |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const TriaxialRow& r : rows) {
    m << "| " << r.p.sweep << " | " << r.p.safety << " | " << r.p.servo_gain << " | "
      << (r.p.inertial > 0 ? fmt("%.1e", r.p.inertial) : std::string("2.5e-3 (ci limit)")) << " | "
      << (r.r.ok ? "finished" : "**stopped**: " + r.r.failure.substr(0, 60)) << " | "
      << fmt("%.3f", r.r.summary.q_f / 1e6) << " | " << fmt("%.3f", r.ref.summary.q_f / 1e6)
      << " | " << fmt("%.2f %%", 100 * r.q_error) << " | "
      << fmt("%.2f %%", 100 * r.r.summary.sigma_3_max_error) << " | " << r.r.summary.steps << " | "
      << (r.accurate ? "yes" : "no") << " |\n";
  }
  m << "\n";
  return m.str();
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir = "reports/stability";
  std::string check_csv;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--out" && k + 1 < argc) {
      out_dir = argv[++k];
    } else if (a == "--check" && k + 1 < argc) {
      check_csv = argv[++k];
    } else if (a == "-h" || a == "--help") {
      std::cout << "usage: stability_map [--out DIR]     the whole map: DIR/stability_map.csv "
                   "and DIR/stability_map.md\n"
                   "       stability_map --check CSV     rerun a slice; exit 1 if a point the "
                   "CSV calls stable is not\n";
      return 0;
    } else {
      std::cerr << "unknown option " << a << " (see --help)\n";
      return 2;
    }
  }
  try {
    if (!check_csv.empty()) return check(check_csv);
    std::cout << io::version_line("stability_map") << "\n";
    const std::vector<double> safeties{0.5, 0.8, 1.0, 1.2, 1.5, 1.8, 2.0, 2.5, 3.0};
    const Map map = run_map(full_map(safeties), true);
    double tri_seconds = 0;
    const std::vector<TriaxialRow> tri = triaxial_slice(&tri_seconds);
    io::ensure_directory(out_dir);
    io::write_text_atomic(out_dir + "/stability_map.csv", csv_text(map.rows));
    const std::string command =
        "cmake --build --preset release --target stability_map\n"
        "OMP_NUM_THREADS=1 build/release/bin/stability_map --out " +
        out_dir;
    io::write_text_atomic(out_dir + "/stability_map.md",
                          report_text(map, safeties, command, map.seconds + tri_seconds,
                                      static_cast<double>(std::clock()) / CLOCKS_PER_SEC) +
                              triaxial_text(tri, tri_seconds));
    std::printf("%zu points in %.1f s; wrote %s/stability_map.{csv,md}\n", map.rows.size(),
                map.seconds, out_dir.c_str());
  } catch (const std::exception& e) {
    std::cerr << "stability_map: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
