// Quasi-static density scaling by a factor (WorldSettings::density_scaling_factor).
// Reference: the critical-step rule itself, worked by hand for two free balls of a constant
// spring kn (each body's step is sqrt(m / kn), rotation off): the step becomes
// safety * f * sqrt(m_small / kn), and a ball gets the inertial mass kn (f sqrt(m_small /
// kn))^2 = f^2 m_small exactly when its real mass is below that.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "demcal/dem/clumps.hpp"
#include "demcal/dem/world.hpp"

namespace demcal::dem {
namespace {

constexpr double kRho = 2650.0, kKn = 1e5;

World two_balls(double factor) {
  World w;
  w.settings.rotation = false;
  w.settings.dt_safety = 0.8;
  w.settings.density_scaling_factor = factor;
  w.ball_law.direct_stiffness = true;
  w.ball_law.kn_direct = kKn;
  w.ball_law.ks_direct = kKn;
  w.bodies.add_sphere({0, 0, 0}, 2e-3, kRho);    // small
  w.bodies.add_sphere({0.1, 0, 0}, 5e-3, kRho);  // 15.6 times heavier, far away
  return w;
}

double sphere_mass(double r) { return kRho * 4.0 / 3.0 * std::numbers::pi * r * r * r; }

TEST(DensityScaling, FactorOneLeavesStepAndMassesAlone) {
  World w = two_balls(1.0);
  w.step(1);
  EXPECT_DOUBLE_EQ(w.dt(), 0.8 * std::sqrt(sphere_mass(2e-3) / kKn));
  EXPECT_DOUBLE_EQ(w.bodies.inv_mass[0], 1.0 / sphere_mass(2e-3));
  EXPECT_DOUBLE_EQ(w.bodies.inv_mass[1], 1.0 / sphere_mass(5e-3));
}

TEST(DensityScaling, StepGrowsByTheFactorAndOnlyLighterBallsAreScaled) {
  const double ms = sphere_mass(2e-3), mb = sphere_mass(5e-3);
  {
    World w = two_balls(2.0);  // 4 ms < mb: the big ball keeps its mass
    w.step(1);
    EXPECT_NEAR(w.dt(), 0.8 * 2.0 * std::sqrt(ms / kKn), 1e-15);
    EXPECT_NEAR(w.bodies.inv_mass[0] * 4.0 * ms, 1.0, 1e-12);
    EXPECT_DOUBLE_EQ(w.bodies.inv_mass[1], 1.0 / mb);
    EXPECT_DOUBLE_EQ(w.bodies.mass[0], ms);  // the real mass is kept (gravity, reports)
  }
  {
    World w = two_balls(5.0);  // 25 ms > mb: both are scaled to the same inertial mass
    w.step(1);
    EXPECT_NEAR(w.dt(), 0.8 * 5.0 * std::sqrt(ms / kKn), 1e-15);
    EXPECT_NEAR(w.bodies.inv_mass[0] * 25.0 * ms, 1.0, 1e-12);
    EXPECT_NEAR(w.bodies.inv_mass[1] * 25.0 * ms, 1.0, 1e-12);
  }
}

TEST(DensityScaling, ClumpScenesAreRefusedWithAClearMessage) {
  World w = two_balls(2.0);
  ClumpShape shape;
  shape.centre = {{0, 0, 0}, {2e-3, 0, 0}};
  shape.radius = {2e-3, 2e-3};
  w.add_clump(shape, union_properties(shape), kRho, {0, 0.1, 0}, Quat{});
  try {
    w.step(1);
    FAIL() << "no error";
  } catch (const DemError& e) {
    EXPECT_NE(std::string(e.what()).find("density_scaling_factor"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace demcal::dem
