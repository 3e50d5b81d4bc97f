// The clump part of the World: adding and resizing clumps, dropping contacts inside a clump,
// their critical time step, and the rigid-body step (member forces summed in member order,
// central differences for the centroid, angular momentum and a midpoint orientation update
// in the principal frame). Only the clump instantiations of World::step call into here.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "demcal/dem/local_damping.hpp"
#include "demcal/dem/world.hpp"

namespace demcal::dem {

namespace {

inline Vec3 hadamard(const Vec3& a, const Vec3& b) {
  return {a.x * b.x, a.y * b.y, a.z * b.z};
}

}  // namespace

std::size_t World::add_clump(const ClumpShape& shape, const UnionProperties& props, double density,
                             const Vec3& centroid, const Quat& orientation, const Vec3& v,
                             const Vec3& w, std::uint8_t flag) {
  if (shape.centre.empty() || shape.radius.size() != shape.centre.size())
    throw DemError(DemError::Kind::Setup, "add_clump: a shape needs one radius per member");
  if (!(density > 0.0) || !(props.volume > 0.0))
    throw DemError(DemError::Kind::Setup, "add_clump: density and union volume must be > 0");
  Clumps& C = clumps;
  const std::size_t k = C.size();
  const Quat q = normalized(orientation * props.axes);  // principal -> world
  C.pos.push_back(centroid);
  C.vel.push_back(v);
  C.omega.push_back(w);
  C.force.emplace_back();
  C.torque.emplace_back();
  C.orient.push_back(q);
  C.density.push_back(density);
  C.scale.push_back(1.0);
  C.unit_volume.push_back(props.volume);
  C.unit_principal.push_back(props.principal);
  C.flags.push_back(flag);
  C.mass.push_back(0.0);
  C.inv_mass.push_back(0.0);
  C.inertia.emplace_back();
  C.inv_inertia.emplace_back();
  C.volume.push_back(0.0);
  C.ang_mom.emplace_back();
  if (C.of_body.size() < bodies.size()) C.of_body.resize(bodies.size(), -1);
  for (std::size_t m = 0; m < shape.centre.size(); ++m) {
    const Vec3 off = rotate_inverse(props.axes, shape.centre[m] - props.centroid);
    C.unit_offset.push_back(off);
    C.unit_radius.push_back(shape.radius[m]);
    const std::size_t b = bodies.add_sphere(centroid + rotate(q, off), shape.radius[m], density, v,
                                            w, static_cast<std::uint8_t>(flag | kClumpMember));
    C.member.push_back(static_cast<std::uint32_t>(b));
    C.of_body.push_back(static_cast<std::int32_t>(k));
  }
  C.member_start.push_back(static_cast<std::uint32_t>(C.member.size()));
  set_clump_scale(k, 1.0);
  invalidate();
  return k;
}

void World::set_clump_scale(std::size_t k, double s) {
  Clumps& C = clumps;
  C.scale[k] = s;
  const double rho = C.density[k];
  C.volume[k] = C.unit_volume[k] * s * s * s;
  C.mass[k] = rho * C.volume[k];
  C.inv_mass[k] = 1.0 / C.mass[k];
  const double s5 = s * s * s * s * s;
  C.inertia[k] = C.unit_principal[k] * (rho * s5);
  C.inv_inertia[k] = {1.0 / C.inertia[k].x, 1.0 / C.inertia[k].y, 1.0 / C.inertia[k].z};
  // Angular momentum follows the (kept) angular velocity.
  const Vec3 wb = rotate_inverse(C.orient[k], C.omega[k]);
  C.ang_mom[k] = rotate(C.orient[k], hadamard(C.inertia[k], wb));
  for (std::uint32_t e = C.member_start[k]; e < C.member_start[k + 1]; ++e) {
    const std::uint32_t b = C.member[e];
    bodies.set_radius(b, C.unit_radius[e] * s);
    // A member's own mass is not the clump's; its inertial mass is (wall and contact dashpots
    // read inv_mass).
    bodies.inv_mass[b] = C.inv_mass[k];
  }
  place_members(k);
}

void World::place_members(std::size_t k) {
  Clumps& C = clumps;
  const Vec3 X = C.pos[k], V = C.vel[k], W = C.omega[k];
  const double s = C.scale[k];
  for (std::uint32_t e = C.member_start[k]; e < C.member_start[k + 1]; ++e) {
    const std::uint32_t b = C.member[e];
    const Vec3 arm = rotate(C.orient[k], C.unit_offset[e] * s);
    bodies.pos[b] = X + arm;
    bodies.vel[b] = V + cross(W, arm);
    bodies.omega[b] = W;
  }
}

void World::drop_clump_internal_pairs() {
  const Clumps& C = clumps;
  pairs_.erase(std::remove_if(pairs_.begin(), pairs_.end(),
                              [&C](std::uint64_t key) {
                                const std::int32_t a = C.clump_of(key >> 32);
                                return a >= 0 && a == C.clump_of(key & 0xffffffffu);
                              }),
               pairs_.end());
}

// A clump's critical step: its mass against the sum of its members' stiffnesses, its smallest
// principal moment against their rotational stiffness about the centroid (arm |offset| + r).
void World::clump_timestep(const std::vector<double>& kt, const std::vector<double>& kr,
                           double& dt_min) {
  Clumps& C = clumps;
  for (std::size_t k = 0; k < C.size(); ++k) {
    double K = 0.0, Kr = 0.0;
    for (std::uint32_t e = C.member_start[k]; e < C.member_start[k + 1]; ++e) {
      const std::uint32_t b = C.member[e];
      const double arm = norm(C.unit_offset[e]) * C.scale[k] + bodies.radius[b];
      K += kt[b];
      Kr += kr[b] + kt[b] * arm * arm;
    }
    const double m = C.mass[k];
    const Vec3 I = C.inertia[k];
    const double i_min = std::min({I.x, I.y, I.z});
    if (settings.density_scaling) {
      const double target = settings.density_scaling_dt / settings.dt_safety;
      C.inv_mass[k] = 1.0 / std::max(m, K * target * target);
      const double floor_i = Kr * target * target;
      C.inv_inertia[k] = {1.0 / std::max(I.x, floor_i), 1.0 / std::max(I.y, floor_i),
                          1.0 / std::max(I.z, floor_i)};
      for (std::uint32_t e = C.member_start[k]; e < C.member_start[k + 1]; ++e)
        bodies.inv_mass[C.member[e]] = C.inv_mass[k];
      continue;
    }
    dt_min = std::min(dt_min, std::sqrt(m / K));
    if (settings.rotation) dt_min = std::min(dt_min, std::sqrt(i_min / Kr));
  }
}

double World::integrate_clumps(bool rotation) {
  Clumps& C = clumps;
  Bodies& B = bodies;
  const std::size_t nk = C.size();
  const double dt = dt_;
  const double alpha = settings.local_damping;
  const Vec3 g = settings.gravity;
  double max_d2 = 0.0;
  long bad = std::numeric_limits<long>::max();
  const int nt = step_threads();
#pragma omp parallel for num_threads(nt) schedule(static) reduction(max                     \
                                                                    : max_d2) reduction(min \
                                                                                        : bad)
  for (std::size_t k = 0; k < nk; ++k) {
    const Vec3 X = C.pos[k];
    Vec3 F = g * C.mass[k], T{};
    for (std::uint32_t e = C.member_start[k]; e < C.member_start[k + 1]; ++e) {
      const std::uint32_t b = C.member[e];
      F += B.force[b];
      T += B.torque[b] + cross(B.pos[b] - X, B.force[b]);
    }
    C.force[k] = F;
    C.torque[k] = T;
    const std::uint8_t flag = C.flags[k];
    if (!(flag & kFixTranslation)) {
      const Vec3 v = C.vel[k];
      C.vel[k] = v + locally_damped(F, v, alpha) * (C.inv_mass[k] * dt);
    }
    C.pos[k] = X + C.vel[k] * dt;
    if (rotation && !(flag & kFixRotation)) {
      const Vec3 w = C.omega[k];
      const Vec3 td = locally_damped(T, w, alpha);
      // Angular momentum at the half step, then the orientation by a midpoint rule: the
      // angular velocity at t + dt/2 is taken from L in the orientation predicted half a step
      // on (Fincham 1992's leapfrog for rotation). L is exactly conserved without torque.
      const Vec3 L = C.ang_mom[k] + td * dt;
      C.ang_mom[k] = L;
      const Quat q = C.orient[k];
      const Vec3 iv = C.inv_inertia[k];
      const Vec3 w0 = rotate(q, hadamard(iv, rotate_inverse(q, L)));
      const Quat q_half = normalized(rotation_quat(w0 * (0.5 * dt)) * q);
      const Vec3 w_half = rotate(q_half, hadamard(iv, rotate_inverse(q_half, L)));
      C.orient[k] = normalized(rotation_quat(w_half * dt) * q);
      C.omega[k] = w_half;
    } else if (rotation) {
      C.orient[k] = normalized(rotation_quat(C.omega[k] * dt) * C.orient[k]);
    }
    place_members(k);
    if (!is_finite(C.pos[k]) || !is_finite(C.vel[k]) || !is_finite(C.omega[k]))
      bad = std::min(bad, static_cast<long>(k));
    for (std::uint32_t e = C.member_start[k]; e < C.member_start[k + 1]; ++e) {
      const std::uint32_t b = C.member[e];
      max_d2 = std::max(max_d2, norm2(B.pos[b] - frame_ref(pos_at_rebuild_[b])));
      pack_body(b);  // the contact kernel's copy: place_members moved it
    }
  }
  if (bad != std::numeric_limits<long>::max()) {
    std::ostringstream s;
    s << "non-finite position or velocity at step " << step_ << " (stage " << stage
      << ") for clump " << bad << " (at " << C.pos[bad].x << ", " << C.pos[bad].y << ", "
      << C.pos[bad].z
      << "); the run went unstable: lower the timestep safety factor or check "
         "the stiffnesses";
    throw DemError(DemError::Kind::NonFinite, s.str());
  }
  return max_d2;
}

}  // namespace demcal::dem
