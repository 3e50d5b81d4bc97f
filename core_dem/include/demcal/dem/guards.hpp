// Run-time guards checked between steps: bodies escaping the walls, servo walls that stay off
// their target, and mechanical energy created from nothing (an unstable integration). The
// per-step guards (non-finite values, excessive overlap) live in the force and integration
// loops of world.cpp; these cost a pass over the bodies or contacts, so they run every
// `check_every` steps. Each stops the run with a DemError naming what, where and what to change.
#pragma once

#include <cstdint>
#include <vector>

namespace demcal::dem {

class World;

struct GuardSettings {
  long check_every = 100;  // steps between the escape and energy checks; 0 turns them off
  // Escape: a body whose centre lies beyond a wall face (plane or cylinder) by more than its
  // radius, i.e. wholly outside the walls.
  bool escape = true;
  // Energy: at each check the energy created since the last one is
  //   (E now - E then) - (work done in between by the walls and by prescribed-motion bodies),  E =
  //   kinetic + strain + gravity,
  // which a stable run keeps at or below zero: damping, dashpots and sliding only take energy,
  // and the leapfrog error only swings the measured E between H and H / (1 - (omega dt / 2)^2)
  // for a conserved H (a factor 2.8 at 0.8 of the stability limit omega dt = 2). The run stops
  // when `energy_checks` consecutive checks each created energy and together more than
  // `energy_growth` times the energy at the start of that streak plus the wall work done
  // during it; an unstable mode multiplies E by orders of magnitude per check. Off with
  // density scaling (the inertial masses are not the real ones, so that balance does not hold).
  bool energy = true;
  int energy_checks = 3;
  double energy_growth = 3.0;
};

// The state the guards keep between checks; owned by a World, driven by World::step.
class GuardMonitor {
 public:
  // After every step: wall work, the servo counters and, every check_every steps, the checks.
  void after_step(const World& w);
  // Starts the energy balance afresh (after radii, laws or bonds changed the stored energy).
  void reset_energy() { have_baseline_ = false; }
  // The bodies were renumbered: the prescribed-motion list is remade before its next use.
  void bodies_renumbered() { known_bodies_ = static_cast<std::size_t>(-1); }
  // J done on the bodies since the start by the walls and by bodies with prescribed motion.
  double external_work() const { return work_; }

 private:
  void check_escape(const World& w) const;
  void check_energy(const World& w);
  void check_servos(const World& w);
  void refresh_prescribed(const World& w);

  double work_ = 0.0;
  // Bodies with a fixed degree of freedom, refreshed at each check (and when bodies are added).
  std::vector<std::uint32_t> prescribed_;
  std::vector<std::uint32_t> prescribed_clumps_;
  std::size_t known_bodies_ = 0;
  bool have_baseline_ = false;
  double energy_then_ = 0.0, work_then_ = 0.0;
  double stored_then_ = 0.0;  // kinetic + strain at the last check (J)
  int streak_ = 0;
  double streak_scale_ = 0.0;    // energy at the streak's start plus the wall work during it
  double streak_created_ = 0.0;  // energy created over the streak
  long streak_start_step_ = 0;
  // Per servo wall (planes, then the cylinder): the step it was last within its tolerance,
  // and whether it was enabled at the last step (a servo switched on starts counting afresh).
  std::vector<long> servo_ok_step_;
  std::vector<std::uint8_t> servo_was_on_;
};

}  // namespace demcal::dem
