// The run-time guards: each is provoked by a small scene and must stop the run with a DemError
// of its kind whose message names what, where (body or wall, step, stage) and what to change.
// References: analytic set-ups whose outcome is known in advance (a ball driven through a soft
// wall deeper than its diameter, a bonded pair stepped above the leapfrog limit dt = 2 / omega,
// a servo wall whose speed cap cannot reach its target in the stated steps), and the same
// scenes on the stable side, where the guard must stay silent.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>
#include <cstring>
#include <numbers>
#include <string>

#include "demcal/dem/world.hpp"

namespace demcal::dem {
namespace {

// Runs n steps and returns the DemError the guards raise (fails the test when none is raised).
DemError run_until_error(World& w, long n) {
  try {
    w.step(n);
  } catch (const DemError& e) {
    return e;
  }
  ADD_FAILURE() << "no guard stopped the run in " << n << " steps";
  return DemError(DemError::Kind::Setup, "");
}

void expect_contains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "\"" << part << "\" not in: " << text;
}

PlaneWall floor_plane(double kn) {
  PlaneWall p;
  p.point = {0, 0, 0};
  p.normal = {0, 0, 1};
  p.law.direct_stiffness = true;
  p.law.kn_direct = kn;
  p.law.ks_direct = kn;
  return p;
}

// A 5 mm ball at 30 m/s into a wall of kn = 1e3 N/m: the spring stops it only at a depth
// v sqrt(m / kn) = 3.2 cm, so its centre passes more than its radius beyond the face.
TEST(Guards, EscapeNamesTheBodyWallStepAndStage) {
  World w;
  w.stage = "escape test";
  w.settings.fixed_dt = 1e-5;
  w.settings.max_overlap_fraction = 1e9;  // as in generation: only the escape guard can stop it
  w.planes.push_back(floor_plane(1e3));
  w.bodies.add_sphere({0, 0, 0.01}, 0.005, 2150.0);
  w.bodies.vel[0] = {0, 0, -30.0};
  const DemError e = run_until_error(w, 1000);
  EXPECT_EQ(e.kind(), DemError::Kind::Escape);
  const std::string m = e.what();
  expect_contains(m, "body 0 (radius 0.005 m");
  expect_contains(m, "escaped through plane 0");
  expect_contains(m, "at step 100 (stage escape test)");
  expect_contains(m, "more than its radius");
  expect_contains(m, "lower the wall speed");
}

// The same ball at 1 m/s stops at a depth of 1 mm, inside its radius: no guard fires.
TEST(Guards, EscapeStaysSilentForAShallowImpact) {
  World w;
  w.settings.fixed_dt = 1e-5;
  w.settings.max_overlap_fraction = 1e9;
  w.planes.push_back(floor_plane(1e3));
  w.bodies.add_sphere({0, 0, 0.01}, 0.005, 2150.0);
  w.bodies.vel[0] = {0, 0, -1.0};
  EXPECT_NO_THROW(w.step(2000));
}

// Two bonded 5 mm balls, no linear stiffness: the bond's axial spring k = Eb* pi r / 2 and
// the reduced mass m / 2 oscillate at omega = sqrt(2 k / m). Leapfrog is stable for
// omega dt < 2; `factor` sets dt = factor * 2 / omega.
World bonded_pair(double factor) {
  World w;
  w.stage = "energy test";
  w.settings.local_damping = 0.0;
  w.settings.rotation = false;
  w.settings.max_overlap_fraction = 1e9;  // only the energy guard can stop it
  w.ball_law.effective_modulus = 0.0;
  ParallelBondLaw bond;
  bond.effective_modulus = 1e7;
  bond.tensile_strength = 1e30;
  bond.cohesion = 1e30;
  w.bond_law = bond;
  const double r = 0.005, rho = 2150.0;
  w.bodies.add_sphere({0, 0, 0}, r, rho);
  w.bodies.add_sphere({2 * r + 1e-4, 0, 0}, r, rho);
  const double m = rho * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double k = bond.effective_modulus * std::numbers::pi * r / 2.0;
  w.settings.fixed_dt = factor * 2.0 / std::sqrt(2.0 * k / m);
  w.install_bonds(2e-4);
  w.bodies.vel[1] = {0.01, 0, 0};
  return w;
}

// 1 % above the limit the mode grows by |lambda| = 1.33 a step. Checks every 10 steps (not the
// default 100) so that the guard, not an overflow of the positions, ends it: baseline at step
// 10, three creating checks, stop at step 40.
TEST(Guards, GrowingEnergyNamesTheStepStageAndWhatToChange) {
  World w = bonded_pair(1.01);
  w.settings.guards.check_every = 10;
  const DemError e = run_until_error(w, 5000);
  EXPECT_EQ(e.kind(), DemError::Kind::Unstable);
  const std::string m = e.what();
  expect_contains(m, "kinetic energy grows without bound at step 40 (stage energy test)");
  expect_contains(m, "created from nothing over 3 checks since step 10");
  expect_contains(m, "the most on body");
  expect_contains(m, "lower numerics.timestep_safety");
}

// At 0.8 of the limit the measured energy swings by 1 / (1 - 0.8^2) = 2.8 (the modified-energy
// error of leapfrog), with no growth: the guard must not take the swing for an instability.
TEST(Guards, EnergyGuardStaysSilentBelowTheLeapfrogLimit) {
  World w = bonded_pair(0.8);
  w.settings.guards.check_every = 7;  // a period that samples many phases of the swing
  EXPECT_NO_THROW(w.step(20000));
}

// A servo wall whose speed cap (1 um/s) cannot close a 5 cm gap to the ball, allowed
// max_steps_off steps off its target.
World stuck_servo(long max_steps_off) {
  World w;
  w.settings.fixed_dt = 1e-5;
  w.planes.push_back(floor_plane(1e5));
  w.planes[0].area = 1e-2;
  Servo& s = w.planes[0].servo;
  s.enabled = true;
  s.target_stress = 1e5;
  s.max_speed = 1e-6;
  s.max_steps_off = max_steps_off;
  w.bodies.add_sphere({0, 0, 0.055}, 0.005, 2150.0);
  return w;
}

// The servo above, 500 steps allowed.
TEST(Guards, ServoThatDoesNotConvergeNamesTheWallAndTarget) {
  World w = stuck_servo(500);
  w.stage = "servo test";
  const DemError e = run_until_error(w, 2000);
  EXPECT_EQ(e.kind(), DemError::Kind::Servo);
  const std::string m = e.what();
  expect_contains(m, "servo of plane 0 did not converge at step 501 (stage servo test)");
  expect_contains(m, "from the target 100000 Pa for 500 steps");
  expect_contains(m, "raise the servo gain or its speed cap (now 0.5 and 1e-06 m/s)");
}

// A setpoint shifted by the caller's integral action is not a wall off its stress: with
// guard_stress at the wall's goal the guard measures against that goal. Reference: the same
// stuck wall, whose stress stays 0 (no contact) while the goal is 1e5 Pa, stops the run; a
// wall at rest on its goal with a setpoint 30 % off does not.
TEST(Guards, ServoIsHeldToItsGoalNotToAShiftedSetpoint) {
  World stuck = stuck_servo(500);
  stuck.planes[0].servo.target_stress = 1.3e5;  // the setpoint, shifted
  stuck.planes[0].servo.guard_stress = 1e5;     // the goal
  const DemError e = run_until_error(stuck, 2000);
  EXPECT_EQ(e.kind(), DemError::Kind::Servo);
  expect_contains(e.what(), "from the target 100000 Pa (the servo's setpoint now 130000 Pa)");
  // No stress at all on this wall (the ball is out of reach): a goal of 0 is met, whatever the
  // setpoint says; without guard_stress the same wall stops, 100 % off its setpoint.
  World held = stuck_servo(500);
  held.planes[0].servo.target_stress = 1e5;
  held.planes[0].servo.guard_stress = 0.0;
  EXPECT_NO_THROW(held.step(2000));
  World unheld = stuck_servo(500);
  EXPECT_EQ(run_until_error(unheld, 2000).kind(), DemError::Kind::Servo);
}

// Each guard on two threads, against the same scene on one (the reference): a guard must stop
// the run at the same step, with the same message, and leave the same state. (Session 25
// tried running many steps in one parallel region with the guards inside it; with the
// guards one step too late there this test failed, through the servo scene's strain energy.)
TEST(Guards, StopTheRunAtTheSameStepOnTwoThreads) {
  struct Scene {
    const char* name;
    World (*make)();
    long steps;
  };
  const std::vector<Scene> scenes{
      {"servo",
       [] {
         World w = stuck_servo(450);  // stops at step 451, between two check steps
         // A contact whose shear grows at every contact pass: one ball held, one driven
         // past it (the strain energy compared below reads that shear).
         w.ball_law.effective_modulus = 1e8;
         w.ball_law.friction = 0.5;
         w.bodies.add_sphere({0.05, 0, 0.05}, 0.005, 2150.0);
         w.bodies.add_sphere({0.05, 0, 0.0599}, 0.005, 2150.0);
         w.bodies.flags[1] |= kFixTranslation;
         w.bodies.flags[2] |= kFixTranslation;
         w.bodies.vel[2] = {1e-3, 0, 0};
         return w;
       },
       2000},
      {"energy",
       [] {
         World w = bonded_pair(1.01);
         w.settings.guards.check_every = 10;
         return w;
       },
       5000},
      {"wall overlap",
       [] {
         World w;
         w.settings.fixed_dt = 1e-5;
         w.planes.push_back(floor_plane(1e3));
         w.bodies.add_sphere({0, 0, 0.01}, 0.005, 2150.0);
         w.bodies.add_sphere({0.02, 0, 0.03}, 0.005, 2150.0);
         w.bodies.vel[0] = {0, 0, -30.0};
         return w;
       },
       1000},
  };
  for (const Scene& sc : scenes) {
    SCOPED_TRACE(sc.name);
    World a = sc.make();
    a.settings.threads = 1;
    const DemError ea = run_until_error(a, sc.steps);
    World b = sc.make();
    b.settings.threads = 2;
    const DemError eb = run_until_error(b, sc.steps);
    EXPECT_EQ(ea.kind(), eb.kind());
    EXPECT_EQ(std::string(ea.what()), std::string(eb.what()));
    EXPECT_EQ(a.step_count(), b.step_count());
    if (std::string(sc.name) == "servo") {
      EXPECT_EQ(a.step_count(), 451);
    }
    const std::size_t n = a.bodies.size();
    ASSERT_EQ(n, b.bodies.size());
    EXPECT_EQ(std::memcmp(a.bodies.pos.data(), b.bodies.pos.data(), sizeof(Vec3) * n), 0);
    EXPECT_EQ(std::memcmp(a.bodies.vel.data(), b.bodies.vel.data(), sizeof(Vec3) * n), 0);
    // The strain energy is read from the contacts' forces: a pass of the step after the one
    // that stopped would have changed them.
    EXPECT_EQ(a.energies().strain, b.energies().strain);
  }
}

// The same wall with a cap of 1 m/s reaches the ball and the target well within the limit.
TEST(Guards, ServoGuardStaysSilentWhenTheTargetIsReached) {
  World w;
  w.settings.fixed_dt = 1e-5;
  w.settings.local_damping = 0.7;
  w.planes.push_back(floor_plane(1e5));
  w.planes[0].area = 1e-2;
  PlaneWall top = floor_plane(1e5);
  top.point = {0, 0, 0.1};
  top.normal = {0, 0, -1};
  w.planes.push_back(top);
  Servo& s = w.planes[0].servo;
  s.enabled = true;
  s.target_stress = 1e3;  // 10 N on the ball, which rests against the fixed top plane
  s.max_speed = 1.0;
  s.max_steps_off = 20000;
  w.bodies.add_sphere({0, 0, 0.095}, 0.005, 2150.0);
  EXPECT_NO_THROW(w.step(40000));
  EXPECT_NEAR(w.planes[0].stress / 1e3, 1.0, 0.05);
}

// The per-step guards of world.cpp: a ball pressed into a wall beyond half its radius, and a
// non-finite velocity.
TEST(Guards, ExcessiveWallOverlapNamesTheBodyStepAndStage) {
  World w;
  w.stage = "overlap test";
  w.settings.fixed_dt = 1e-5;
  w.planes.push_back(floor_plane(1e3));
  w.bodies.add_sphere({0, 0, 0.01}, 0.005, 2150.0);
  w.bodies.vel[0] = {0, 0, -30.0};
  const DemError e = run_until_error(w, 1000);
  EXPECT_EQ(e.kind(), DemError::Kind::Overlap);
  const std::string m = e.what();
  expect_contains(m, "excessive wall overlap at step");
  expect_contains(m, "(stage overlap test) for body 0 (radius 0.005 m");
  expect_contains(m, "more than 0.5 of its radius");
  expect_contains(m, "lower the wall speed");
}

TEST(Guards, NonFiniteVelocityNamesTheBody) {
  World w;
  w.stage = "nan test";
  w.settings.fixed_dt = 1e-5;
  w.planes.push_back(floor_plane(1e3));
  w.bodies.add_sphere({0, 0, 0.05}, 0.005, 2150.0);
  w.bodies.add_sphere({0, 0, 0.02}, 0.005, 2150.0);
  w.bodies.vel[1] = {std::nan(""), 0, 0};
  const DemError e = run_until_error(w, 10);
  EXPECT_EQ(e.kind(), DemError::Kind::NonFinite);
  const std::string m = e.what();
  expect_contains(m, "non-finite position or velocity at step 0 (stage nan test) for body 1");
  expect_contains(m, "lower the timestep safety factor");
}

}  // namespace
}  // namespace demcal::dem
