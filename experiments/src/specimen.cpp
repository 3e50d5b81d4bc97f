// Grading sampling and radius-expansion packing of the triaxial specimen.
#include "demcal/exp/specimen.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <numeric>
#include <random>
#include <sstream>

#include "demcal/dem/neighbor_search.hpp"
#include "demcal/dem/world.hpp"
#include "demcal/exp/gravel_clump.hpp"
#include "demcal/exp/triaxial.hpp"

namespace demcal::exp {

namespace {

constexpr double kPi = std::numbers::pi;
// Particle count above which a specimen is stored in Morton order (see generate_specimen):
// the size from which the engine steps on several threads.
constexpr std::size_t kMortonSortAbove = dem::WorldSettings::kSerialBelow;
double ball_volume(double d) {
  return kPi / 6.0 * d * d * d;
}

struct Interval {
  double d0, d1, mass_fraction;
};

// Sieve intervals at a level: sizes below the matrix diameter are lumped into it, sizes above
// the cap are clipped to the cap.
std::vector<Interval> gravel_intervals(const Grading& g, const Fidelity& level) {
  std::vector<Interval> out;
  const double dm = level.matrix_ball_diameter;
  for (std::size_t k = 1; k < g.diameter.size(); ++k) {
    const double f = (g.percent_passing[k] - g.percent_passing[k - 1]) / 100.0;
    const double d0 = std::clamp(g.diameter[k - 1], dm, level.max_ball_diameter);
    const double d1 = std::clamp(g.diameter[k], dm, level.max_ball_diameter);
    if (f > 0.0) out.push_back({d0, d1, f});
  }
  return out;
}

double specimen_volume(const Fidelity& level) {
  const double r = 0.5 * level.specimen_diameter;
  return kPi * r * r * level.specimen_height;
}

double matrix_diameter(const Grading& g, const Fidelity& level) {
  // The full level uses the grading's own matrix ball; reduced levels their coarser one.
  return std::max(level.matrix_ball_diameter, g.matrix_ball_diameter);
}

}  // namespace

double expected_ball_count(const Grading& g, const Fidelity& level, double porosity) {
  const double solid = (1.0 - porosity) * specimen_volume(level);
  double n = g.percent_passing.front() / 100.0 * solid / ball_volume(matrix_diameter(g, level));
  for (const Interval& iv : gravel_intervals(g, level)) {
    // Mass log-uniform in d: mean of 1/v over the interval, by mass.
    double inv_v;
    if (iv.d1 > iv.d0)
      inv_v = (std::pow(iv.d0, -3) - std::pow(iv.d1, -3)) / (3.0 * std::log(iv.d1 / iv.d0)) /
              (kPi / 6.0);
    else
      inv_v = 1.0 / ball_volume(iv.d0);
    n += iv.mass_fraction * solid * inv_v;
  }
  return n;
}

std::vector<double> sample_diameters(const Grading& g, const Fidelity& level, double porosity,
                                     std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double solid = (1.0 - porosity) * specimen_volume(level);
  std::vector<double> d;
  const double dm = matrix_diameter(g, level);
  const long n_matrix = std::lround(g.percent_passing.front() / 100.0 * solid / ball_volume(dm));
  d.assign(static_cast<std::size_t>(n_matrix), dm);
  double carried = 0.0;  // volume still owed by earlier intervals (keeps the total exact)
  for (const Interval& iv : gravel_intervals(g, level)) {
    double owed = iv.mass_fraction * solid + carried;
    while (true) {
      // Log-uniform by mass means a number density proportional to d^-3 in ln d: invert its
      // distribution function (d0^-3 - d^-3) / (d0^-3 - d1^-3).
      const double a0 = std::pow(iv.d0, -3.0), a1 = std::pow(iv.d1, -3.0);
      const double x = iv.d1 > iv.d0 ? std::pow(a0 - u(rng) * (a0 - a1), -1.0 / 3.0) : iv.d0;
      const double v = ball_volume(x);
      if (v > owed) {
        // Take the last ball only if that lands closer to the owed volume.
        if (v - owed < owed) {
          d.push_back(x);
          owed -= v;
        }
        break;
      }
      d.push_back(x);
      owed -= v;
    }
    carried = owed;
  }
  return d;
}

void add_triaxial_walls(dem::World& w, double radius, double height, const dem::LinearLaw& law) {
  dem::PlaneWall bottom, top;
  bottom.point = {0, 0, 0};
  bottom.normal = {0, 0, 1};
  top.point = {0, 0, height};
  top.normal = {0, 0, -1};
  bottom.law = top.law = law;
  w.planes = {bottom, top};
  dem::CylinderWall cyl;
  cyl.radius = radius;
  cyl.height_plane_a = 0;
  cyl.height_plane_b = 1;
  cyl.law = law;
  w.cylinder = cyl;
}

void add_specimen_bodies(dem::World& w, const Specimen& spec, double density) {
  w.bodies.reserve(spec.pos.size());
  if (spec.clumps.empty()) {
    for (std::size_t b = 0; b < spec.pos.size(); ++b)
      w.bodies.add_sphere(spec.pos[b], spec.radius[b], density);
    return;
  }
  const GravelTemplate t = gravel_template(spec.gravel_aspect_ratio);
  std::size_t next = 0;
  for (const SpecimenClump& c : spec.clumps) {
    for (; next < c.first_body; ++next)
      w.bodies.add_sphere(spec.pos[next], spec.radius[next], density);
    const dem::UnionProperties p = scaled_props(t, c.volume);
    const dem::Quat axes_inv{p.axes.w, -p.axes.x, -p.axes.y, -p.axes.z};
    w.add_clump(scaled_shape(t, c.volume), p, density, c.centroid, c.orient * axes_inv);
    next += c.members;
  }
  for (; next < spec.pos.size(); ++next)
    w.bodies.add_sphere(spec.pos[next], spec.radius[next], density);
}

std::string specimen_key(const Scene& s) {
  std::ostringstream k;
  k.precision(17);
  k << s.specimen.grading.name << "|" << s.specimen.fidelity.name << "|" << s.specimen.porosity
    << "|" << s.specimen.generation_friction << "|" << s.specimen.generation_modulus << "|"
    << s.materials.density << "|" << s.numerics.seed << "|"
    << s.numerics.generation_timestep_safety;
  if (s.specimen.gravel_aspect_ratio != 1.0) k << "|ar" << s.specimen.gravel_aspect_ratio;
  if (s.numerics.generation_density_scaling != 1.0)
    k << "|ds" << s.numerics.generation_density_scaling;
  return k.str();
}

std::shared_ptr<const Specimen> generate_specimen(const Scene& scene,
                                                  const GenerationProgress& progress) {
  const auto t_start = std::chrono::steady_clock::now();
  const Fidelity& level = scene.specimen.fidelity;
  auto spec = std::make_shared<Specimen>();
  spec->cylinder_radius = 0.5 * level.specimen_diameter;
  spec->height = level.specimen_height;
  const std::uint64_t seed = static_cast<std::uint64_t>(scene.numerics.seed);
  const double porosity = level_porosity(level, scene.specimen.porosity);
  std::vector<double> diam = sample_diameters(scene.specimen.grading, level, porosity, seed);
  // Larger balls first: the random placement then spreads them before the matrix fills in.
  std::sort(diam.begin(), diam.end(), std::greater<>());

  dem::World w;
  w.stage = "generation";
  w.settings.local_damping = 0.7;
  w.settings.dt_safety = scene.numerics.generation_timestep_safety;
  w.settings.density_scaling_factor = scene.numerics.generation_density_scaling;
  w.settings.threads = scene.numerics.threads;  // as the test's world (0: OpenMP's count)
  w.settings.skin_fraction = scene.numerics.skin_fraction;
  w.settings.affine_rebuild = scene.numerics.affine_rebuild;
  w.settings.max_overlap_fraction = 1e9;  // the growth starts from random overlaps
  w.settings.rotation = true;
  w.ball_law.effective_modulus = scene.specimen.generation_modulus;
  w.ball_law.kappa = 1.0;
  w.ball_law.friction = scene.specimen.generation_friction;
  dem::LinearLaw wall_law;
  wall_law.effective_modulus = scene.specimen.generation_modulus;
  wall_law.friction = 0.0;
  const double R = spec->cylinder_radius, H = spec->height;
  add_triaxial_walls(w, R, H, wall_law);

  // Random placement at a fraction s0 of the final radii (solid fraction ~ 0.1).
  std::mt19937_64 rng(seed ^ 0x9E3779B97F4A7C15ull);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double s0 = std::cbrt(0.1 / (1.0 - porosity));
  w.bodies.reserve(diam.size());
  // Gravel clumps (aspect ratio > 1): particle p is clump clump_of[p], or a ball if -1.
  const double ar = scene.specimen.gravel_aspect_ratio;
  const bool shaped = ar != 1.0;
  std::vector<long> clump_of(diam.size(), -1);
  GravelTemplate tmpl;
  if (shaped) tmpl = gravel_template(ar);
  std::mt19937_64 orient_rng(seed ^ 0xC13D5A7F00D5EEDull);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double d_matrix = *std::min_element(diam.begin(), diam.end());
  std::vector<dem::Vec3> centre(diam.size());
  std::vector<dem::Quat> orient(diam.size());
  for (std::size_t p = 0; p < diam.size(); ++p) {
    const double rr = s0 * 0.5 * diam[p];
    const double reach = std::max(R - rr, 0.0);
    double x, y;
    do {
      x = (2 * u(rng) - 1) * reach;
      y = (2 * u(rng) - 1) * reach;
    } while (x * x + y * y > reach * reach);
    centre[p] = {x, y, rr + (H - 2 * rr) * u(rng)};
    if (shaped && diam[p] > d_matrix * (1.0 + 1e-9))
      // Uniform random orientation: a normalised 4-d Gaussian (Marsaglia 1972).
      orient[p] = dem::normalized(
          dem::Quat{gauss(orient_rng), gauss(orient_rng), gauss(orient_rng), gauss(orient_rng)});
  }
  // Specimens that step on several threads: store the particles along a Morton curve. The
  // owned step splits the bodies by index, and in placement (random) order nearly every
  // contact would cross between threads (measured on the random-order 5k pack: 2 threads ran
  // at 0.49x one thread; Morton-sorted, 1.19x). It also keeps neighbours near in memory (the
  // full level's 197k balls in placement order scatter every look-up over ~40 MB). Smaller
  // specimens (ci, fast) step on one thread and keep the placement order, so their packings
  // and results are unchanged.
  if (diam.size() > kMortonSortAbove) {
    const std::vector<std::size_t> order = dem::morton_order(centre);
    std::vector<double> d2(diam.size());
    std::vector<dem::Vec3> c2(diam.size());
    std::vector<dem::Quat> q2(diam.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
      d2[k] = diam[order[k]];
      c2[k] = centre[order[k]];
      q2[k] = orient[order[k]];
    }
    diam.swap(d2);
    centre.swap(c2);
    orient.swap(q2);
  }
  for (std::size_t p = 0; p < diam.size(); ++p) {
    const double d = diam[p];
    if (shaped && d > d_matrix * (1.0 + 1e-9)) {
      const double v = ball_volume(d);
      const std::size_t k = w.add_clump(scaled_shape(tmpl, v), scaled_props(tmpl, v),
                                        scene.materials.density, centre[p], orient[p]);
      w.set_clump_scale(k, s0);
      clump_of[p] = static_cast<long>(k);
    } else {
      w.bodies.add_sphere(centre[p], s0 * 0.5 * d, scene.materials.density);
    }
  }
  // Ball index of each particle that is a ball (bodies are added in particle order).
  std::vector<std::size_t> body_of(diam.size(), 0);
  {
    std::size_t b = 0;
    for (std::size_t p = 0; p < diam.size(); ++p) {
      body_of[p] = b;
      b += clump_of[p] < 0
               ? 1
               : w.clumps.member_start[clump_of[p] + 1] - w.clumps.member_start[clump_of[p]];
    }
  }
  // The balls move far from the placement's order while they grow and settle: re-sort now
  // and then (BodyOrder; sphere specimens above kMortonSortAbove balls), and keep body_of.
  BodyOrder order(w, scene.numerics.resort_every);
  auto advance = [&](long steps) {
    w.step(steps);
    const std::vector<std::size_t> moved = order.maybe_sort(w);
    if (moved.empty()) return;
    std::vector<std::size_t> new_of(moved.size());
    for (std::size_t k = 0; k < moved.size(); ++k) new_of[moved[k]] = k;
    for (std::size_t p = 0; p < body_of.size(); ++p)
      if (clump_of[p] < 0) body_of[p] = new_of[body_of[p]];
  };
  // Radius expansion in stages, cycling between them.
  const int stages = 20;
  const long cycle_steps = 400;
  for (int k = 1; k <= stages; ++k) {
    const double s = s0 + (1.0 - s0) * static_cast<double>(k) / stages;
    for (std::size_t p = 0; p < diam.size(); ++p) {
      if (clump_of[p] >= 0)
        w.set_clump_scale(static_cast<std::size_t>(clump_of[p]), s);
      else
        w.bodies.set_radius(body_of[p], 0.5 * diam[p] * s);
    }
    w.invalidate();
    advance(cycle_steps);
    if (progress)
      progress({"growth " + std::to_string(k) + "/" + std::to_string(stages), w.step_count(),
                w.rebuilds(), w.unbalanced_force_ratio()});
  }
  // Equilibrate: until the unbalanced-force ratio is small (or a step cap).
  long settle = 0;
  while (settle < 40000) {
    advance(500);
    settle += 500;
    const double ufr = w.unbalanced_force_ratio();
    if (progress) progress({"settle", w.step_count(), w.rebuilds(), ufr});
    if (ufr < 0.01) break;
  }
  // Deep overlaps: at wide gradings a matrix ball can end up wedged between gravel (measured
  // at the standard level: 261 pairs above 0.4 of the smaller radius, the deepest 0.71, and
  // the shearing guard then stops the test). Frictionless cycles let the packing rearrange
  // around them; a packing without such pairs, and not jammed (below), is not touched.
  // The deepest overlap and the mean over touching pairs, as fractions of the smaller radius.
  struct Overlaps {
    double deepest = 0.0, mean = 0.0;
  };
  auto overlaps = [&w] {
    Overlaps o;
    double sum_ratio = 0.0;
    long touching = 0;
    const dem::BallContacts& c = w.contacts();
    for (std::size_t k = 0; k < c.size(); ++k) {
      const double ri = w.bodies.radius[c.i[k]], rj = w.bodies.radius[c.j[k]];
      const double ov = ri + rj - dem::norm(w.bodies.pos[c.j[k]] - w.bodies.pos[c.i[k]]);
      o.deepest = std::max(o.deepest, ov / std::min(ri, rj));
      if (ov > 0) {
        sum_ratio += ov / std::min(ri, rj);
        ++touching;
      }
    }
    o.mean = touching ? sum_ratio / static_cast<double>(touching) : 0.0;
    return o;
  };
  // Jammed: no pair that deep, but every pair pressed hard. At ci, 3 of 48 seeds grew into
  // such a packing (mean overlap 9.5-9.8 % of the radius against 3.5-4.0 % for the others,
  // which the deep pairs had sent through the frictionless cycles). Consolidation then
  // releases that overlap, the specimen comes out loose, and it sheared without a peak to
  // q 3.5 MPa at 1.6 MPa against 4.9-6.0 for every other seed (session 20, fidelity_seeds).
  // The same cycles bring such a packing back among the others.
  constexpr double kDeep = 0.3, kJammed = 0.05;
  auto needs_cycles = [&] {
    const Overlaps o = overlaps();
    return o.deepest > kDeep || o.mean > kJammed;
  };
  if (needs_cycles()) {
    dem::LinearLaw frictionless = w.ball_law;
    frictionless.friction = 0.0;
    w.set_ball_law(frictionless);
    for (int round = 0; round < 10 && needs_cycles(); ++round) {
      advance(2000);
      if (progress)
        progress({"rearrange", w.step_count(), w.rebuilds(), w.unbalanced_force_ratio()});
    }
    dem::LinearLaw law = w.ball_law;
    law.friction = scene.specimen.generation_friction;
    w.set_ball_law(law);
    w.step(2000);
  }
  spec->steps = w.step_count();
  spec->pos = w.bodies.pos;
  spec->radius = w.bodies.radius;
  spec->gravel_aspect_ratio = ar;
  double v_balls = 0.0;
  for (std::size_t b = 0; b < spec->radius.size(); ++b) {
    if (w.bodies.flags[b] & dem::kClumpMember) continue;
    const double r = spec->radius[b];
    v_balls += 4.0 / 3.0 * kPi * r * r * r;
  }
  for (std::size_t k = 0; k < w.clumps.size(); ++k) {
    const dem::Clumps& C = w.clumps;
    spec->clumps.push_back({C.member[C.member_start[k]], C.member_start[k + 1] - C.member_start[k],
                            C.pos[k], C.orient[k], C.volume[k]});
    v_balls += C.volume[k];
  }
  spec->porosity = 1.0 - v_balls / (kPi * R * R * H);
  // d50 by mass.
  {
    std::vector<double> sorted(diam.begin(), diam.end());
    std::sort(sorted.begin(), sorted.end());
    double total = 0.0, acc = 0.0;
    for (double d : sorted) total += d * d * d;
    for (double d : sorted) {
      acc += d * d * d;
      if (acc >= 0.5 * total) {
        spec->d50 = d;
        break;
      }
    }
  }
  // Overlap check: the porosity may be below what this grading packs to without overlaps.
  spec->mean_overlap_ratio = overlaps().mean;
  spec->wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  if (spec->mean_overlap_ratio > 0.1) {
    std::ostringstream m;
    m << "specimen.porosity " << scene.specimen.porosity << " (" << porosity
      << " at this level) cannot be reached with the " << scene.specimen.grading.name
      << " grading at fidelity " << level.name << ": the packing needs a mean overlap of "
      << 100 * spec->mean_overlap_ratio
      << " % of the radius (refused above 10 %); raise the porosity";
    throw dem::DemError(dem::DemError::Kind::Setup, m.str());
  }
  if (spec->mean_overlap_ratio > 0.02) {
    std::ostringstream m;
    m << "porosity " << scene.specimen.porosity << " is reached only with large overlaps (mean "
      << 100 * spec->mean_overlap_ratio << " % of the radius) at fidelity " << level.name;
    spec->warnings.push_back(m.str());
  }
  morton_sort_specimen(*spec);
  return spec;
}

BodyOrder::BodyOrder(const dem::World& w, long every) {
  const std::size_t n = w.bodies.size();
  if (every <= 0 || !w.clumps.empty() || n <= kMortonSortAbove) return;
  every_ = every;
  last_ = w.step_count();
  id_.resize(n);
  std::iota(id_.begin(), id_.end(), 0u);
}

std::vector<std::size_t> BodyOrder::maybe_sort(dem::World& w) {
  if (every_ <= 0 || w.step_count() - last_ < every_) return {};
  std::vector<std::size_t> order = w.sort_bodies_morton();
  std::vector<std::uint32_t> id(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) id[k] = id_[order[k]];
  id_.swap(id);
  last_ = w.step_count();
  ++sorts_;
  return order;
}

void morton_sort_specimen(Specimen& spec) {
  if (!spec.clumps.empty() || spec.pos.size() <= kMortonSortAbove) return;
  const std::vector<std::size_t> order = dem::morton_order(spec.pos);
  std::vector<dem::Vec3> pos(order.size());
  std::vector<double> radius(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    pos[k] = spec.pos[order[k]];
    radius[k] = spec.radius[order[k]];
  }
  spec.pos.swap(pos);
  spec.radius.swap(radius);
}

}  // namespace demcal::exp
