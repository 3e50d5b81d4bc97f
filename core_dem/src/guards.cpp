// The between-step guards of guards.hpp: wall work every step (a few flops per wall), servo
// counters every step, the escape and energy checks every check_every steps.
#include "demcal/dem/guards.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "demcal/dem/world.hpp"

namespace demcal::dem {

namespace {

std::string where(const World& w) {
  std::ostringstream s;
  s << "at step " << w.step_count() << " (stage " << w.stage << ")";
  return s.str();
}

std::string body_at(const World& w, std::size_t b) {
  std::ostringstream s;
  const Vec3 x = w.bodies.pos[b];
  s << "body " << b << " (radius " << w.bodies.radius[b] << " m, at " << x.x << ", " << x.y << ", "
    << x.z << ")";
  return s.str();
}

std::string wall_name(const World& w, std::size_t k) {
  if (k < w.planes.size()) return "plane " + std::to_string(k);
  return "the cylinder";
}

}  // namespace

void GuardMonitor::after_step(const World& w) {
  const double dt = w.dt();
  for (const PlaneWall& p : w.planes) work_ += p.normal_force * p.speed * dt;
  if (w.cylinder) work_ += w.cylinder->normal_force * w.cylinder->speed * dt;
  // A body with a prescribed velocity is driven like a wall: the driver does -F.v on it.
  const Bodies& B = w.bodies;
  if (B.size() != known_bodies_) refresh_prescribed(w);
  for (const std::uint32_t b : prescribed_) {
    if (B.flags[b] & kFixTranslation) work_ -= dot(B.force[b], B.vel[b]) * dt;
    if (B.flags[b] & kFixRotation) work_ -= dot(B.torque[b], B.omega[b]) * dt;
  }
  const Clumps& C = w.clumps;
  for (const std::uint32_t k : prescribed_clumps_) {
    if (C.flags[k] & kFixTranslation) work_ -= dot(C.force[k], C.vel[k]) * dt;
    if (C.flags[k] & kFixRotation) work_ -= dot(C.torque[k], C.omega[k]) * dt;
  }
  check_servos(w);
  const GuardSettings& g = w.settings.guards;
  if (g.check_every <= 0 || w.step_count() % g.check_every != 0) return;
  refresh_prescribed(w);
  if (g.escape) check_escape(w);
  if (g.energy && !w.settings.density_scaling && !(w.settings.density_scaling_factor > 1.0))
    check_energy(w);
}

void GuardMonitor::refresh_prescribed(const World& w) {
  // Clump members move with their clump: the clump's own flags say whether it is driven.
  constexpr std::uint8_t kFixed = kFixTranslation | kFixRotation;
  prescribed_.clear();
  for (std::size_t b = 0; b < w.bodies.size(); ++b)
    if ((w.bodies.flags[b] & kFixed) && !(w.bodies.flags[b] & kClumpMember))
      prescribed_.push_back(static_cast<std::uint32_t>(b));
  prescribed_clumps_.clear();
  for (std::size_t k = 0; k < w.clumps.size(); ++k)
    if (w.clumps.flags[k] & kFixed) prescribed_clumps_.push_back(static_cast<std::uint32_t>(k));
  known_bodies_ = w.bodies.size();
}

void GuardMonitor::check_servos(const World& w) {
  const std::size_t nw = w.planes.size() + (w.cylinder ? 1 : 0);
  if (servo_ok_step_.size() != nw) {
    servo_ok_step_.assign(nw, w.step_count());
    servo_was_on_.assign(nw, 0);
  }
  for (std::size_t k = 0; k < nw; ++k) {
    const bool plane = k < w.planes.size();
    const Servo& s = plane ? w.planes[k].servo : w.cylinder->servo;
    const double stress = plane ? w.planes[k].stress : w.cylinder->stress;
    if (!s.enabled || s.max_steps_off <= 0) {
      servo_was_on_[k] = 0;
      continue;
    }
    const double goal = std::isnan(s.guard_stress) ? s.target_stress : s.guard_stress;
    const double err = std::abs(stress - goal) / std::max(std::abs(goal), 1.0);
    // A servo just switched on counts from the step before (its first off-target step is 1).
    if (!servo_was_on_[k]) servo_ok_step_[k] = w.step_count() - 1;
    if (err <= s.tolerance) servo_ok_step_[k] = w.step_count();
    servo_was_on_[k] = 1;
    if (w.step_count() - servo_ok_step_[k] > s.max_steps_off) {
      std::ostringstream m;
      m << "servo of " << wall_name(w, k) << " did not converge " << where(w) << ": its stress "
        << stress << " Pa has been more than " << 100 * s.tolerance << " % from the target "
        << goal << " Pa";
      if (goal != s.target_stress) m << " (the servo's setpoint now " << s.target_stress << " Pa)";
      m << " for " << s.max_steps_off
        << " steps; raise the servo gain or its speed cap (now " << s.gain_factor << " and "
        << s.max_speed << " m/s), or check that the target can be reached";
      throw DemError(DemError::Kind::Servo, m.str());
    }
  }
}

void GuardMonitor::check_escape(const World& w) const {
  const Bodies& B = w.bodies;
  for (std::size_t b = 0; b < B.size(); ++b) {
    const Vec3 x = B.pos[b];
    const double r = B.radius[b];
    double beyond = -1.0;  // how far the centre lies outside the wall face
    std::size_t wall = 0;
    for (std::size_t k = 0; k < w.planes.size(); ++k) {
      const double d = -dot(x - w.planes[k].point, w.planes[k].normal);
      if (d > beyond) {
        beyond = d;
        wall = k;
      }
    }
    if (w.cylinder) {
      const double dx = x.x - w.cylinder->cx, dy = x.y - w.cylinder->cy;
      const double d = std::sqrt(dx * dx + dy * dy) - w.cylinder->radius;
      if (d > beyond) {
        beyond = d;
        wall = w.planes.size();
      }
    }
    if (beyond > r) {
      std::ostringstream m;
      m << body_at(w, b) << " escaped through " << wall_name(w, wall) << " " << where(w)
        << ": its centre is " << beyond << " m beyond the wall face, more than its radius; "
        << "lower the wall speed, the servo gain or the timestep safety factor, or raise the "
           "ball-facet stiffness";
      throw DemError(DemError::Kind::Escape, m.str());
    }
  }
}

void GuardMonitor::check_energy(const World& w) {
  const Energies e = w.energies();
  double grav = 0.0;  // potential energy -m g.x at the time of the last force evaluation
  const Vec3 g = w.settings.gravity;
  if (norm2(g) > 0.0) {
    for (std::size_t b = 0; b < w.bodies.size(); ++b)
      if (!(w.bodies.flags[b] & kClumpMember))
        grav -= w.bodies.mass[b] * dot(g, w.bodies.pos[b] - w.bodies.vel[b] * w.dt());
    for (std::size_t k = 0; k < w.clumps.size(); ++k)
      grav -= w.clumps.mass[k] * dot(g, w.clumps.pos[k] - w.clumps.vel[k] * w.dt());
  }
  const double energy = e.kinetic + e.strain + grav;
  if (!have_baseline_) {
    have_baseline_ = true;
    energy_then_ = energy;
    stored_then_ = e.kinetic + e.strain;
    work_then_ = work_;
    streak_ = 0;
    return;
  }
  const double work = work_ - work_then_;
  const double created = (energy - energy_then_) - work;
  if (created > 0.0) {
    if (streak_ == 0) {
      streak_scale_ = stored_then_;
      streak_created_ = 0.0;
      streak_start_step_ = w.step_count() - w.settings.guards.check_every;
    }
    ++streak_;
    streak_created_ += created;
    streak_scale_ += std::abs(work);
  } else {
    streak_ = 0;
  }
  energy_then_ = energy;
  stored_then_ = e.kinetic + e.strain;
  work_then_ = work_;
  const GuardSettings& gs = w.settings.guards;
  if (streak_ >= gs.energy_checks && streak_created_ > gs.energy_growth * streak_scale_) {
    // Name the body that carries the most kinetic energy: where the instability shows first.
    std::size_t worst = 0;
    double worst_ke = -1.0;
    for (std::size_t b = 0; b < w.bodies.size(); ++b) {
      const double ke = w.bodies.mass[b] * norm2(w.bodies.vel[b]);
      if (ke > worst_ke) {
        worst_ke = ke;
        worst = b;
      }
    }
    std::ostringstream m;
    m << "kinetic energy grows without bound " << where(w) << ": " << streak_created_
      << " J were created from nothing over " << streak_ << " checks since step "
      << streak_start_step_ << " (energy at their start plus external work " << streak_scale_
      << " J; kinetic now " << e.kinetic << " J, the most on " << body_at(w, worst)
      << "); the integration is unstable: lower numerics.timestep_safety (now "
      << w.settings.dt_safety << ", dt " << w.dt()
      << " s) or the fixed time step, or check for "
         "a contact much stiffer than the others";
    throw DemError(DemError::Kind::Unstable, m.str());
  }
}

}  // namespace demcal::dem
