// Time stepping of the World: rebuild when any body has moved half the skin, ball-ball forces
// per slot (each computed once, by a vectorised kernel) added onto their two bodies in slot
// order, a per-body pass that adds wall contacts, gravity and local damping and integrates
// (central differences), then the walls. Several threads run the owned step (owned_step),
// whose every sum keeps the one-thread order, so results do not depend on the thread count.
#include "demcal/dem/world.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <thread>

#include "demcal/dem/balance.hpp"
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include "demcal/dem/lanes.hpp"
#include "demcal/dem/local_damping.hpp"
#include "demcal/dem/shear_rotation.hpp"

namespace demcal::dem {

namespace {

constexpr std::size_t kBlock = 1024;  // bodies (or slots: energies()) per fixed reduction block

double component(const Vec3& p, int axis) { return axis == 0 ? p.x : axis == 1 ? p.y : p.z; }

std::string body_text(std::size_t b, const Bodies& bodies) {
  std::ostringstream s;
  s << "body " << b << " (radius " << bodies.radius[b] << " m, at " << bodies.pos[b].x << ", "
    << bodies.pos[b].y << ", " << bodies.pos[b].z << ")";
  return s.str();
}

}  // namespace

int World::step_threads() const {
  // Inside a parallel region that cannot nest (a loop over tests, say) a region gets one
  // thread, and the one-thread path is the faster way to use it.
  if (omp_in_parallel() && omp_get_active_level() >= omp_get_max_active_levels()) return 1;
  if (settings.reference_kernel) return 1;
  if (settings.threads > 0) return settings.threads;
  if (bodies.size() < WorldSettings::kSerialBelow) return 1;
  return omp_get_max_threads();
}

double World::plane_area(const PlaneWall& w) const {
  if (w.area > 0.0) return w.area;
  if (cylinder) return std::numbers::pi * cylinder->radius * cylinder->radius;
  return 1.0;
}

double World::cylinder_height() const {
  if (!cylinder) return 0.0;
  const CylinderWall& c = *cylinder;
  const int np = static_cast<int>(planes.size());
  if (c.height_plane_a >= 0 && c.height_plane_b >= 0 && c.height_plane_a < np &&
      c.height_plane_b < np) {
    const PlaneWall& a = planes[c.height_plane_a];
    const PlaneWall& b = planes[c.height_plane_b];
    return std::abs(dot(b.point - a.point, a.normal));
  }
  return c.height;
}

void World::pack_bodies() {
  const std::size_t n = bodies.size();
  const std::size_t halo = owned_.valid ? owned_.halo_src.size() : 0;
  kin_pos_.resize(n + halo);
  kin_vel_.resize(n + halo);
  for (std::size_t b = 0; b < n; ++b) pack_body(b);
  refresh_halo();
}

void World::step(long n) {
  if (n <= 0) return;
  pack_bodies();
  const bool bonds = contacts_.has_bonds() && bond_law.has_value();
  const bool rot = settings.rotation;
  // Clump scenes get their own instantiations, so a sphere scene's step has no clump code.
  if (!clumps.empty()) {
    if (bonds)
      rot ? step_impl<true, true, true>(n) : step_impl<true, false, true>(n);
    else
      rot ? step_impl<false, true, true>(n) : step_impl<false, false, true>(n);
    return;
  }
  if (bonds)
    rot ? step_impl<true, true, false>(n) : step_impl<true, false, false>(n);
  else
    rot ? step_impl<false, true, false>(n) : step_impl<false, false, false>(n);
}

template <bool Bonds, bool Rotation, bool WithClumps>
void World::step_impl(long n) {
  for (long s = 0; s < n; ++s) {
    if (stale_ || 2.0 * max_disp_ > list_margin_) {
      rebuild();
    } else if (!frame_used_ && max_disp_ + wall_list_disp_ + wall_drift_ > skin_) {
      // The ball-ball slots are still valid; only walls may have come close. A body left off
      // a wall's list had a gap of at least skin, and only it and the wall move to close it
      // (no factor 2, unlike two balls approaching each other). In the walls' frame the
      // walls move with it, and the rebuild bound keeps their lists valid too.
      update_wall_lists();
    }
    // On one thread the contact loop adds each slot's force and moments straight onto its
    // two bodies in slot order; on several, the owned step makes the same additions in the
    // same order per body, so the result is bitwise the same.
    const int nt = step_threads();
    if (nt == 1) {
      owned_.valid = false;  // its copies of the crossing slots are not stepped here
      ball_ball_forces<Bonds>();
      integrate<Rotation, WithClumps>();
    } else {
      if (!owned_.valid || owned_.threads != nt) build_owned(nt);
      owned_step<Bonds, Rotation, WithClumps>();
    }
    update_walls();
    ++step_;
    time_ += dt_;
    guards_.after_step(*this);
  }
}

void World::rebuild() {
  const std::size_t n = bodies.size();
  if (n == 0) throw DemError(DemError::Kind::Setup, "the scene has no bodies");
  if (settings.skin > 0.0) {
    skin_ = settings.skin;
  } else {
    skin_ = settings.skin_fraction *
            *std::min_element(bodies.radius.begin(), bodies.radius.end());
  }
  search_.find_pairs(bodies.pos, bodies.radius, skin_, pairs_, step_threads());
  if (!clumps.empty()) drop_clump_internal_pairs();
  contacts_.rebuild(pairs_, step_threads());
  owned_.valid = false;
  acc_force_.assign(n, Vec3{});
  acc_torque_.assign(n, Vec3{});
  pos_at_rebuild_ = bodies.pos;
  max_disp_ = 0.0;
  capture_frame();
  const std::size_t nw = static_cast<std::size_t>(n_walls());
  if (nw > 8) throw DemError(DemError::Kind::Setup, "at most 8 walls (7 planes + a cylinder)");
  if (wall_shear_.size() != n * nw) wall_shear_.assign(n * nw, Vec3{});
  update_wall_lists();
  wall_partials_.assign(((n + kBlock - 1) / kBlock) * std::max<std::size_t>(nw, 1), WallPartial{});
  ++rebuilds_;
  stale_ = false;
  update_timestep();
  update_slot_damping();
}

// The walls' frame (world.hpp, WallFrame): found at each rebuild from the walls as they are.
void World::capture_frame() {
  WallFrame f;
  frame_a_ = {1.0, 1.0, 1.0};
  frame_off_ = {};
  frame_used_ = false;
  list_margin_ = skin_;
  f.r_max = bodies.size() ? *std::max_element(bodies.radius.begin(), bodies.radius.end()) : 0.0;
  bool ok = settings.affine_rebuild && bodies.size() > 0;
  for (std::size_t k = 0; ok && k < planes.size(); ++k) {
    const Vec3 n = planes[k].normal;
    const double c[3] = {n.x, n.y, n.z};
    int axis = -1, sign = 0, zeros = 0;
    for (int a = 0; a < 3; ++a) {
      if (c[a] == 0.0) {
        ++zeros;
      } else if (c[a] == 1.0 || c[a] == -1.0) {
        axis = a;
        sign = c[a] > 0.0 ? 1 : -1;
      }
    }
    if (zeros != 2 || axis < 0) {
      ok = false;  // not axis-aligned
      break;
    }
    int& slot = sign > 0 ? f.lo[axis] : f.hi[axis];
    if (slot >= 0) {  // two planes facing the same way
      ok = false;
      break;
    }
    slot = static_cast<int>(k);
  }
  for (int a = 0; ok && a < 3; ++a) {
    if ((f.lo[a] >= 0) != (f.hi[a] >= 0)) {  // a plane without its opposite
      ok = false;
      break;
    }
    if (f.lo[a] < 0) continue;
    f.lo0[a] = component(planes[f.lo[a]].point, a);
    f.span0[a] = component(planes[f.hi[a]].point, a) - f.lo0[a];
    if (!(f.span0[a] > 0.0)) ok = false;
  }
  if (ok && cylinder) {
    if (f.lo[0] >= 0 || f.lo[1] >= 0 || !(cylinder->radius > 0.0)) ok = false;
    f.cyl_xy = true;
    f.cx0 = cylinder->cx;
    f.cy0 = cylinder->cy;
    f.radius0 = cylinder->radius;
  }
  f.n_planes = planes.size();
  f.has_cylinder = cylinder.has_value();
  f.active = ok;
  frame_ = f;
}

// The map from the positions at the rebuild that the next body pass measures from, and the
// bound on its displacement the rebuild test uses.
void World::current_frame() {
  frame_a_ = {1.0, 1.0, 1.0};
  frame_off_ = {};
  frame_used_ = false;
  list_margin_ = skin_;
  const WallFrame& f = frame_;
  // Walls added or removed since the rebuild (without invalidate()): plain displacements.
  if (!f.active || f.n_planes != planes.size() || f.has_cylinder != cylinder.has_value()) return;
  double a[3] = {1.0, 1.0, 1.0}, off[3] = {0.0, 0.0, 0.0};
  for (int k = 0; k < 3; ++k) {
    if (f.lo[k] < 0) continue;
    const double lo = component(planes[f.lo[k]].point, k);
    const double span = component(planes[f.hi[k]].point, k) - lo;
    if (!(span > 0.0)) return;  // the walls have crossed: measure plain displacements
    a[k] = span / f.span0[k];
    off[k] = lo - a[k] * f.lo0[k];
  }
  if (f.cyl_xy) {
    if (!(cylinder->radius > 0.0)) return;
    a[0] = a[1] = cylinder->radius / f.radius0;
    off[0] = cylinder->cx - a[0] * f.cx0;
    off[1] = cylinder->cy - a[1] * f.cy0;
  }
  const double a_min = std::min({a[0], a[1], a[2]});
  if (!(a_min > 0.0) || !std::isfinite(a_min)) return;
  frame_a_ = {a[0], a[1], a[2]};
  frame_off_ = {off[0], off[1], off[2]};
  frame_used_ = true;
  list_margin_ = a_min >= 1.0 ? skin_ : a_min * skin_ - (1.0 - a_min) * 2.0 * f.r_max;
}

void World::update_wall_lists() {
  const std::size_t n = bodies.size();
  const std::size_t nw = static_cast<std::size_t>(n_walls());
  wall_near_.assign(n, 0);
  wall_at_rebuild_.assign(nw, 0.0);
  for (std::size_t k = 0; k < planes.size(); ++k)
    wall_at_rebuild_[k] = dot(planes[k].point, planes[k].normal);
  if (cylinder) wall_at_rebuild_[nw - 1] = cylinder->radius;
  wall_drift_ = 0.0;
  wall_list_disp_ = max_disp_;  // bodies have moved at most this since the positions used
  // Each body on its own (full level, 197k balls: 2.1 ms serial at every rebuild).
  const int nt = step_threads();
  const std::ptrdiff_t nb = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for num_threads(nt) schedule(static) if (nt > 1)
  for (std::ptrdiff_t bi = 0; bi < nb; ++bi) {
    const std::size_t b = static_cast<std::size_t>(bi);
    const Vec3 x = bodies.pos[b];
    const double reach = bodies.radius[b] + skin_;
    std::uint8_t near = 0;
    for (std::size_t k = 0; k < planes.size(); ++k)
      if (dot(x - planes[k].point, planes[k].normal) < reach) near |= std::uint8_t(1u << k);
    if (cylinder) {
      const double dx = x.x - cylinder->cx, dy = x.y - cylinder->cy;
      if (cylinder->radius - std::sqrt(dx * dx + dy * dy) < reach)
        near |= std::uint8_t(1u << (nw - 1));
    }
    for (std::size_t k = 0; k < nw; ++k)
      if (!(near >> k & 1u)) wall_shear_[b * nw + k] = Vec3{};
    wall_near_[b] = near;
  }
}

// Dashpot coefficients per slot, after update_timestep (density scaling sets inv_mass).
void World::update_slot_damping() {
  owned_.valid = false;  // the owned step keeps copies of the crossing slots' dashpots
  {
    const bool dn = ball_law.beta_n > 0.0, ds = ball_law.beta_s > 0.0;
    const int nt = step_threads();
    const std::ptrdiff_t nc = static_cast<std::ptrdiff_t>(contacts_.size());
#pragma omp parallel for num_threads(nt) schedule(static) if (nt > 1)
    for (std::ptrdiff_t c = 0; c < nc; ++c) {
      const std::uint32_t i = contacts_.i[c], j = contacts_.j[c];
      const Springs sp = ball_ball_springs(ball_law, bodies.radius[i], bodies.radius[j]);
      const double m_c = 1.0 / (bodies.inv_mass[i] + bodies.inv_mass[j]);
      contacts_.damp_n[c] = dn ? 2.0 * ball_law.beta_n * std::sqrt(m_c * sp.kn) : 0.0;
      contacts_.damp_s[c] = ds ? 2.0 * ball_law.beta_s * std::sqrt(m_c * sp.ks) : 0.0;
    }
  }
}

void World::update_timestep() {
  const std::size_t n = bodies.size();
  if (settings.fixed_dt > 0.0 && !settings.density_scaling) {
    dt_ = settings.fixed_dt;
    return;
  }
  // Per body: translational and rotational stiffness of its touching (or bonded) contacts,
  // at least one contact with an equal ball, plus walls it touches.
  std::vector<double> kt(n, 0.0), kr(n, 0.0);
  const bool bonds = contacts_.has_bonds() && bond_law.has_value();
  const bool with_clumps = !clumps.empty();
  const bool scale_by_factor = settings.density_scaling_factor > 1.0 && !settings.density_scaling;
  if (scale_by_factor && with_clumps)
    throw DemError(DemError::Kind::Setup,
                   "density_scaling_factor > 1 is not supported with clumps (set it to 1)");
  // Density scaling by a factor sets many small balls right at the stability limit, so their
  // masses are made for every pair within the skin (each may touch before the next rebuild),
  // not only the touching ones: kt_reach, kr_reach.
  std::vector<double> kt_reach, kr_reach;
  if (scale_by_factor) {
    kt_reach.assign(n, 0.0);
    kr_reach.assign(n, 0.0);
  }
  // Each slot's terms in parallel (each by the expression the sums used before), then the
  // sums in slot order, serially: the bits do not depend on the threads.
  const std::size_t nc = contacts_.size();
  slot_stiff_.resize(nc);
  {
    const int nt = step_threads();
    const std::ptrdiff_t ncs = static_cast<std::ptrdiff_t>(nc);
#pragma omp parallel for num_threads(nt) schedule(static) if (nt > 1)
    for (std::ptrdiff_t c = 0; c < ncs; ++c) {
      const std::uint32_t i = contacts_.i[c], j = contacts_.j[c];
      const double ri = bodies.radius[i], rj = bodies.radius[j];
      const double gap = norm(bodies.pos[j] - bodies.pos[i]) - ri - rj;
      const bool bonded = bonds && contacts_.bonded[c];
      SlotStiffness& k = slot_stiff_[c];
      const Springs s = ball_ball_springs(ball_law, ri, rj);
      if (gap > 0.0 && !bonded) {  // within the skin only
        k = {std::max(s.kn, s.ks), s.ks * ri * ri, s.ks * rj * rj, false};
        continue;
      }
      double k_tr = std::max(s.kn, s.ks), k_sh = s.ks, k_bend = 0.0;
      if (bonded) {
        const BondGeometry g = bond_geometry(*bond_law, ri, rj);
        k_tr += std::max(g.kn, g.ks) * g.area;
        k_sh += g.ks * g.area;
        k_bend = std::max(g.kn * g.inertia, g.ks * g.polar);
      }
      k = {k_tr, k_sh * ri * ri + k_bend, k_sh * rj * rj + k_bend, true};
    }
  }
  // The sums per body in slot order, as a serial loop over the slots adds them, split over
  // ranges of bodies: in slot order (i, j) a body's slots as j (partner i below it) all
  // come before its slots as i, so each thread first adds, in slot order, the j sides that
  // fall in its range (reading every slot's j), then the i sides of its range, which are
  // one run of slots. The same additions in the same order per body: the same bits.
  {
    const int nt = step_threads();
    const std::size_t T = static_cast<std::size_t>(nt);
    std::vector<std::size_t> first_slot(T + 1, nc);
    first_slot[0] = 0;
    for (std::size_t t = 1; t < T; ++t)
      first_slot[t] = static_cast<std::size_t>(
          std::lower_bound(contacts_.i.begin(), contacts_.i.end(),
                           static_cast<std::uint32_t>(n * t / T)) -
          contacts_.i.begin());
    auto add = [&](std::size_t b, const SlotStiffness& k, double r) {
      if (!k.touching) {
        if (scale_by_factor) {
          kt_reach[b] += k.t;
          kr_reach[b] += r;
        }
        return;
      }
      kt[b] += k.t;
      kr[b] += r;
      if (scale_by_factor) {
        kt_reach[b] += k.t;
        kr_reach[b] += r;
      }
    };
#pragma omp parallel num_threads(nt) if (nt > 1)
    {
      const std::size_t team = static_cast<std::size_t>(omp_get_num_threads());
      for (std::size_t t = static_cast<std::size_t>(omp_get_thread_num()); t < T; t += team) {
        const std::uint32_t b0 = static_cast<std::uint32_t>(n * t / T);
        const std::uint32_t b1 = static_cast<std::uint32_t>(n * (t + 1) / T);
        for (std::size_t c = 0; c < nc; ++c) {
          const std::uint32_t j = contacts_.j[c];
          if (j >= b0 && j < b1) add(j, slot_stiff_[c], slot_stiff_[c].r_j);
        }
        for (std::size_t c = first_slot[t]; c < first_slot[t + 1]; ++c)
          add(contacts_.i[c], slot_stiff_[c], slot_stiff_[c].r_i);
      }
    }
  }
  // Per body (a minimum is the same whatever the order it is taken in).
  double dt_min = std::numeric_limits<double>::infinity();
  const std::ptrdiff_t nb = static_cast<std::ptrdiff_t>(n);
  const int nt_b = step_threads();
#pragma omp parallel for num_threads(nt_b) schedule(static) reduction(min : dt_min) if (nt_b > 1)
  for (std::ptrdiff_t bi = 0; bi < nb; ++bi) {
    const std::size_t b = static_cast<std::size_t>(bi);
    const double r = bodies.radius[b];
    const Springs self = ball_ball_springs(ball_law, r, r);
    double k_wall = 0.0;
    for (const PlaneWall& w : planes) {
      const Springs s = ball_wall_springs(w.law, r);
      if (dot(bodies.pos[b] - w.point, w.normal) - r < skin_) k_wall += std::max(s.kn, s.ks);
    }
    if (cylinder) {
      const double dx = bodies.pos[b].x - cylinder->cx, dy = bodies.pos[b].y - cylinder->cy;
      const Springs s = ball_wall_springs(cylinder->law, r);
      if (cylinder->radius - std::sqrt(dx * dx + dy * dy) - r < skin_)
        k_wall += std::max(s.kn, s.ks);
    }
    const double k_t = std::max(kt[b], std::max(self.kn, self.ks)) + k_wall;
    const double k_r = std::max(kr[b], self.ks * r * r) + k_wall * r * r;
    if (with_clumps && (bodies.flags[b] & kClumpMember)) {
      kt[b] = k_t;  // summed per clump by clump_timestep
      kr[b] = k_r;
      continue;
    }
    const double m = bodies.mass[b];
    const double inertia = 0.4 * m * r * r;
    if (scale_by_factor) {  // the masses are set below, once the step is known
      kt_reach[b] = std::max(kt_reach[b], std::max(self.kn, self.ks)) + k_wall;
      kr_reach[b] = std::max(kr_reach[b], self.ks * r * r) + k_wall * r * r;
    }
    if (settings.density_scaling) {
      const double target = settings.density_scaling_dt / settings.dt_safety;
      // Scale up only: a body is never made lighter than it is.
      bodies.inv_mass[b] = 1.0 / std::max(m, k_t * target * target);
      bodies.inv_inertia[b] = 1.0 / std::max(inertia, k_r * target * target);
      continue;
    }
    dt_min = std::min(dt_min, std::sqrt(m / k_t));
    if (settings.rotation) dt_min = std::min(dt_min, std::sqrt(inertia / k_r));
  }
  if (with_clumps) clump_timestep(kt, kr, dt_min);
  if (settings.density_scaling) {
    if (!(settings.density_scaling_dt > 0.0))
      throw DemError(DemError::Kind::Setup,
                     "density scaling is on but density_scaling_dt is not a positive time step");
    dt_ = settings.density_scaling_dt;
  } else {
    // Shrink at once (stability); grow only past 10 %: every change of a leapfrog step
    // costs energy accuracy (measured: a dense undamped assembly drifted 3.4 % over 1e5
    // steps with the step re-set at every rebuild, 0.9 % with it fixed).
    // With a density-scaling factor f the step is f times the least critical step of the
    // real masses, and every body whose own critical step (over the pairs within the skin)
    // is shorter gets the inertial mass (and moment of inertia) that makes it that long:
    // m' = max(m, k_reach (dt / safety)^2). Gravity, energies() and the reported masses keep
    // the real ones.
    const double f = scale_by_factor ? settings.density_scaling_factor : 1.0;
    const double estimate = settings.dt_safety * f * dt_min;
    if (dt_ == 0.0 || estimate < dt_ || estimate > 1.1 * dt_) dt_ = estimate;
    if (scale_by_factor) {
      const double target = dt_ / settings.dt_safety;
      const double t2 = target * target;
#pragma omp parallel for num_threads(nt_b) schedule(static) if (nt_b > 1)
      for (std::size_t b = 0; b < n; ++b) {
        const double m = bodies.mass[b], r = bodies.radius[b];
        bodies.inv_mass[b] = 1.0 / std::max(m, kt_reach[b] * t2);
        bodies.inv_inertia[b] = 1.0 / std::max(0.4 * m * r * r, kr_reach[b] * t2);
      }
    }
  }
  if (!(dt_ > 0.0) || !std::isfinite(dt_))
    throw DemError(DemError::Kind::Setup,
                   "no finite critical time step: check the contact stiffnesses and masses");
}

namespace detail {

// What the contact kernel reads, gathered once per step.
struct SlotCtx {
  double dt;
  LinearLaw law;
  bool dashpot_n, dashpot_s;
  ParallelBondLaw blaw;
  double tan_fa;
  const Vec3* pos;
  const Vec3* vel;
  const Vec3* omg;
  const double* rad;
  const double* kp;  // World::kin_pos_: x, y, z, r per body (4 doubles)
  const double* kv;  // World::kin_vel_: v, 0, omega, 0 per body (8 doubles)
  double max_frac;
  Vec3* acc_f;
  Vec3* acc_t;
  // The owned step's kernel passes. Over a range's own slots: a j half whose body lies past
  // the range (j >= own_end) goes onto acc[sink] instead, as j's range adds it itself. Over
  // the range's incoming crossing slots (j_only): only the j halves are added, the i halves
  // being their own range's. On one thread own_end is past every body.
  bool owned = false;  // an owned step's pass: own_end and j_only apply
  std::uint32_t own_end = std::numeric_limits<std::uint32_t>::max(), sink = 0;
  bool j_only = false;
};

// One ball-ball slot, scalar: its force and moments from the pair's state and history,
// added onto the two bodies' sums (slot order is each body's summation order). This is the
// reference kernel (WorldSettings::reference_kernel); steps run slot_chunk below, which must
// give the same bits (Assembly.VectorisedKernelMatchesTheScalarKernelBitwise).
template <bool Bonds>
[[gnu::always_inline]] inline void slot_force(BallContacts& C, std::size_t c, const SlotCtx& x,
                                              long& bad, long& broken) {
  const std::uint32_t i = C.i[c], j = C.j[c];
  const Vec3 d = x.pos[j] - x.pos[i];
  const double dist2 = norm2(d);
  const double ri = x.rad[i], rj = x.rad[j];
  const double rsum = ri + rj;
  const double dt = x.dt;
  bool bonded = false;
  if constexpr (Bonds) bonded = C.bonded[c] != 0;
  if constexpr (Bonds) C.broke[c] = 0;
  if (!bonded && dist2 >= rsum * rsum) {
    // Outputs are already zero when the slot was apart last step too (fn > 0 whenever it
    // touched; a bond that held it wrote force or torque, so Bonds clears always).
    // Nothing is added to the bodies: zero terms would leave every sum unchanged anyway
    // (a sum starts at +0 and adding +-0 keeps it).
    if (Bonds || C.fn[c] != 0.0) {
      C.shear[c] = Vec3{};
      C.force[c] = Vec3{};
      C.fn[c] = 0.0;
    }
    return;
  }
  // 1 / |d|^2 (for the shear rotation) runs beside the sqrt. n keeps 1 / |d|: the product
  // |d| / |d|^2 was tried and rounds differently, and on the sanitizer build's trajectory
  // Assembly.FrictionlessUndampedConservesEnergy then drifted 1.6 % (limit 0.5 %).
  const double inv_d2 = 1.0 / dist2;
  const double dist = std::sqrt(dist2);
  const Vec3 n = d * (1.0 / dist);
  const double gap = dist - rsum;
  const double inv_len = 1.0 / rsum;  // 1 / L for the bond
  const double ai = ri + 0.5 * gap, aj = rj + 0.5 * gap;  // arms to the contact point
  const Vec3 vc = x.vel[j] - x.vel[i] - cross(x.omg[j], n) * aj - cross(x.omg[i], n) * ai;
  const double vn = dot(vc, n);
  const Vec3 vt = vc - n * vn;
  const double spin_d = 0.5 * dt * dot(x.omg[i] + x.omg[j], d);  // twist angle times |d|
  Vec3 f{};
  Vec3 moment_j{};
  double fn_lin = 0.0;
  if (gap < 0.0) {
    const double overlap = -gap;
    if (overlap > overlap_limit(x.max_frac, ri, rj)) bad = std::min(bad, static_cast<long>(c));
    const Springs s = ball_ball_springs(x.law, ri, rj);
    fn_lin = s.kn * overlap;
    double fn_tot = fn_lin;
    if (x.dashpot_n) fn_tot -= C.damp_n[c] * vn;
    Vec3 fs = rotate_into_plane_d(C.shear[c], d, inv_d2, spin_d);
    fs -= vt * (s.ks * dt);
    const double fs_max = x.law.friction * fn_lin;
    const double fs2 = norm2(fs);
    bool sliding = false;
    if (fs2 > fs_max * fs_max) {
      fs = fs2 > 0.0 ? fs * (fs_max / std::sqrt(fs2)) : Vec3{};
      sliding = true;
    }
    C.shear[c] = fs;
    // The force on j: repulsion along n, shear opposing the slip of j relative to i.
    f = n * fn_tot + fs;
    if (x.dashpot_s && !sliding) f -= vt * C.damp_s[c];
  } else {
    C.shear[c] = Vec3{};
  }
  if constexpr (Bonds) {
    if (bonded) {
      const ParallelBondLaw& blaw = x.blaw;
      const BondGeometry g = bond_geometry(blaw, ri, rj, inv_len);
      double& bfn = C.bond_fn[c];
      bfn += g.kn * g.area * vn * dt;  // separation raises tension
      Vec3 bfs = rotate_into_plane_d(C.bond_fs[c], d, inv_d2, spin_d) - vt * (g.ks * g.area * dt);
      const Vec3 dtheta = (x.omg[j] - x.omg[i]) * dt;
      const double dtheta_t = dot(dtheta, n);
      const Vec3 dtheta_b = dtheta - n * dtheta_t;
      double bmt = C.bond_mt[c] - g.ks * g.polar * dtheta_t;
      Vec3 bmb = rotate_into_plane_d(C.bond_mb[c], d, inv_d2, spin_d) - dtheta_b * (g.kn * g.inertia);
      if (bond_fails(blaw, x.tan_fa, g, bfn, norm2(bfs), bmt, norm2(bmb))) {
        C.clear_bond(c);
        C.broke[c] = 1;
        ++broken;
      } else {
        C.bond_fs[c] = bfs;
        C.bond_mt[c] = bmt;
        C.bond_mb[c] = bmb;
        f += bfs - n * bfn;  // tension pulls j back toward i
        moment_j = n * bmt + bmb;
      }
    }
  }
  const Vec3 nxf = cross(n, f);
  C.force[c] = f;
  const Vec3 t_i = nxf * (-ai) - moment_j;
  const Vec3 t_j = nxf * (-aj) + moment_j;
  x.acc_f[i] += f * -1.0;
  x.acc_t[i] += t_i;
  x.acc_f[j] += f * 1.0;
  x.acc_t[j] += t_j;
  C.fn[c] = fn_lin;
}

using namespace lanewise;

// add_lanes in the owned step's passes (SlotCtx::own_end, j_only).
[[gnu::noinline]] inline void add_lanes_owned(const SlotCtx& x, const std::uint32_t* ii,
                                              const std::uint32_t* jj, std::size_t m,
                                              const V3& f, const V3& t_i, const V3& t_j) {
  for (std::size_t k = 0; k < m; ++k) {
    const Vec3 fk{f.x[k], f.y[k], f.z[k]};
    if (!x.j_only) {
      x.acc_f[ii[k]] += fk * -1.0;
      x.acc_t[ii[k]] += Vec3{t_i.x[k], t_i.y[k], t_i.z[k]};
    }
    const std::uint32_t j = jj[k] < x.own_end ? jj[k] : x.sink;
    x.acc_f[j] += fk * 1.0;
    x.acc_t[j] += Vec3{t_j.x[k], t_j.y[k], t_j.z[k]};
  }
}

// Lanes k < m of a kernel chunk added onto their bodies in lane (slot) order: the force on
// i is -f, on j f, and the moments t_i, t_j (slot_force's operations, the same bits).
[[gnu::always_inline]] inline void add_lanes(const SlotCtx& x, const std::uint32_t* ii,
                                             const std::uint32_t* jj, std::size_t m, const V3& f,
                                             const V3& t_i, const V3& t_j) {
  if (x.owned) [[unlikely]] {
    add_lanes_owned(x, ii, jj, m, f, t_i, t_j);
    return;
  }
  for (std::size_t k = 0; k < m; ++k) {
    const Vec3 fk{f.x[k], f.y[k], f.z[k]};
    x.acc_f[ii[k]] += fk * -1.0;
    x.acc_t[ii[k]] += Vec3{t_i.x[k], t_i.y[k], t_i.z[k]};
    x.acc_f[jj[k]] += fk * 1.0;
    x.acc_t[jj[k]] += Vec3{t_j.x[k], t_j.y[k], t_j.z[k]};
  }
}

// The contact kernel, kLanes slots at a time: slot_force's formulas written branch-free over
// lanes (every arm computed and the lane's result selected), so the compiler vectorises
// them. Lanes k < m take slots[k]; the spare lanes repeat slots[m - 1] and their results are
// dropped. Outputs: the slot's state, and its force and moments added onto its two bodies
// (below). Every slot a step computes goes through this code, so a slot's bits do not depend
// on how the slots are split among threads, and they are slot_force's
// (Assembly.VectorisedKernelMatchesTheScalarKernelBitwise).
//
// The kernel is inlined into contact_slots in every build. Under the sanitizers this file is
// compiled without ASan's use-after-scope check (core_dem/CMakeLists.txt): with that check,
// GCC 12 at -O1 spends minutes in bitmap work over the stack variables of the combined
// function (perf on cc1plus: bitmap_bit_p 54 %, bitmap_set_bit 37 %), which sessions 11-14
// avoided by keeping the kernel out of line there, at 3-6x the sanitizer tests' run time.
// Inlining changes no value (-ffp-contract=off), only the speed.
//
// The computed slots are added onto their bodies (x.acc_f, x.acc_t) here, lane by lane in
// slot order, from the values just computed; the moments are not stored. The chunks come in
// ascending slot order, so every body gets its additions in slot order, its summation order.
// The owned step's passes add only their own range's halves (SlotCtx::own_end, j_only).
// (An overlap found on the way leaves partial sums, which the caller discards with the
// step.)
template <bool Bonds>
[[gnu::always_inline]] inline void slot_chunk(BallContacts& C, const std::uint32_t* J,
                                              const std::uint32_t* slots, std::size_t m,
                                              const SlotCtx& x, long& bad, long& broken) {
  std::uint32_t cc[kLanes], ii[kLanes], jj[kLanes];
  for (std::size_t k = 0; k < kLanes; ++k) {
    cc[k] = slots[k < m ? k : m - 1];
    ii[k] = C.i[cc[k]];
    jj[k] = J[cc[k]];
  }
  V3 pi, pj, vi, vj, oi, oj;
  VD ri, rj;
  gather4(x.kp, ii, 4, pi.x, pi.y, pi.z, ri);
  gather4(x.kp, jj, 4, pj.x, pj.y, pj.z, rj);
  gather_rows8(x.kv, ii, vi.x, vi.y, vi.z, oi.x, oi.y, oi.z);
  gather_rows8(x.kv, jj, vj.x, vj.y, vj.z, oj.x, oj.y, oj.z);
  const V3 d = pj - pi;
  const V3 vrel = vj - vi;
  const V3 v = gather3(C.shear.data(), cc);
  const VD zero = 0.0, one = 1.0;
  const VD dn = x.dashpot_n ? gather(C.damp_n.data(), cc) : zero;
  const VD ds = x.dashpot_s ? gather(C.damp_s.data(), cc) : zero;
  VM bonded(false);
  if constexpr (Bonds) bonded = gather_from(C.bonded, cc) != zero;
  const double dt = x.dt;

  const VD dist2 = dot(d, d);
  const VD rsum = ri + rj;
  // A pair apart (or exactly touching) and not bonded gives zero everywhere.
  const VM touch = dist2 < rsum * rsum;
  // A listed slot touches or is bonded; the select keeps the arithmetic finite if not.
  const VD d2 = select(touch || bonded, dist2, one);
  const VD inv_d2 = one / d2;
  const VD dist = std::experimental::sqrt(d2);
  const V3 n = d * (one / dist);
  const VD gap = dist - rsum;
  const VD ai = ri + 0.5 * gap, aj = rj + 0.5 * gap;
  const V3 vc = vrel - cross(oj, n) * aj - cross(oi, n) * ai;
  const VD vn = dot(vc, n);
  const V3 vt = vc - n * vn;
  const VD spin_d = 0.5 * dt * dot(oi + oj, d);
  const VM in = touch && gap < zero;
  const VD overlap = select(in, -gap, zero);
  // overlap_limit and ball_ball_springs, lane by lane.
  const VD rmin = std::experimental::min(ri, rj);
  const VD mean = 0.5 * rsum;
  const VD limit = x.max_frac * select(mean < 2.0 * rmin, mean, 2.0 * rmin);
  const VM over = in && overlap > limit;
  const VD inv_len = Bonds ? one / rsum : zero;  // the bond's 1 / L
  VD kn = x.law.kn_direct, ks = x.law.ks_direct;
  if (!x.law.direct_stiffness) {
    kn = std::numbers::pi * rmin * rmin * x.law.effective_modulus / rsum;
    ks = kn / x.law.kappa;
  }
  const VD fn_lin = kn * overlap;
  const VD fn_tot = x.dashpot_n ? fn_lin - dn * vn : fn_lin;
  const V3 z3{zero, zero, zero};
  V3 fs = rotate_lanes(v, d, inv_d2, spin_d) - vt * (ks * dt);
  const VD fs_max = x.law.friction * fn_lin;
  const VD fs2 = dot(fs, fs);
  const VM sliding = fs2 > fs_max * fs_max;
  if (std::experimental::any_of(sliding && in)) {
    const VM fs_pos = fs2 > zero;
    const VD cap = fs_max / std::experimental::sqrt(select(fs_pos, fs2, one));
    fs = select(sliding, select(fs_pos, fs * cap, z3), fs);
  }
  V3 f = n * fn_tot + fs;
  if (x.dashpot_s) f = select(sliding, f, f - vt * ds);
  f = select(in, f, z3);
  fs = select(in, fs, z3);
  V3 moment_j = z3;
  [[maybe_unused]] VM broke(false), held(false);
  [[maybe_unused]] VD bfn = zero, bmt = zero;
  [[maybe_unused]] V3 bfs = z3, bmb = z3;
  if constexpr (Bonds) {
    if (std::experimental::any_of(bonded)) {
      const ParallelBondLaw& blaw = x.blaw;
      // bond_geometry, lane by lane.
      const VD rb = blaw.radius_multiplier * rmin;
      const VD area = std::numbers::pi * rb * rb;
      const VD inertia = 0.25 * std::numbers::pi * rb * rb * rb * rb;
      const VD polar = 2.0 * inertia;
      const VD inv_r = one / select(bonded, rb, one);
      const VD inv_r3_pi = inv_r * inv_r * inv_r * std::numbers::inv_pi;
      const VD inv_area = inv_r * inv_r * std::numbers::inv_pi;
      const VD radius_by_i = 4.0 * inv_r3_pi, radius_by_j = 2.0 * inv_r3_pi;
      const VD bkn = blaw.effective_modulus * inv_len;
      const VD bks = bkn * (1.0 / blaw.kappa);
      bfn = gather(C.bond_fn.data(), cc) + bkn * area * vn * dt;
      bfs = rotate_lanes(gather3(C.bond_fs.data(), cc), d, inv_d2, spin_d) - vt * (bks * area * dt);
      const V3 dtheta = (oj - oi) * VD(dt);
      const VD dtheta_t = dot(dtheta, n);
      const V3 dtheta_b = dtheta - n * dtheta_t;
      bmt = gather(C.bond_mt.data(), cc) - bks * polar * dtheta_t;
      bmb = rotate_lanes(gather3(C.bond_mb.data(), cc), d, inv_d2, spin_d) -
            dtheta_b * (bkn * inertia);
      // bond_fails, lane by lane.
      const VD sigma_n = bfn * inv_area;
      const VD r_t = blaw.tensile_strength - sigma_n;
      const VD a_t = blaw.moment_factor * radius_by_i;
      const VM fail_t = r_t <= zero || a_t * a_t * dot(bmb, bmb) >= r_t * r_t;
      const VD r_s = blaw.cohesion - sigma_n * x.tan_fa -
                     blaw.moment_factor * std::experimental::abs(bmt) * radius_by_j;
      const VM fail_s = r_s <= zero || inv_area * inv_area * dot(bfs, bfs) >= r_s * r_s;
      broke = bonded && (fail_t || fail_s);
      held = bonded && !broke;
      f = select(held, f + (bfs - n * bfn), f);  // tension pulls j back toward i
      moment_j = select(held, n * bmt + bmb, z3);
    }
  }
  const V3 nxf = cross(n, f);
  const V3 t_i = nxf * (-ai) - moment_j, t_j = nxf * (-aj) + moment_j;
  const VD fn_out = select(in, fn_lin, zero);
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t c = cc[k];
    C.shear[c] = {fs.x[k], fs.y[k], fs.z[k]};
    C.force[c] = {f.x[k], f.y[k], f.z[k]};
    C.fn[c] = fn_out[k];
  }
  add_lanes(x, ii, jj, m, f, t_i, t_j);
  if constexpr (Bonds) {
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t c = cc[k];
      C.broke[c] = broke[k] ? 1 : 0;
      if (held[k]) {
        C.bond_fn[c] = bfn[k];
        C.bond_fs[c] = {bfs.x[k], bfs.y[k], bfs.z[k]};
        C.bond_mt[c] = bmt[k];
        C.bond_mb[c] = {bmb.x[k], bmb.y[k], bmb.z[k]};
      } else if (broke[k]) {
        C.clear_bond(c);
        ++broken;
      }
    }
  }
  if (std::experimental::any_of(over)) {
    for (std::size_t k = 0; k < m; ++k)
      if (over[k]) bad = std::min(bad, static_cast<long>(cc[k]));
  }
}

// The contact pass over slots [c0, c1): first the slots with something to compute (the
// pair touches, dist < ri + rj, or is bonded) are listed in act (ascending; the count is
// returned), and any other slot whose outputs are not zero yet (it touched last step, fn
// != 0, or its bond broke, broke != 0) gets them zeroed, its shear history with them; then
// the listed slots go through slot_chunk. Only the listed slots have anything to add to
// their bodies. (A bonded slot leaves the list only by breaking, which zeroes its force in
// that step; fn carries over rebuilds, so a slot that touched before one is still seen.)
// listed[s] records whether slot s was listed. slot_chunk adds the slots onto their
// bodies.
template <bool Bonds>
inline std::size_t contact_slots(BallContacts& C, const std::uint32_t* J, std::size_t c0,
                                 std::size_t c1, const SlotCtx& x, std::uint32_t* act,
                                 std::uint8_t* listed, long& bad, long& broken) {
  // Both passes run block by block, so the second finds the slots' indices and the bodies'
  // records the first loaded still in cache, and the first prefetches the velocity records
  // the second will read for its listed slots. The listed slots stay ascending and each
  // slot's result is its own (whatever lanes it shares), so the blocking changes no bit.
  // (Full level, 197k balls, 1 thread, best of 5 alternated specimen_bench runs: 47.2 ms per
  // step unblocked, 46.6 blocked, 40.4 blocked with the prefetch; 256-slot blocks 43.1,
  // 4,096 50.8; the prefetch alone 47.3. The 5k bench is unchanged.)
  constexpr std::size_t kSlotBlock = 1024;
  std::size_t na = 0;
  for (std::size_t b0 = c0; b0 < c1; b0 += kSlotBlock) {
    const std::size_t b1 = std::min(b0 + kSlotBlock, c1);
    const std::size_t first = na;
    for (std::size_t c = b0; c < b1; c += kLanes) {
      const std::size_t m = std::min(kLanes, b1 - c);
      // A full lane group reads its slots' bodies in place; a last, shorter one repeats its
      // last slot in the spare lanes.
      const std::uint32_t* ii = C.i.data() + c;
      const std::uint32_t* jj = J + c;
      std::uint32_t ii_part[kLanes], jj_part[kLanes];
      if (m < kLanes) {
        for (std::size_t k = 0; k < kLanes; ++k) {
          const std::size_t s = c + (k < m ? k : m - 1);
          ii_part[k] = C.i[s];
          jj_part[k] = J[s];
        }
        ii = ii_part;
        jj = jj_part;
      }
      V3 pi, pj;
      VD ri, rj;
      gather4(x.kp, ii, 4, pi.x, pi.y, pi.z, ri);
      gather4(x.kp, jj, 4, pj.x, pj.y, pj.z, rj);
      const V3 d = pj - pi;
      const VD rsum = ri + rj;
      const VM touch = dot(d, d) < rsum * rsum;
      if constexpr (!Bonds) {
        // Without bonds, no branch per slot: every slot is written into the list and the
        // count moves on by its lane's bit, the j records are prefetched for every lane, and
        // the slots to clear (apart now, fn != 0 from last step: one vector compare) take a
        // branch per lane group that is rarely taken. With a branch per slot on touching
        // (63 % of the 20k bench's slots) and then on fn, perf put 18 % of the kernel's
        // samples at the unlisted arm's entry; this form took the 20k bench from 7.56-8.11 s
        // to 6.15-6.25 on one thread and 4.90-5.01 to 4.19-4.37 on two, 5k even (2.90-3.09
        // against 2.87-3.09), the same hashes (reports/bench/profile.md, session 18). With bonds almost every slot is listed and
        // the branch is predicted: this form was 7-15 % slower there, so the bonded pass
        // keeps the branch (the else arm).
        unsigned lst = 0;
        for (std::size_t k = 0; k < m; ++k) lst |= static_cast<unsigned>(touch[k]) << k;
        const VD fnv =
            m == kLanes ? VD(C.fn.data() + c, std::experimental::element_aligned)
                        : lanes([&](std::size_t k) { return C.fn[c + (k < m ? k : m - 1)]; });
        const VM livem = fnv != VD(0.0);
        unsigned live = 0;
        for (std::size_t k = 0; k < m; ++k) live |= static_cast<unsigned>(livem[k]) << k;
        if (m == kLanes) {
          // The whole group's list entries and flags at once (full groups only: the stores
          // write kLanes entries, which a full group's part of act and listed has room for).
          store_listed(lst, static_cast<std::uint32_t>(c), act + na, listed + c);
          na += static_cast<std::size_t>(__builtin_popcount(lst));
        } else {
          for (std::size_t k = 0; k < m; ++k) {
            const unsigned bit = lst >> k & 1u;
            listed[c + k] = static_cast<std::uint8_t>(bit);
            act[na] = static_cast<std::uint32_t>(c + k);
            na += bit;
          }
        }
        for (std::size_t k = 0; k < m; ++k)
          __builtin_prefetch(x.kv + 8 * static_cast<std::size_t>(jj[k]));
        __builtin_prefetch(x.kv + 8 * static_cast<std::size_t>(ii[0]));
        for (unsigned clear = live & ~lst; clear != 0; clear &= clear - 1) {
          const std::size_t s = c + static_cast<std::size_t>(__builtin_ctz(clear));
          C.shear[s] = Vec3{};
          C.force[s] = Vec3{};
          C.fn[s] = 0.0;
        }
      } else {
        for (std::size_t k = 0; k < m; ++k) {
          const std::size_t s = c + k;
          const bool broke = C.broke[s] != 0;
          listed[s] = touch[k] || C.bonded[s] != 0;
          if (listed[s]) {
            act[na++] = static_cast<std::uint32_t>(s);
            __builtin_prefetch(x.kv + 8 * static_cast<std::size_t>(jj[k]));
            __builtin_prefetch(x.kv + 8 * static_cast<std::size_t>(ii[k]));
          } else if (C.fn[s] != 0.0 || broke) {
            C.shear[s] = Vec3{};
            C.force[s] = Vec3{};
            C.fn[s] = 0.0;
            C.broke[s] = 0;
          }
        }
      }
    }
    for (std::size_t k = first; k < na; k += kLanes)
      slot_chunk<Bonds>(C, J, act + k, std::min(kLanes, na - k), x, bad, broken);
  }
  return na;
}

// What the body pass reads and writes, gathered once per step.
struct BodyCtx {
  Bodies* B;
  Vec3* acc_f;
  Vec3* acc_t;
  const PlaneWall* pl;
  std::size_t n_planes;
  const CylinderWall* cyl;
  std::size_t nw;
  Vec3* wall_shear;
  const std::uint8_t* wall_near;
  const Vec3* pos_at_rebuild;
  // The walls' frame of this pass (World::current_frame): the reference point of a body is
  // fa * x0 + fo per component, and fa24 / fo24 repeat them for 8 bodies' 24 components.
  double fa[3], fo[3];
  double fa24[24], fo24[24];
  KinPos* kp;  // the contact kernel's packed copies, kept here
  KinVel* kv;
  double dt, alpha, max_frac;
  Vec3 g;
  bool gravity;
};

inline Vec3 frame_point(const BodyCtx& x, const Vec3& p0) {
  return {x.fa[0] * p0.x + x.fo[0], x.fa[1] * p0.y + x.fo[1], x.fa[2] * p0.z + x.fo[2]};
}

// A body's wall contacts, added onto f and t (its contact sums so far) in wall order, and
// onto its block's partial sums part[wall].
[[gnu::always_inline]] inline void body_walls(std::size_t b, const BodyCtx& x, WallPartial* part,
                                              Vec3& f, Vec3& t, long& bad) {
  Bodies& B = *x.B;
  const Vec3 pos = B.pos[b];
  const double r = B.radius[b];
  const Vec3 v = B.vel[b];
  const Vec3 w = B.omega[b];
  const double dt = x.dt;
  const std::size_t nw = x.nw;
  // Walls: the inward normal n_w, the gap, and the wall's velocity at the contact.
  for (unsigned near = x.wall_near[b]; near != 0; near &= near - 1) {
    const std::size_t k = static_cast<std::size_t>(__builtin_ctz(near));
    Vec3 nw_dir;
    double gap;
    double wall_speed;
    const LinearLaw* law;
    if (k < x.n_planes) {
      nw_dir = x.pl[k].normal;
      gap = dot(pos - x.pl[k].point, nw_dir) - r;
      wall_speed = x.pl[k].speed;
      law = &x.pl[k].law;
    } else {
      const double dx = pos.x - x.cyl->cx, dy = pos.y - x.cyl->cy;
      const double rho = std::sqrt(dx * dx + dy * dy);
      gap = x.cyl->radius - rho - r;
      if (gap >= 0.0) {
        x.wall_shear[b * nw + k] = Vec3{};
        continue;
      }
      nw_dir = rho > 0.0 ? Vec3{-dx / rho, -dy / rho, 0.0} : Vec3{1.0, 0.0, 0.0};
      wall_speed = x.cyl->speed;
      law = &x.cyl->law;
    }
    if (gap >= 0.0) {
      x.wall_shear[b * nw + k] = Vec3{};
      continue;
    }
    const double overlap = -gap;
    if (overlap > x.max_frac * r) bad = std::min(bad, static_cast<long>(b));
    const Springs s = ball_wall_springs(*law, r);
    const Vec3 arm = nw_dir * (-(r - 0.5 * overlap));
    const Vec3 vc = v + cross(w, arm) - nw_dir * wall_speed;
    const double vn = dot(vc, nw_dir);
    const Vec3 vt = vc - nw_dir * vn;
    const double fn_lin = s.kn * overlap;
    double fn_tot = fn_lin;
    const double m = 1.0 / B.inv_mass[b];  // only for a touching wall
    if (law->beta_n > 0.0) fn_tot -= 2.0 * law->beta_n * std::sqrt(m * s.kn) * vn;
    Vec3 fs = rotate_into_plane(x.wall_shear[b * nw + k], nw_dir, 0.0);
    fs -= vt * (s.ks * dt);
    const double fs_max = law->friction * fn_lin;
    const double fs2 = norm2(fs);
    bool sliding = false;
    if (fs2 > fs_max * fs_max) {
      // A frictionless wall (fs_max = 0) skips the root and the division: fs_max / |fs| is
      // then fs_max itself (a zero of its sign) for any fs2 > 0, an infinite one too, so
      // fs * fs_max gives the same bits. (It was the hottest instruction of the wall
      // contacts, which took 12-13 % of the 5k bench's time: reports/bench/profile.md.)
      fs = fs2 > 0.0 ? (fs_max == 0.0 ? fs * fs_max : fs * (fs_max / std::sqrt(fs2))) : Vec3{};
      sliding = true;
    }
    x.wall_shear[b * nw + k] = fs;
    Vec3 fb = nw_dir * fn_tot + fs;
    if (law->beta_s > 0.0 && !sliding) fb -= vt * (2.0 * law->beta_s * std::sqrt(m * s.ks));
    f += fb;
    t += cross(arm, fb);
    part[k].fn += fn_tot;
    part[k].k += s.kn;
    part[k].f -= fb;
  }
}

// One body: its contact sums (added into acc in slot order, consumed and zeroed here), wall
// contacts, gravity, local damping, and the central-difference update.
template <bool Rotation, bool WithClumps>
[[gnu::always_inline]] inline void integrate_body(std::size_t b, const BodyCtx& x,
                                                  WallPartial* part, double& max_d2, long& bad) {
  Bodies& B = *x.B;
  const Vec3 f0 = x.acc_f[b], t0 = x.acc_t[b];
  x.acc_f[b] = Vec3{};
  x.acc_t[b] = Vec3{};
  Vec3 f = f0, t = t0;
  const Vec3 pos = B.pos[b];
  const Vec3 v = B.vel[b];
  const Vec3 w = B.omega[b];
  const double dt = x.dt;
  if (x.wall_near[b] != 0) body_walls(b, x, part, f, t, bad);
  const std::uint8_t flag = B.flags[b];
  if constexpr (WithClumps) {
    if (flag & kClumpMember) {  // integrate_clumps moves it (gravity acts on the clump)
      store(B.force[b], f);
      store(B.torque[b], t);
      return;
    }
  }
  if (x.gravity) f += x.g * B.mass[b];
  store(B.force[b], f);
  store(B.torque[b], t);
  const double alpha = x.alpha;
  Vec3 vn = v;
  if (!(flag & kFixTranslation)) {
    vn = v + locally_damped(f, v, alpha) * (B.inv_mass[b] * dt);
    store(B.vel[b], vn);
  }
  const Vec3 xn = pos + vn * dt;
  store(B.pos[b], xn);
  Vec3 wn = w;
  if constexpr (Rotation) {
    if (!(flag & kFixRotation)) {
      wn = w + locally_damped(t, w, alpha) * (B.inv_inertia[b] * dt);
      store(B.omega[b], wn);
    }
  }
  pack_kin(x.kp[b], x.kv[b], xn, B.radius[b], vn, wn);
  if (!is_finite(xn) || !is_finite(vn)) bad = std::min(bad, static_cast<long>(b));
  max_d2 = std::max(max_d2, norm2(xn - frame_point(x, x.pos_at_rebuild[b])));
}

// kLanes-wide form of integrate_body for 8 consecutive bodies without flags (free, not clump
// members). Their wall contacts are added onto their contact sums first, body by body as
// integrate_body adds them; the rest is component by component, so the three components of
// the 8 bodies are 24 consecutive doubles of each Vec3 array, and the per-body factors are
// spread over their three components. The same operations in the same order as
// integrate_body, so the same bits (dem_bench's state hashes and the golden summary are
// unchanged; Assembly.VectorisedKernelMatchesTheScalarKernelBitwise runs both paths).
constexpr std::size_t kPlainRun = 8;

inline bool plain_run(const BodyCtx& x, std::size_t b) {
  const Bodies& B = *x.B;
  std::uint8_t any = 0;
  for (std::size_t k = 0; k < kPlainRun; ++k) any |= B.flags[b + k];
  return any == 0;
}

template <bool Rotation, class Walls>
[[gnu::always_inline]] inline void integrate_plain_run(std::size_t b0, const BodyCtx& x,
                                                       double& max_d2, long& bad, Walls&& walls) {
  for (std::size_t k = 0; k < kPlainRun; ++k)
    if (x.wall_near[b0 + k] != 0) {
      Vec3 f = x.acc_f[b0 + k], t = x.acc_t[b0 + k];
      walls(b0 + k, f, t);
      store(x.acc_f[b0 + k], f);
      store(x.acc_t[b0 + k], t);
    }
  constexpr std::size_t E = 3 * kPlainRun;
  static_assert(E % kLanes == 0);
  namespace stdx = std::experimental;
  Bodies& B = *x.B;
  double* P = &B.pos[b0].x;
  double* V = &B.vel[b0].x;
  double* W = &B.omega[b0].x;
  double* AF = &x.acc_f[b0].x;
  double* AT = &x.acc_t[b0].x;
  double* F = &B.force[b0].x;
  double* TQ = &B.torque[b0].x;
  const double* P0 = &x.pos_at_rebuild[b0].x;
  const double dt = x.dt, alpha = x.alpha;
  double sm[E], si[E], gm[E], sq[E];
  for (std::size_t e = 0; e < E; ++e) {
    const std::size_t b = b0 + e / 3;
    sm[e] = B.inv_mass[b] * dt;
    si[e] = B.inv_inertia[b] * dt;
    if (x.gravity) gm[e] = (e % 3 == 0 ? x.g.x : e % 3 == 1 ? x.g.y : x.g.z) * B.mass[b];
  }
  const VD zero = 0.0, one = 1.0;
  auto damped = [&](const VD& f, const VD& v) {
    if (!(alpha > 0.0)) return f;
    const VD sg = select(v > zero, one, zero) - select(v < zero, one, zero);
    return f - VD(alpha) * stdx::abs(f) * sg;
  };
  bool finite = true;
  for (std::size_t q = 0; q < E; q += kLanes) {
    VD f(AF + q, stdx::element_aligned), t(AT + q, stdx::element_aligned);
    zero.copy_to(AF + q, stdx::element_aligned);
    zero.copy_to(AT + q, stdx::element_aligned);
    if (x.gravity) f = f + VD(gm + q, stdx::element_aligned);
    f.copy_to(F + q, stdx::element_aligned);
    t.copy_to(TQ + q, stdx::element_aligned);
    const VD v(V + q, stdx::element_aligned);
    const VD vn = v + damped(f, v) * VD(sm + q, stdx::element_aligned);
    vn.copy_to(V + q, stdx::element_aligned);
    const VD xn = VD(P + q, stdx::element_aligned) + vn * VD(dt);
    xn.copy_to(P + q, stdx::element_aligned);
    if constexpr (Rotation) {
      const VD w(W + q, stdx::element_aligned);
      (w + damped(t, w) * VD(si + q, stdx::element_aligned)).copy_to(W + q, stdx::element_aligned);
    }
    const VD ref = VD(x.fa24 + q, stdx::element_aligned) * VD(P0 + q, stdx::element_aligned) +
                   VD(x.fo24 + q, stdx::element_aligned);
    const VD dd = xn - ref;
    (dd * dd).copy_to(sq + q, stdx::element_aligned);
    finite = finite && stdx::all_of(stdx::isfinite(xn)) && stdx::all_of(stdx::isfinite(vn));
  }
  for (std::size_t k = 0; k < kPlainRun; ++k) {
    max_d2 = std::max(max_d2, sq[3 * k] + sq[3 * k + 1] + sq[3 * k + 2]);
    const std::size_t b = b0 + k;
    pack_kin(x.kp[b], x.kv[b], B.pos[b], B.radius[b], B.vel[b], B.omega[b]);
  }
  if (!finite) {
    for (std::size_t k = 0; k < kPlainRun; ++k)
      if (!is_finite(B.pos[b0 + k]) || !is_finite(B.vel[b0 + k]))
        bad = std::min(bad, static_cast<long>(b0 + k));
  }
}

// Bodies [b, e): runs of kPlainRun without flags through the lane form, the others one by
// one (one(b)); walls(b, f, t) adds a body's wall contacts onto f and t.
template <bool Rotation, bool WithClumps, class One, class Walls>
[[gnu::always_inline]] inline void integrate_range(std::size_t b, std::size_t e, const BodyCtx& x,
                                                   double& max_d2, long& bad, One&& one,
                                                   Walls&& walls) {
  while (b < e) {
    if (b + kPlainRun <= e && plain_run(x, b)) {
      integrate_plain_run<Rotation>(b, x, max_d2, bad, walls);
      b += kPlainRun;
    } else {
      one(b);
      ++b;
    }
  }
}

// Bodies [lo, hi) of one reduction block, their wall contacts added onto the block's
// partials part[0..nw) in body order (zeroed first when zero: the block's first body).
// integrate()'s form, and the owned step's, which may form a block in parts.
template <bool Rotation, bool WithClumps>
[[gnu::always_inline]] inline void integrate_block(std::size_t lo, std::size_t hi,
                                                   const BodyCtx& x, WallPartial* part,
                                                   std::size_t nw, bool zero, double& max_d2,
                                                   long& bad) {
  if (zero)
    for (std::size_t w = 0; w < nw; ++w) part[w] = WallPartial{};
  integrate_range<Rotation, WithClumps>(
      lo, hi, x, max_d2, bad,
      [&](std::size_t b) { integrate_body<Rotation, WithClumps>(b, x, part, max_d2, bad); },
      [&](std::size_t b, Vec3& f, Vec3& t) { body_walls(b, x, part, f, t, bad); });
}

}  // namespace detail

using detail::BodyCtx;
using detail::SlotCtx;

SlotCtx World::slot_ctx() {
  SlotCtx x{};
  x.dt = dt_;
  x.law = ball_law;
  x.dashpot_n = ball_law.beta_n > 0.0;
  x.dashpot_s = ball_law.beta_s > 0.0;
  if (bond_law) x.blaw = *bond_law;
  x.tan_fa = std::tan(x.blaw.friction_angle);
  x.pos = bodies.pos.data();
  x.vel = bodies.vel.data();
  x.omg = bodies.omega.data();
  x.rad = bodies.radius.data();
  x.kp = kin_pos_.data()->v;
  x.kv = kin_vel_.data()->v;
  x.max_frac = settings.max_overlap_fraction;
  x.acc_f = acc_force_.data();
  x.acc_t = acc_torque_.data();
  return x;
}

BodyCtx World::body_ctx() {
  BodyCtx x{};
  x.B = &bodies;
  x.acc_f = acc_force_.data();
  x.acc_t = acc_torque_.data();
  x.pl = planes.data();
  x.n_planes = planes.size();
  x.cyl = cylinder ? &*cylinder : nullptr;
  x.nw = static_cast<std::size_t>(n_walls());
  x.wall_shear = wall_shear_.data();
  x.wall_near = wall_near_.data();
  x.pos_at_rebuild = pos_at_rebuild_.data();
  current_frame();
  const double fa[3] = {frame_a_.x, frame_a_.y, frame_a_.z};
  const double fo[3] = {frame_off_.x, frame_off_.y, frame_off_.z};
  for (int k = 0; k < 3; ++k) {
    x.fa[k] = fa[k];
    x.fo[k] = fo[k];
  }
  for (int e = 0; e < 24; ++e) {
    x.fa24[e] = fa[e % 3];
    x.fo24[e] = fo[e % 3];
  }
  x.kp = kin_pos_.data();
  x.kv = kin_vel_.data();
  x.dt = dt_;
  x.alpha = settings.local_damping;
  x.max_frac = settings.max_overlap_fraction;
  x.g = settings.gravity;
  x.gravity = norm2(settings.gravity) > 0.0;
  return x;
}

void World::throw_ball_overlap(long bad) {
  const BallContacts& C = contacts_;
  const double max_frac = settings.max_overlap_fraction;
  const std::uint32_t i = C.i[bad], j = C.j[bad];
  const double ri = bodies.radius[i], rj = bodies.radius[j];
  const double overlap = ri + rj - norm(bodies.pos[j] - bodies.pos[i]);
  std::ostringstream s;
  s << "excessive overlap at step " << step_ << " (stage " << stage << "): bodies " << i
    << " (radius " << ri << " m) and " << j << " (radius " << rj << " m) overlap by " << overlap
    << " m, more than the limit " << overlap_limit(max_frac, ri, rj)
    << " m (max_overlap_fraction " << max_frac
    << " of the mean radius, at most twice that of the smaller radius); lower the timestep "
       "safety factor, the loading speed or the servo gain, or raise "
       "the contact stiffness";
  throw DemError(DemError::Kind::Overlap, s.str());
}

void World::throw_body_bad(long bad) {
  const std::size_t b = static_cast<std::size_t>(bad);
  const Bodies& B = bodies;
  std::ostringstream s;
  if (!is_finite(B.pos[b]) || !is_finite(B.vel[b])) {
    s << "non-finite position or velocity at step " << step_ << " (stage " << stage << ") for "
      << body_text(b, B)
      << "; the run went unstable: lower the timestep safety factor or check the stiffnesses";
    throw DemError(DemError::Kind::NonFinite, s.str());
  }
  s << "excessive wall overlap at step " << step_ << " (stage " << stage << ") for "
    << body_text(b, B) << ", more than " << settings.max_overlap_fraction
    << " of its radius; lower the wall speed, the servo gain or the timestep safety factor";
  throw DemError(DemError::Kind::Overlap, s.str());
}

// One thread: the contact kernel over every slot, then the computed slots' forces and
// moments added in slot order (no parallel region: even a one-thread team costs).
template <bool Bonds>
void World::ball_ball_forces() {
  const std::size_t nc = contacts_.size();
  const SlotCtx x = slot_ctx();
  BallContacts& C = contacts_;
  long bad = std::numeric_limits<long>::max();
  long broken = 0;
  if (settings.reference_kernel) {
    for (std::size_t c = 0; c < nc; ++c) slot_force<Bonds>(C, c, x, bad, broken);
  } else {
    // The vectorised pass with the additions fused into the kernel, in slot order (each
    // body's summation order).
    slot_active_.resize(nc);
    slot_listed_.resize(nc);
    contact_slots<Bonds>(C, C.j.data(), 0, nc, x, slot_active_.data(), slot_listed_.data(), bad,
                         broken);
  }
  bonds_broken_ += broken;
  if (bad != std::numeric_limits<long>::max()) {
    std::fill(acc_force_.begin(), acc_force_.end(), Vec3{});
    std::fill(acc_torque_.begin(), acc_torque_.end(), Vec3{});
    throw_ball_overlap(bad);
  }
}

template <bool Rotation, bool WithClumps>
void World::integrate() {
  const std::size_t n = bodies.size();
  const std::size_t nw = static_cast<std::size_t>(n_walls());
  const std::size_t n_blocks = (n + kBlock - 1) / kBlock;
  const BodyCtx x = body_ctx();
  double max_d2 = 0.0;
  long bad = std::numeric_limits<long>::max();

  for (std::size_t blk = 0; blk < n_blocks; ++blk) {
    WallPartial* part = wall_partials_.data() + blk * std::max<std::size_t>(nw, 1);
    detail::integrate_block<Rotation, WithClumps>(blk * kBlock, std::min(n, (blk + 1) * kBlock),
                                                  x, part, nw, true, max_d2, bad);
  }
  if (bad != std::numeric_limits<long>::max()) throw_body_bad(bad);
  if constexpr (WithClumps) max_d2 = std::max(max_d2, integrate_clumps(Rotation));
  max_disp_ = std::sqrt(max_d2);
  sum_wall_blocks();
}

void World::sum_wall_blocks() {
  const std::size_t n = bodies.size();
  const std::size_t nw = static_cast<std::size_t>(n_walls());
  const std::size_t n_blocks = (n + kBlock - 1) / kBlock;
  wall_sums_.assign(nw, WallPartial{});
  for (std::size_t k = 0; k < nw; ++k) {
    WallPartial& sum = wall_sums_[k];
    for (std::size_t blk = 0; blk < n_blocks; ++blk) {
      const WallPartial& p = wall_partials_[blk * nw + k];
      sum.fn += p.fn;
      sum.k += p.k;
      sum.f += p.f;
    }
  }
}

// The owned multi-thread step. Range t owns the bodies [body_begin[t], body_begin[t+1])
// and the slots whose i it owns (a contiguous range: slots are sorted by i, and i < j). A
// slot whose j belongs to a later range "crosses". Each body sums its contact terms in slot
// order, as on one thread, so the result is bitwise that of one thread:
//  1. each range's kernel pass adds the crossing slots that reach its bodies (their slots
//     precede all of its own; only their j halves), from its own copy of them
//     (Owned::cross), and then runs its own slots, adding straight onto its bodies; the
//     half of a crossing slot that falls on another range goes to the range's sink. A
//     crossing slot is so computed twice, by its i's range (in C) and its j's (in the copy),
//     from the same inputs, with the same bits: the copy, taken when the partition is made,
//     is stepped like the slots it copies and stays equal to them.
//  2. (one barrier; an overlap stops the step here, before anything moves) each range
//     integrates its bodies, forming the wall partials of its reduction blocks as
//     integrate() does; a block a cut splits is formed part by part in range order, each
//     part after the one before it (Owned::wait_block / publish_block); then it writes its
//     bodies' records into the halo entries that other ranges read (Owned::halo_out);
//  3. after the region the wall sums are taken in the fixed-block order of integrate();
//     then, every kBalanceEvery steps, the cuts move.
// The halo is written only in pass 2 and read only in pass 1, the slots and their copies are
// written only in pass 1, so the barrier and the region's end order them.
template <bool Bonds, bool Rotation, bool WithClumps>
void World::owned_step() {
  const int nt = owned_.threads;
  const SlotCtx sx = slot_ctx();
  const BodyCtx bx = body_ctx();
  BallContacts& C = contacts_;
  const std::size_t n = bodies.size();
  const std::size_t nw = static_cast<std::size_t>(n_walls());
  const long none = std::numeric_limits<long>::max();
  slot_active_.resize(C.size());
  slot_listed_.resize(C.size());
  // Unique within 2^32 owned steps (then the epoch wraps).
  const std::uint64_t stamp = (++owned_.epoch & 0xffffffffu) << 32;
  const double region0 = omp_get_wtime();
  // The team may be smaller than nt (OpenMP may grant fewer threads than asked, and tests
  // cap it with settings.team_cap; a region nested where it cannot get threads takes the
  // one-thread path instead, step_threads()): each thread then takes ranges tid, tid + team,
  // ... in rising order, so a split block's part waits only on ranges that can proceed.
  const int asked = settings.team_cap > 0 ? std::min(nt, settings.team_cap) : nt;
#pragma omp parallel num_threads(asked)
  {
    const std::size_t tid = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t team = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t T = static_cast<std::size_t>(nt);
    for (std::size_t t = tid; t < T; t += team) {
      const double t0 = omp_get_wtime();
      SlotCtx x = sx;
      x.owned = true;
      x.own_end = static_cast<std::uint32_t>(owned_.body_begin[t + 1]);
      x.sink = static_cast<std::uint32_t>(owned_.sink(n, t));
      long bad = none, broken = 0;
      // The range's halo entries (written by their bodies' ranges in the last pass 2).
      for (std::size_t e = n + owned_.halo_begin[t]; e < n + owned_.halo_begin[t + 1]; ++e) {
        if (e % 2 == 0) __builtin_prefetch(sx.kp + 4 * e);
        __builtin_prefetch(sx.kv + 8 * e);
      }
      BallContacts& X = owned_.cross[t];
      if (X.size() > 0) {
        // Their overlaps and breaks are counted by the range that owns their i.
        long bad_x = none, broken_x = 0;
        SlotCtx xj = x;
        xj.j_only = true;
        contact_slots<Bonds>(X, X.j.data(), 0, X.size(), xj, owned_.cross_act[t].data(),
                             owned_.cross_listed[t].data(), bad_x, broken_x);
      }
      const std::size_t s0 = owned_.slot_begin[t], s1 = owned_.slot_begin[t + 1];
      contact_slots<Bonds>(C, owned_.jmap.data(), s0, s1, x, slot_active_.data() + s0,
                           slot_listed_.data(), bad, broken);
      Owned::RangeState& st = owned_.range[t];
      st.bad_slot = bad;
      st.bad_body = none;
      st.broken = broken;
      const double dt = omp_get_wtime() - t0;
      st.contact_s += dt;
      st.total_contact_s += dt;
    }
#pragma omp barrier
    long any_bad = none;
    for (const Owned::RangeState& st : owned_.range) any_bad = std::min(any_bad, st.bad_slot);
    if (any_bad == none) {
      for (std::size_t t = tid; t < T; t += team) {
        const double t0 = omp_get_wtime();
        const std::vector<std::uint32_t>& out = owned_.halo_out[t];
        double max_d2 = 0.0, waited = 0.0;
        long bad_b = none;
        const std::size_t b0 = owned_.body_begin[t], b1 = owned_.body_begin[t + 1];
        // Block by block (integrate()'s kBlock), each block's wall partials formed in body
        // order as integrate() forms them. A block a cut splits is formed in parts, one per
        // range, in range order: a part that does not start its block (the range's head)
        // waits until the part before it has been added (the progress stamp that part's
        // range publishes), so the head is run last and the part that starts a block the
        // next range continues (the tail) first, and the wait is normally none.
        auto part_of = [&](std::size_t lo, std::size_t hi) {
          const std::size_t blk = lo / kBlock;
          WallPartial* part = wall_partials_.data() + blk * std::max<std::size_t>(nw, 1);
          const bool first = lo == blk * kBlock;
          if (!first) waited += owned_.wait_block(blk, stamp | lo);
          detail::integrate_block<Rotation, WithClumps>(lo, hi, bx, part, nw, first, max_d2,
                                                        bad_b);
          if (hi < std::min(n, (blk + 1) * kBlock)) owned_.publish_block(blk, stamp | hi);
        };
        const std::size_t head_end =
            b0 % kBlock == 0 ? b0 : std::min(b1, (b0 / kBlock + 1) * kBlock);
        const std::size_t tail_lo = b1 % kBlock != 0 && b1 < n
                                        ? std::max(head_end, b1 / kBlock * kBlock)
                                        : b1;
        if (tail_lo < b1) part_of(tail_lo, b1);
        for (std::size_t lo = head_end; lo < tail_lo; lo += kBlock)
          part_of(lo, std::min(tail_lo, lo + kBlock));
        if (head_end > b0) part_of(b0, head_end);
        // The range's bodies into the halo entries other ranges read, in one run at the end
        // (the writes would otherwise wait on lines the other cores hold), as streaming
        // stores: a velocity record is a whole line, and two position records share one,
        // mostly written by the same range (the entries a range writes are runs), so the
        // lines need not be fetched from the core that read them last (5k, 2 threads,
        // 170-194 ns handoff: the body pass 3-4 us shorter than with plain stores after a
        // prefetch for writing).
        for (const std::uint32_t e : out) stream_halo_entry(n, e);
#if defined(__SSE2__)
        _mm_sfence();  // streaming stores are weakly ordered: before the region's end
#endif
        Owned::RangeState& st = owned_.range[t];
        st.bad_body = bad_b;
        st.max_d2 = max_d2;
        // The balance sees the range's own work, not its wait on the range before it.
        const double dt = omp_get_wtime() - t0 - waited;
        st.body_s += dt;
        st.total_body_s += dt;
      }
    }
  }
  region_s_ += omp_get_wtime() - region0;
  ++region_steps_;
  long bad = none, bad_b = none;
  double max_d2 = 0.0;
  for (const Owned::RangeState& st : owned_.range) {
    bad = std::min(bad, st.bad_slot);
    bonds_broken_ += st.broken;
  }
  if (bad == none)  // else pass 2 did not run
    for (const Owned::RangeState& st : owned_.range) {
      bad_b = std::min(bad_b, st.bad_body);
      max_d2 = std::max(max_d2, st.max_d2);
    }
  if (bad != none) {
    std::fill(acc_force_.begin(), acc_force_.end(), Vec3{});
    std::fill(acc_torque_.begin(), acc_torque_.end(), Vec3{});
    owned_.valid = false;
    throw_ball_overlap(bad);
  }
  if (bad_b != none) {
    owned_.valid = false;
    throw_body_bad(bad_b);
  }
  // Clump members were only given their sums above; their clumps move them now (and the
  // halo copies with them).
  if constexpr (WithClumps) {
    max_d2 = std::max(max_d2, integrate_clumps(Rotation));
    refresh_halo();
  }
  max_disp_ = std::sqrt(max_d2);
  // The wall sums, as integrate() forms them: per wall, the partials in block order.
  sum_wall_blocks();
  if (++owned_.steps_timed >= Owned::kBalanceEvery) rebalance_owned();
}

// Range t's copy of its crossing slots' state: what the kernel reads of a slot (its pair,
// history and bond; the dashpots are copied by partition_owned, as they change only with
// the slots), from the slots as the last kernel pass left them.
void World::copy_cross_state(std::size_t t) {
  BallContacts& X = owned_.cross[t];
  const BallContacts& C = contacts_;
  const std::vector<std::uint32_t>& in = owned_.incoming[t];
  const bool bonds = C.has_bonds();
  for (std::size_t k = 0; k < in.size(); ++k) {
    const std::uint32_t s = in[k];
    X.shear[k] = C.shear[s];
    X.fn[k] = C.fn[s];
    X.broke[k] = C.broke[s];
    if (bonds) {
      X.bonded[k] = C.bonded[s];
      X.bond_fn[k] = C.bond_fn[s];
      X.bond_fs[k] = C.bond_fs[s];
      X.bond_mt[k] = C.bond_mt[s];
      X.bond_mb[k] = C.bond_mb[s];
    }
  }
}

// copy_halo_entry with streaming stores (the caller fences).
void World::stream_halo_entry(std::size_t n, std::size_t e) {
#if defined(__SSE2__)
  const double* sp = kin_pos_[owned_.halo_src[e]].v;
  const double* sv = kin_vel_[owned_.halo_src[e]].v;
  double* dp = kin_pos_[n + e].v;
  double* dv = kin_vel_[n + e].v;
  for (int k = 0; k < 4; k += 2) _mm_stream_pd(dp + k, _mm_load_pd(sp + k));
  for (int k = 0; k < 8; k += 2) _mm_stream_pd(dv + k, _mm_load_pd(sv + k));
#else
  copy_halo_entry(n, e);
#endif
}

// The halo entries from their bodies' records (after anything that wrote the records
// outside the owned region's pass 2).
void World::refresh_halo() {
  if (!owned_.valid) return;
  const std::size_t n = bodies.size();
  for (std::size_t e = 0; e < owned_.halo_src.size(); ++e) copy_halo_entry(n, e);
}

// The owned partition for the current slots: the body ranges at the fractions the timing has
// settled on (even at first), the slot range of each and the crossing slots that reach it,
// with their copy. How the work is split never changes a value: each slot's result is its
// own, and each body adds its terms in slot order whoever owns it.
void World::build_owned(int nt) {
  const std::size_t T = static_cast<std::size_t>(nt);
  if (owned_.threads != nt || owned_.body_frac.size() != T + 1) {
    owned_.body_frac.assign(T + 1, 0.0);
    for (std::size_t t = 0; t <= T; ++t)
      owned_.body_frac[t] = static_cast<double>(t) / static_cast<double>(T);
  }
  owned_.threads = nt;
  // The summed times are kept over rebuilds (a run may have many) while the count holds.
  if (owned_.range.size() != T) {
    owned_.range.assign(T, Owned::RangeState{});
    region_s_ = 0.0;
    region_steps_ = 0;
  }
  for (Owned::RangeState& st : owned_.range) st.contact_s = st.body_s = 0.0;
  owned_.steps_timed = 0;
  owned_.block_progress.resize((bodies.size() + kBlock - 1) / kBlock);
  // The ranges' sinks, past the bodies (zero-filled; nothing reads them).
  const std::size_t n = bodies.size();
  acc_force_.resize(owned_.sink(n, T));
  acc_torque_.resize(owned_.sink(n, T));
  partition_owned();
}

void World::partition_owned() {
  const std::size_t n = bodies.size();
  const BallContacts& C = contacts_;
  const std::size_t nc = C.size();
  const std::size_t T = static_cast<std::size_t>(owned_.threads);
  auto cut = [](double frac, std::size_t len) {
    return std::min(len, static_cast<std::size_t>(frac * static_cast<double>(len) + 0.5));
  };
  owned_.body_begin.assign(T + 1, n);
  owned_.slot_begin.assign(T + 1, nc);
  owned_.body_begin[0] = owned_.slot_begin[0] = 0;
  for (std::size_t t = 1; t < T; ++t) {
    owned_.body_begin[t] = std::max(owned_.body_begin[t - 1], cut(owned_.body_frac[t], n));
    const std::uint32_t b0 = static_cast<std::uint32_t>(owned_.body_begin[t]);
    owned_.slot_begin[t] = static_cast<std::size_t>(
        std::lower_bound(C.i.begin(), C.i.end(), b0) - C.i.begin());
  }
  owned_.incoming.assign(T, {});
  std::vector<std::uint32_t> owner_of(n);
  for (std::size_t r = 0; r < T; ++r)
    for (std::size_t b = owned_.body_begin[r]; b < owned_.body_begin[r + 1]; ++b)
      owner_of[b] = static_cast<std::uint32_t>(r);
  for (std::size_t r = 0; r < T; ++r)
    for (std::size_t s = owned_.slot_begin[r]; s < owned_.slot_begin[r + 1]; ++s) {
      const std::uint32_t o = owner_of[C.j[s]];
      if (o != r) owned_.incoming[o].push_back(static_cast<std::uint32_t>(s));
    }
  owned_.cross.resize(T);
  owned_.cross_act.resize(T);
  owned_.cross_listed.resize(T);
  for (std::size_t t = 0; t < T; ++t) {
    const std::vector<std::uint32_t>& in = owned_.incoming[t];
    const std::size_t m = in.size();
    BallContacts& X = owned_.cross[t];
    X.i.resize(m);
    X.j.resize(m);
    X.shear.resize(m);
    X.force.resize(m);
    X.fn.resize(m);
    X.broke.resize(m);
    X.damp_n.resize(m);
    X.damp_s.resize(m);
    if (C.has_bonds()) {
      X.bonded.resize(m);
      X.bond_fn.resize(m);
      X.bond_fs.resize(m);
      X.bond_mt.resize(m);
      X.bond_mb.resize(m);
    } else {
      X.bonded.clear();
      X.bond_fn.clear();
      X.bond_fs.clear();
      X.bond_mt.clear();
      X.bond_mb.clear();
    }
    for (std::size_t k = 0; k < m; ++k) {
      X.i[k] = C.i[in[k]];
      X.j[k] = C.j[in[k]];
      X.damp_n[k] = C.damp_n[in[k]];
      X.damp_s[k] = C.damp_s[in[k]];
    }
    owned_.cross_act[t].resize(m);
    owned_.cross_listed[t].resize(m);
    copy_cross_state(t);
  }
  // The halo.
  // Per range, the bodies of other ranges its passes read (kept only as the halo entries).
  std::vector<std::vector<std::uint32_t>> imports(T);
  for (std::size_t t = 0; t < T; ++t) {
    for (const std::uint32_t s : owned_.incoming[t]) {
      imports[t].push_back(C.i[s]);
      imports[owner_of[C.i[s]]].push_back(C.j[s]);
    }
  }
  owned_.halo_begin.assign(T + 1, 0);
  owned_.halo_src.clear();
  owned_.halo_out.assign(T, {});
  for (std::size_t t = 0; t < T; ++t) {
    std::vector<std::uint32_t>& l = imports[t];
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
    owned_.halo_begin[t] = owned_.halo_src.size();
    for (const std::uint32_t b : l) {
      owned_.halo_out[owner_of[b]].push_back(static_cast<std::uint32_t>(owned_.halo_src.size()));
      owned_.halo_src.push_back(b);
    }
  }
  owned_.halo_begin[T] = owned_.halo_src.size();
  auto entry = [&](std::size_t t, std::uint32_t b) {  // range t's halo entry of body b
    const std::vector<std::uint32_t>& l = imports[t];
    const auto at = std::lower_bound(l.begin(), l.end(), b) - l.begin();
    return static_cast<std::uint32_t>(n + owned_.halo_begin[t] + static_cast<std::size_t>(at));
  };
  owned_.jmap = C.j;
  for (std::size_t t = 0; t < T; ++t) {
    for (std::size_t s = owned_.slot_begin[t]; s < owned_.slot_begin[t + 1]; ++s)
      if (C.j[s] >= owned_.body_begin[t + 1]) owned_.jmap[s] = entry(t, C.j[s]);
    BallContacts& X = owned_.cross[t];
    for (std::size_t k = 0; k < X.size(); ++k) X.i[k] = entry(t, X.i[k]);
  }
  kin_pos_.resize(n + owned_.halo_src.size());
  kin_vel_.resize(n + owned_.halo_src.size());
  owned_.valid = true;
  refresh_halo();
}

// Every Owned::kBalanceEvery steps: the body ranges are moved toward equal measured times
// per thread (balance.hpp; a thread waiting at the barrier or at the region's end is time
// lost; the cause may be the data or the core, e.g. a busy host's sibling thread).
void World::rebalance_owned() {
  bool moved;
  if (settings.partition_shuffle_seed != 0) {
    // Cuts at random, sorted; a third of them on a range end (empty ranges).
    std::mt19937_64 rng(settings.partition_shuffle_seed + static_cast<unsigned>(step_));
    std::uniform_real_distribution<double> u(-0.5, 1.5);
    std::vector<double>& f = owned_.body_frac;
    for (std::size_t t = 1; t + 1 < f.size(); ++t) f[t] = std::clamp(u(rng), 0.0, 1.0);
    std::sort(f.begin() + 1, f.end() - 1);
    moved = true;
  } else {
    std::vector<double> time;
    for (const Owned::RangeState& st : owned_.range) time.push_back(st.contact_s + st.body_s);
    moved = detail::balance_cuts(owned_.body_frac, time);
  }
  for (Owned::RangeState& st : owned_.range) st.contact_s = st.body_s = 0.0;
  owned_.steps_timed = 0;
  if (moved) partition_owned();
}

double World::Owned::wait_block(std::size_t blk, std::uint64_t v) const {
  // The part waited for is normally done already (it is its range's first work, unless
  // that range lies inside the block and waits itself); on an oversubscribed host its
  // thread may not be running, so the wait yields after a while. Returns the time waited.
  if (block_progress[blk].v.load(std::memory_order_acquire) == v) return 0.0;
  const double t0 = omp_get_wtime();
  for (int spins = 0; block_progress[blk].v.load(std::memory_order_acquire) != v;) {
    if (spins < 4096) {
      ++spins;
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
    } else {
      std::this_thread::yield();
    }
  }
  return omp_get_wtime() - t0;
}

World::ThreadProfile World::thread_profile() const {
  ThreadProfile p;
  for (const Owned::RangeState& st : owned_.range) {
    p.contact_s.push_back(st.total_contact_s);
    p.body_s.push_back(st.total_body_s);
  }
  p.region_s = region_s_;
  p.steps = region_steps_;
  return p;
}

void World::reset_thread_profile() {
  for (Owned::RangeState& st : owned_.range) st.total_contact_s = st.total_body_s = 0.0;
  region_s_ = 0.0;
  region_steps_ = 0;
}

void World::update_walls() {
  const std::size_t nw = static_cast<std::size_t>(n_walls());
  for (std::size_t k = 0; k < nw; ++k) {
    const WallPartial& sum = wall_sums_[k];
    if (k < planes.size()) {
      PlaneWall& w = planes[k];
      w.force = sum.f;
      w.normal_force = sum.fn;
      w.stiffness = sum.k;
      w.stress = sum.fn / plane_area(w);
    } else {
      CylinderWall& c = *cylinder;
      c.normal_force = sum.fn;
      c.stiffness = sum.k;
      const double h = cylinder_height();
      c.stress = h > 0.0 ? sum.fn / (2.0 * std::numbers::pi * c.radius * h) : 0.0;
    }
  }
  auto servo_speed = [&](const Servo& s, double stress, double area, double k) {
    double v;
    if (k > 0.0)
      v = s.gain_factor * area / (k * dt_) * (s.target_stress - stress);
    else
      v = s.target_stress > stress ? s.max_speed : -s.max_speed;
    return std::clamp(v, -s.max_speed, s.max_speed);
  };
  double drift = 0.0;
  for (std::size_t k = 0; k < planes.size(); ++k) {
    PlaneWall& w = planes[k];
    if (w.servo.enabled) {
      w.speed = servo_speed(w.servo, w.stress, plane_area(w), w.stiffness);
    } else if (w.accel > 0.0) {
      const double dv = w.accel * dt_;
      w.speed = std::clamp(w.target_speed, w.speed - dv, w.speed + dv);
    }
    w.point += w.normal * (w.speed * dt_);
    if (k < wall_at_rebuild_.size())
      drift = std::max(drift, std::abs(dot(w.point, w.normal) - wall_at_rebuild_[k]));
  }
  if (cylinder) {
    CylinderWall& c = *cylinder;
    if (c.servo.enabled) {
      const double area = 2.0 * std::numbers::pi * c.radius * cylinder_height();
      c.speed = servo_speed(c.servo, c.stress, area, c.stiffness);
    }
    c.radius -= c.speed * dt_;
    if (!wall_at_rebuild_.empty())
      drift = std::max(drift, std::abs(c.radius - wall_at_rebuild_.back()));
  }
  wall_drift_ = drift;
}

long World::install_bonds(double bond_gap) {
  if (!bond_law)
    throw DemError(DemError::Kind::Setup, "install_bonds: the scene has no parallel-bond law");
  if (bond_gap < 0.0) throw DemError(DemError::Kind::Setup, "install_bonds: bond gap must be >= 0");
  if (stale_) rebuild();
  contacts_.enable_bonds();
  // Candidate pairs must reach the bond gap even when it exceeds the skin.
  if (bond_gap >= skin_) {
    search_.find_pairs(bodies.pos, bodies.radius, bond_gap * 1.01, pairs_, step_threads());
    if (!clumps.empty()) drop_clump_internal_pairs();
    contacts_.rebuild(pairs_, step_threads());
    owned_.valid = false;
    pos_at_rebuild_ = bodies.pos;
    max_disp_ = 0.0;
    capture_frame();
    update_wall_lists();
  }
  long added = 0;
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    if (contacts_.bonded[c]) continue;
    const std::uint32_t i = contacts_.i[c], j = contacts_.j[c];
    const double gap = norm(bodies.pos[j] - bodies.pos[i]) - bodies.radius[i] - bodies.radius[j];
    if (gap <= bond_gap) {
      contacts_.clear_bond(c);
      contacts_.bonded[c] = 1;
      ++added;
    }
  }
  update_timestep();
  update_slot_damping();
  guards_.reset_energy();
  return added;
}

double World::coordination_number() const {
  if (bodies.size() == 0) return 0.0;
  long k = 0;
  const bool bonds = contacts_.has_bonds();
  for (std::size_t c = 0; c < contacts_.size(); ++c)
    if (contacts_.fn[c] > 0.0 || (bonds && contacts_.bonded[c])) ++k;
  return 2.0 * static_cast<double>(k) / static_cast<double>(bodies.size());
}

long World::bonds_intact() const {
  long k = 0;
  for (std::uint8_t b : contacts_.bonded) k += b;
  return k;
}

double World::unbalanced_force_ratio() const {
  double net = 0.0, contact = 0.0;
  long nc = 0;
  std::size_t free_bodies = bodies.size();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (bodies.flags[b] & (kFixTranslation | kClumpMember)) continue;
    net += norm(bodies.force[b]);
  }
  if (!clumps.empty()) {  // a clump counts as one body with its net force
    free_bodies += clumps.size();
    for (std::size_t b = 0; b < bodies.size(); ++b)
      free_bodies -= (bodies.flags[b] & kClumpMember) ? 1 : 0;
    for (std::size_t k = 0; k < clumps.size(); ++k)
      if (!(clumps.flags[k] & kFixTranslation)) net += norm(clumps.force[k]);
  }
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    const double m = norm(contacts_.force[c]);
    if (m > 0.0) {
      contact += m;
      ++nc;
    }
  }
  if (nc == 0 || contact == 0.0) return net > 0.0 ? 1.0 : 0.0;
  return (net / static_cast<double>(free_bodies)) / (contact / static_cast<double>(nc));
}

double World::kinetic_energy() const {
  // At the time of the last force evaluation t_n: velocities are stored at t_n + dt/2, so
  // they are taken back half a step (leapfrog synchronisation).
  double kinetic = 0.0;
  const double h = 0.5 * dt_;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (bodies.flags[b] & kClumpMember) continue;  // counted with its clump below
    const double m = bodies.mass[b], r = bodies.radius[b];
    Vec3 v = bodies.vel[b], w = bodies.omega[b];
    if (!(bodies.flags[b] & kFixTranslation)) v -= bodies.force[b] * (bodies.inv_mass[b] * h);
    if (settings.rotation && !(bodies.flags[b] & kFixRotation))
      w -= bodies.torque[b] * (bodies.inv_inertia[b] * h);
    kinetic += 0.5 * m * norm2(v) + 0.5 * 0.4 * m * r * r * norm2(w);
  }
  for (std::size_t k = 0; k < clumps.size(); ++k) {
    Vec3 v = clumps.vel[k], L = clumps.ang_mom[k];
    if (!(clumps.flags[k] & kFixTranslation)) v -= clumps.force[k] * (clumps.inv_mass[k] * h);
    if (settings.rotation && !(clumps.flags[k] & kFixRotation)) L -= clumps.torque[k] * h;
    const Vec3 Lb = rotate_inverse(clumps.orient[k], L);
    const Vec3 iv = clumps.inv_inertia[k], I = clumps.inertia[k];
    const Vec3 wb{Lb.x * iv.x, Lb.y * iv.y, Lb.z * iv.z};
    kinetic += 0.5 * clumps.mass[k] * norm2(v) +
               0.5 * (I.x * wb.x * wb.x + I.y * wb.y * wb.y + I.z * wb.z * wb.z);
  }
  return kinetic;
}

namespace {

// The sum of term(0) + ... + term(n - 1) in fixed blocks of kBlock items, each block summed in
// order and the blocks added in order: the same bits at any thread count.
template <class Term>
double block_sum(std::size_t n, int nt, Term&& term) {
  const std::size_t n_blocks = (n + kBlock - 1) / kBlock;
  std::vector<double> part(n_blocks, 0.0);
  const std::ptrdiff_t nbs = static_cast<std::ptrdiff_t>(n_blocks);
#pragma omp parallel for num_threads(nt) schedule(static) if (nt > 1 && nbs > 1)
  for (std::ptrdiff_t k = 0; k < nbs; ++k) {
    const std::size_t lo = static_cast<std::size_t>(k) * kBlock;
    const std::size_t hi = std::min(n, lo + kBlock);
    double sum = 0.0;
    for (std::size_t i = lo; i < hi; ++i) sum += term(i);
    part[static_cast<std::size_t>(k)] = sum;
  }
  double total = 0.0;
  for (const double p : part) total += p;
  return total;
}

}  // namespace

Energies World::energies() const {
  // Everything at the time of the last force evaluation t_n: velocities are stored at
  // t_n + dt/2 and positions at t_n + dt, so both are taken back (leapfrog synchronisation).
  // The strain sums go in fixed blocks over the threads (block_sum): the energy guard calls
  // this every check_every steps, and serially it was the step's largest part outside the
  // parallel region (5k balls, 2 threads: 0.6 % of the samples, about 2.3 us a step).
  Energies e;
  e.kinetic = kinetic_energy();
  const bool bonds = contacts_.has_bonds() && bond_law.has_value();
  const int nt = step_threads();
  const double contacts = block_sum(contacts_.size(), nt, [&](std::size_t c) {
    const std::uint32_t i = contacts_.i[c], j = contacts_.j[c];
    const double ri = bodies.radius[i], rj = bodies.radius[j];
    double u = 0.0;
    if (contacts_.fn[c] > 0.0) {
      const Springs s = ball_ball_springs(ball_law, ri, rj);
      u += 0.5 * contacts_.fn[c] * contacts_.fn[c] / s.kn;
      if (s.ks > 0.0) u += 0.5 * norm2(contacts_.shear[c]) / s.ks;
    }
    if (bonds && contacts_.bonded[c]) {
      const BondGeometry g = bond_geometry(*bond_law, ri, rj);
      u += 0.5 * contacts_.bond_fn[c] * contacts_.bond_fn[c] / (g.kn * g.area);
      u += 0.5 * norm2(contacts_.bond_fs[c]) / (g.ks * g.area);
      u += 0.5 * contacts_.bond_mt[c] * contacts_.bond_mt[c] / (g.ks * g.polar);
      u += 0.5 * norm2(contacts_.bond_mb[c]) / (g.kn * g.inertia);
    }
    return u;
  });
  const std::size_t nw = static_cast<std::size_t>(n_walls());
  const double walls = block_sum(bodies.size(), nt, [&](std::size_t b) {
    const double r = bodies.radius[b];
    const Vec3 x = bodies.pos[b] - bodies.vel[b] * dt_;
    double u = 0.0;
    for (std::size_t k = 0; k < planes.size(); ++k) {
      const Vec3 p = planes[k].point - planes[k].normal * (planes[k].speed * dt_);
      const double gap = dot(x - p, planes[k].normal) - r;
      if (gap < 0.0) {
        const Springs s = ball_wall_springs(planes[k].law, r);
        u += 0.5 * s.kn * gap * gap;
        if ((b + 1) * nw <= wall_shear_.size() && s.ks > 0.0)
          u += 0.5 * norm2(wall_shear_[b * nw + k]) / s.ks;
      }
    }
    if (cylinder) {
      const double dx = x.x - cylinder->cx, dy = x.y - cylinder->cy;
      const double radius = cylinder->radius + cylinder->speed * dt_;
      const double gap = radius - std::sqrt(dx * dx + dy * dy) - r;
      if (gap < 0.0) {
        const Springs s = ball_wall_springs(cylinder->law, r);
        u += 0.5 * s.kn * gap * gap;
      }
    }
    return u;
  });
  e.strain = contacts + walls;
  return e;
}

}  // namespace demcal::dem
