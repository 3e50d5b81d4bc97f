// Time stepping of the World: rebuild when any body has moved half the skin, ball-ball forces
// per slot (each computed once), a per-body pass that gathers them in slot order, adds wall
// contacts, gravity and local damping and integrates (central differences), then the walls.
// Every reduction runs in a fixed order, so results do not depend on the thread count.
#include "demcal/dem/world.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace demcal::dem {

namespace {

constexpr std::size_t kBlock = 1024;  // bodies per fixed reduction block

// Rotates a stored tangential vector into the plane normal to n and keeps its magnitude
// (the tilt of the contact plane), then turns it about n by the mean spin (the twist).
inline Vec3 rotate_into_plane(const Vec3& v, const Vec3& n, double twist_angle) {
  const double mag2 = norm2(v);
  if (mag2 == 0.0) return v;
  Vec3 t = v - n * dot(v, n);
  t += cross(n, t) * twist_angle;
  const double t2 = norm2(t);
  if (t2 == 0.0) return Vec3{};
  return t * std::sqrt(mag2 / t2);
}

inline double sgn(double v) {
  return (v > 0.0) - (v < 0.0);
}

std::string body_text(std::size_t b, const Bodies& bodies) {
  std::ostringstream s;
  s << "body " << b << " (radius " << bodies.radius[b] << " m, at " << bodies.pos[b].x << ", "
    << bodies.pos[b].y << ", " << bodies.pos[b].z << ")";
  return s.str();
}

}  // namespace

int World::step_threads() const {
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

void World::step(long n) {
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
    if (stale_ || 2.0 * max_disp_ > skin_) {
      rebuild();
    } else if (2.0 * (max_disp_ + wall_list_disp_ + wall_drift_) > skin_) {
      update_wall_lists();  // the ball-ball slots are still valid; only walls came close
    }
    // On one thread the contact loop adds each slot's force and moments straight onto its
    // two bodies (slot order, so each body sums in the adjacency order of the gather: the
    // same additions, bitwise the same result) and the body pass skips the gather.
    if (step_threads() == 1) {
      ball_ball_forces<Bonds, true>();
      integrate<Rotation, WithClumps, true>();
    } else {
      ball_ball_forces<Bonds, false>();
      integrate<Rotation, WithClumps, false>();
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
    skin_ = 0.4 * *std::min_element(bodies.radius.begin(), bodies.radius.end());
  }
  search_.find_pairs(bodies.pos, bodies.radius, skin_, pairs_, step_threads());
  if (!clumps.empty()) drop_clump_internal_pairs();
  contacts_.rebuild(pairs_, n);
  acc_force_.assign(n, Vec3{});
  acc_torque_.assign(n, Vec3{});
  pos_at_rebuild_ = bodies.pos;
  max_disp_ = 0.0;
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
  for (std::size_t b = 0; b < n; ++b) {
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
  {
    const bool dn = ball_law.beta_n > 0.0, ds = ball_law.beta_s > 0.0;
    for (std::size_t c = 0; c < contacts_.size(); ++c) {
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
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    const std::uint32_t i = contacts_.i[c], j = contacts_.j[c];
    const double ri = bodies.radius[i], rj = bodies.radius[j];
    const double gap = norm(bodies.pos[j] - bodies.pos[i]) - ri - rj;
    const bool bonded = bonds && contacts_.bonded[c];
    if (gap > 0.0 && !bonded) continue;
    const Springs s = ball_ball_springs(ball_law, ri, rj);
    double k_tr = std::max(s.kn, s.ks), k_sh = s.ks, k_bend = 0.0;
    if (bonded) {
      const BondGeometry g = bond_geometry(*bond_law, ri, rj);
      k_tr += std::max(g.kn, g.ks) * g.area;
      k_sh += g.ks * g.area;
      k_bend = std::max(g.kn * g.inertia, g.ks * g.polar);
    }
    kt[i] += k_tr;
    kt[j] += k_tr;
    kr[i] += k_sh * ri * ri + k_bend;
    kr[j] += k_sh * rj * rj + k_bend;
  }
  double dt_min = std::numeric_limits<double>::infinity();
  const bool with_clumps = !clumps.empty();
  for (std::size_t b = 0; b < n; ++b) {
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
    const double estimate = settings.dt_safety * dt_min;
    if (dt_ == 0.0 || estimate < dt_ || estimate > 1.1 * dt_) dt_ = estimate;
  }
  if (!(dt_ > 0.0) || !std::isfinite(dt_))
    throw DemError(DemError::Kind::Setup,
                   "no finite critical time step: check the contact stiffnesses and masses");
}

template <bool Bonds, bool Scatter>
void World::ball_ball_forces() {
  const std::size_t nc = contacts_.size();
  const double dt = dt_;
  const LinearLaw law = ball_law;
  const bool dashpot_n = law.beta_n > 0.0, dashpot_s = law.beta_s > 0.0;
  ParallelBondLaw blaw{};
  if constexpr (Bonds) blaw = *bond_law;
  const double tan_fa = std::tan(blaw.friction_angle);
  const Vec3* pos = bodies.pos.data();
  const Vec3* vel = bodies.vel.data();
  const Vec3* omg = bodies.omega.data();
  const double* rad = bodies.radius.data();
  BallContacts& C = contacts_;
  const double max_frac = settings.max_overlap_fraction;
  long bad = std::numeric_limits<long>::max();
  long broken = 0;

  Vec3* acc_f = acc_force_.data();
  Vec3* acc_t = acc_torque_.data();

  const int nt = step_threads();
#pragma omp parallel for if (!Scatter) num_threads(nt) schedule(static) reduction(min : bad) \
    reduction(+ : broken)
  for (std::size_t c = 0; c < nc; ++c) {
    const std::uint32_t i = C.i[c], j = C.j[c];
    const Vec3 d = pos[j] - pos[i];
    const double dist2 = norm2(d);
    const double ri = rad[i], rj = rad[j];
    const double rsum = ri + rj;
    bool bonded = false;
    if constexpr (Bonds) bonded = C.bonded[c] != 0;
    if constexpr (Bonds) C.broke[c] = 0;
    if (!bonded && dist2 >= rsum * rsum) {
      // Outputs are already zero when the slot was apart last step too (fn > 0 whenever it
      // touched; a bond that held it wrote force or torque, so Bonds clears always).
      // Scatter adds nothing: the gather's zero terms leave every sum unchanged (a sum
      // starts at +0 and adding +-0 keeps it).
      if (Bonds || C.fn[c] != 0.0) {
        C.shear[c] = Vec3{};
        C.force[c] = Vec3{};
        if constexpr (!Scatter) {
          C.torque[2 * c] = Vec3{};
          C.torque[2 * c + 1] = Vec3{};
        }
        C.fn[c] = 0.0;
      }
      continue;
    }
    const double dist = std::sqrt(dist2);
    const Vec3 n = d * (1.0 / dist);
    const double gap = dist - rsum;
    const double ai = ri + 0.5 * gap, aj = rj + 0.5 * gap;  // arms to the contact point
    const Vec3 vc = vel[j] - vel[i] - cross(omg[j], n) * aj - cross(omg[i], n) * ai;
    const double vn = dot(vc, n);
    const Vec3 vt = vc - n * vn;
    const double twist = 0.5 * dot(omg[i] + omg[j], n) * dt;
    Vec3 f{};
    Vec3 moment_j{};
    double fn_lin = 0.0;
    if (gap < 0.0) {
      const double overlap = -gap;
      if (overlap > overlap_limit(max_frac, ri, rj)) bad = std::min(bad, static_cast<long>(c));
      const Springs s = ball_ball_springs(law, ri, rj);
      fn_lin = s.kn * overlap;
      double fn_tot = fn_lin;
      if (dashpot_n) fn_tot -= C.damp_n[c] * vn;
      Vec3 fs = rotate_into_plane(C.shear[c], n, twist);
      fs -= vt * (s.ks * dt);
      const double fs_max = law.friction * fn_lin;
      const double fs2 = norm2(fs);
      bool sliding = false;
      if (fs2 > fs_max * fs_max) {
        fs = fs2 > 0.0 ? fs * (fs_max / std::sqrt(fs2)) : Vec3{};
        sliding = true;
      }
      C.shear[c] = fs;
      // The force on j: repulsion along n, shear opposing the slip of j relative to i.
      f = n * fn_tot + fs;
      if (dashpot_s && !sliding) f -= vt * C.damp_s[c];
    } else {
      C.shear[c] = Vec3{};
    }
    if constexpr (Bonds) {
      if (bonded) {
        const BondGeometry g = bond_geometry(blaw, ri, rj);
        double& bfn = C.bond_fn[c];
        bfn += g.kn * g.area * vn * dt;  // separation raises tension
        Vec3 bfs = rotate_into_plane(C.bond_fs[c], n, twist) - vt * (g.ks * g.area * dt);
        const Vec3 dtheta = (omg[j] - omg[i]) * dt;
        const double dtheta_t = dot(dtheta, n);
        const Vec3 dtheta_b = dtheta - n * dtheta_t;
        double bmt = C.bond_mt[c] - g.ks * g.polar * dtheta_t;
        Vec3 bmb = rotate_into_plane(C.bond_mb[c], n, twist) - dtheta_b * (g.kn * g.inertia);
        const double sigma = bfn / g.area + blaw.moment_factor * norm(bmb) * g.radius / g.inertia;
        const double tau =
            norm(bfs) / g.area + blaw.moment_factor * std::abs(bmt) * g.radius / g.polar;
        const double strength_s = blaw.cohesion - (bfn / g.area) * tan_fa;
        if (sigma >= blaw.tensile_strength || tau >= strength_s) {
          C.bonded[c] = 0;
          C.bond_fn[c] = 0.0;
          C.bond_fs[c] = Vec3{};
          C.bond_mt[c] = 0.0;
          C.bond_mb[c] = Vec3{};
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
    if constexpr (Scatter) {
      acc_f[i] += f * -1.0;
      acc_t[i] += t_i;
      acc_f[j] += f * 1.0;
      acc_t[j] += t_j;
    } else {
      C.torque[2 * c] = t_i;
      C.torque[2 * c + 1] = t_j;
    }
    C.fn[c] = fn_lin;
  }
  bonds_broken_ += broken;
  if (bad != std::numeric_limits<long>::max()) {
    std::fill(acc_force_.begin(), acc_force_.end(), Vec3{});
    std::fill(acc_torque_.begin(), acc_torque_.end(), Vec3{});
    const std::uint32_t i = C.i[bad], j = C.j[bad];
    const double ri = bodies.radius[i], rj = bodies.radius[j];
    const double overlap = ri + rj - norm(pos[j] - pos[i]);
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
}

template <bool Rotation, bool WithClumps, bool Scatter>
void World::integrate() {
  const std::size_t n = bodies.size();
  const std::size_t nw = static_cast<std::size_t>(n_walls());
  const std::size_t n_blocks = (n + kBlock - 1) / kBlock;
  const double dt = dt_;
  const double alpha = settings.local_damping;
  const Vec3 g = settings.gravity;
  const bool gravity = norm2(g) > 0.0;
  const BallContacts& C = contacts_;
  const std::size_t n_planes = planes.size();
  const PlaneWall* pl = planes.data();
  const CylinderWall* cyl = cylinder ? &*cylinder : nullptr;
  Bodies& B = bodies;
  double max_d2 = 0.0;
  long bad = std::numeric_limits<long>::max();

  const int nt = step_threads();
#pragma omp parallel for if (!Scatter) num_threads(nt) schedule(static) reduction(max : max_d2) \
    reduction(min : bad)
  for (std::size_t blk = 0; blk < n_blocks; ++blk) {
    WallPartial* part = wall_partials_.data() + blk * std::max<std::size_t>(nw, 1);
    for (std::size_t w = 0; w < nw; ++w) part[w] = WallPartial{};
    const std::size_t b_end = std::min(n, (blk + 1) * kBlock);
    for (std::size_t b = blk * kBlock; b < b_end; ++b) {
      Vec3 f{}, t{};
      if constexpr (Scatter) {
        f = acc_force_[b];
        t = acc_torque_[b];
        acc_force_[b] = Vec3{};
        acc_torque_[b] = Vec3{};
      } else {
        for (std::uint32_t e = C.adj_start[b]; e < C.adj_start[b + 1]; ++e) {
          const std::uint32_t a = C.adj[e];
          const double side = (a & 1u) ? 1.0 : -1.0;  // force is on j; i gets minus it
          f += C.force[a >> 1] * side;
          t += C.torque[a];
        }
      }
      const Vec3 x = B.pos[b];
      const double r = B.radius[b];
      const Vec3 v = B.vel[b];
      const Vec3 w = B.omega[b];
      // Walls: the inward normal n_w, the gap, and the wall's velocity at the contact.
      for (unsigned near = wall_near_[b]; near != 0; near &= near - 1) {
        const std::size_t k = static_cast<std::size_t>(__builtin_ctz(near));
        Vec3 nw_dir;
        double gap;
        double wall_speed;
        const LinearLaw* law;
        if (k < n_planes) {
          nw_dir = pl[k].normal;
          gap = dot(x - pl[k].point, nw_dir) - r;
          wall_speed = pl[k].speed;
          law = &pl[k].law;
        } else {
          const double dx = x.x - cyl->cx, dy = x.y - cyl->cy;
          const double rho = std::sqrt(dx * dx + dy * dy);
          gap = cyl->radius - rho - r;
          if (gap >= 0.0) {
            wall_shear_[b * nw + k] = Vec3{};
            continue;
          }
          nw_dir = rho > 0.0 ? Vec3{-dx / rho, -dy / rho, 0.0} : Vec3{1.0, 0.0, 0.0};
          wall_speed = cyl->speed;
          law = &cyl->law;
        }
        if (gap >= 0.0) {
          wall_shear_[b * nw + k] = Vec3{};
          continue;
        }
        const double overlap = -gap;
        if (overlap > settings.max_overlap_fraction * r) bad = std::min(bad, static_cast<long>(b));
        const Springs s = ball_wall_springs(*law, r);
        const Vec3 arm = nw_dir * (-(r - 0.5 * overlap));
        const Vec3 vc = v + cross(w, arm) - nw_dir * wall_speed;
        const double vn = dot(vc, nw_dir);
        const Vec3 vt = vc - nw_dir * vn;
        const double fn_lin = s.kn * overlap;
        double fn_tot = fn_lin;
        const double m = 1.0 / B.inv_mass[b];  // only for a touching wall
        if (law->beta_n > 0.0) fn_tot -= 2.0 * law->beta_n * std::sqrt(m * s.kn) * vn;
        Vec3 fs = rotate_into_plane(wall_shear_[b * nw + k], nw_dir, 0.0);
        fs -= vt * (s.ks * dt);
        const double fs_max = law->friction * fn_lin;
        const double fs2 = norm2(fs);
        bool sliding = false;
        if (fs2 > fs_max * fs_max) {
          fs = fs2 > 0.0 ? fs * (fs_max / std::sqrt(fs2)) : Vec3{};
          sliding = true;
        }
        wall_shear_[b * nw + k] = fs;
        Vec3 fb = nw_dir * fn_tot + fs;
        if (law->beta_s > 0.0 && !sliding) fb -= vt * (2.0 * law->beta_s * std::sqrt(m * s.ks));
        f += fb;
        t += cross(arm, fb);
        part[k].fn += fn_tot;
        part[k].k += s.kn;
        part[k].f -= fb;
      }
      const std::uint8_t flag = B.flags[b];
      if constexpr (WithClumps) {
        if (flag & kClumpMember) {  // integrate_clumps moves it (gravity acts on the clump)
          B.force[b] = f;
          B.torque[b] = t;
          continue;
        }
      }
      if (gravity) f += g * B.mass[b];
      B.force[b] = f;
      B.torque[b] = t;
      Vec3 vn = v;
      if (!(flag & kFixTranslation)) {
        Vec3 fd = f;
        if (alpha > 0.0) {
          fd.x -= alpha * std::abs(f.x) * sgn(v.x);
          fd.y -= alpha * std::abs(f.y) * sgn(v.y);
          fd.z -= alpha * std::abs(f.z) * sgn(v.z);
        }
        vn = v + fd * (B.inv_mass[b] * dt);
        B.vel[b] = vn;
      }
      const Vec3 xn = x + vn * dt;
      B.pos[b] = xn;
      if constexpr (Rotation) {
        if (!(flag & kFixRotation)) {
          Vec3 td = t;
          if (alpha > 0.0) {
            td.x -= alpha * std::abs(t.x) * sgn(w.x);
            td.y -= alpha * std::abs(t.y) * sgn(w.y);
            td.z -= alpha * std::abs(t.z) * sgn(w.z);
          }
          B.omega[b] = w + td * (B.inv_inertia[b] * dt);
        }
      }
      if (!is_finite(xn) || !is_finite(vn)) bad = std::min(bad, static_cast<long>(b));
      max_d2 = std::max(max_d2, norm2(xn - pos_at_rebuild_[b]));
    }
  }
  if (bad != std::numeric_limits<long>::max()) {
    const std::size_t b = static_cast<std::size_t>(bad);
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
  if constexpr (WithClumps) max_d2 = std::max(max_d2, integrate_clumps(Rotation));
  max_disp_ = std::sqrt(max_d2);
}

void World::update_walls() {
  const std::size_t n = bodies.size();
  const std::size_t nw = static_cast<std::size_t>(n_walls());
  const std::size_t n_blocks = (n + kBlock - 1) / kBlock;
  for (std::size_t k = 0; k < nw; ++k) {
    WallPartial sum;
    for (std::size_t blk = 0; blk < n_blocks; ++blk) {
      const WallPartial& p = wall_partials_[blk * nw + k];
      sum.fn += p.fn;
      sum.k += p.k;
      sum.f += p.f;
    }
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
    if (w.servo.enabled) w.speed = servo_speed(w.servo, w.stress, plane_area(w), w.stiffness);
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
    contacts_.rebuild(pairs_, bodies.size());
    pos_at_rebuild_ = bodies.pos;
    max_disp_ = 0.0;
    update_wall_lists();
  }
  long added = 0;
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    if (contacts_.bonded[c]) continue;
    const std::uint32_t i = contacts_.i[c], j = contacts_.j[c];
    const double gap = norm(bodies.pos[j] - bodies.pos[i]) - bodies.radius[i] - bodies.radius[j];
    if (gap <= bond_gap) {
      contacts_.bonded[c] = 1;
      contacts_.bond_fn[c] = 0.0;
      contacts_.bond_fs[c] = Vec3{};
      contacts_.bond_mt[c] = 0.0;
      contacts_.bond_mb[c] = Vec3{};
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

Energies World::energies() const {
  // Everything at the time of the last force evaluation t_n: velocities are stored at
  // t_n + dt/2 and positions at t_n + dt, so both are taken back (leapfrog synchronisation).
  Energies e;
  const double h = 0.5 * dt_;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (bodies.flags[b] & kClumpMember) continue;  // counted with its clump below
    const double m = bodies.mass[b], r = bodies.radius[b];
    Vec3 v = bodies.vel[b], w = bodies.omega[b];
    if (!(bodies.flags[b] & kFixTranslation)) v -= bodies.force[b] * (bodies.inv_mass[b] * h);
    if (settings.rotation && !(bodies.flags[b] & kFixRotation))
      w -= bodies.torque[b] * (bodies.inv_inertia[b] * h);
    e.kinetic += 0.5 * m * norm2(v) + 0.5 * 0.4 * m * r * r * norm2(w);
  }
  for (std::size_t k = 0; k < clumps.size(); ++k) {
    Vec3 v = clumps.vel[k], L = clumps.ang_mom[k];
    if (!(clumps.flags[k] & kFixTranslation)) v -= clumps.force[k] * (clumps.inv_mass[k] * h);
    if (settings.rotation && !(clumps.flags[k] & kFixRotation)) L -= clumps.torque[k] * h;
    const Vec3 Lb = rotate_inverse(clumps.orient[k], L);
    const Vec3 iv = clumps.inv_inertia[k], I = clumps.inertia[k];
    const Vec3 wb{Lb.x * iv.x, Lb.y * iv.y, Lb.z * iv.z};
    e.kinetic += 0.5 * clumps.mass[k] * norm2(v) +
                 0.5 * (I.x * wb.x * wb.x + I.y * wb.y * wb.y + I.z * wb.z * wb.z);
  }
  const bool bonds = contacts_.has_bonds() && bond_law.has_value();
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    const std::uint32_t i = contacts_.i[c], j = contacts_.j[c];
    const double ri = bodies.radius[i], rj = bodies.radius[j];
    if (contacts_.fn[c] > 0.0) {
      const Springs s = ball_ball_springs(ball_law, ri, rj);
      e.strain += 0.5 * contacts_.fn[c] * contacts_.fn[c] / s.kn;
      if (s.ks > 0.0) e.strain += 0.5 * norm2(contacts_.shear[c]) / s.ks;
    }
    if (bonds && contacts_.bonded[c]) {
      const BondGeometry g = bond_geometry(*bond_law, ri, rj);
      e.strain += 0.5 * contacts_.bond_fn[c] * contacts_.bond_fn[c] / (g.kn * g.area);
      e.strain += 0.5 * norm2(contacts_.bond_fs[c]) / (g.ks * g.area);
      e.strain += 0.5 * contacts_.bond_mt[c] * contacts_.bond_mt[c] / (g.ks * g.polar);
      e.strain += 0.5 * norm2(contacts_.bond_mb[c]) / (g.kn * g.inertia);
    }
  }
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const double r = bodies.radius[b];
    const Vec3 x = bodies.pos[b] - bodies.vel[b] * dt_;
    for (std::size_t k = 0; k < planes.size(); ++k) {
      const Vec3 p = planes[k].point - planes[k].normal * (planes[k].speed * dt_);
      const double gap = dot(x - p, planes[k].normal) - r;
      if (gap < 0.0) {
        const Springs s = ball_wall_springs(planes[k].law, r);
        e.strain += 0.5 * s.kn * gap * gap;
        const std::size_t nw = static_cast<std::size_t>(n_walls());
        if ((b + 1) * nw <= wall_shear_.size() && s.ks > 0.0)
          e.strain += 0.5 * norm2(wall_shear_[b * nw + k]) / s.ks;
      }
    }
    if (cylinder) {
      const double dx = x.x - cylinder->cx, dy = x.y - cylinder->cy;
      const double radius = cylinder->radius + cylinder->speed * dt_;
      const double gap = radius - std::sqrt(dx * dx + dy * dy) - r;
      if (gap < 0.0) {
        const Springs s = ball_wall_springs(cylinder->law, r);
        e.strain += 0.5 * s.kn * gap * gap;
      }
    }
  }
  return e;
}

}  // namespace demcal::dem
