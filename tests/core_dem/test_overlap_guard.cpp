// The ball-ball overlap guard (World::step throws DemError Kind::Overlap). Reference: the
// limit's definition in world.hpp, overlap_limit(f, ri, rj) = f * min((ri + rj) / 2, 2 rmin),
// evaluated by hand below; each case places a pair at a known overlap and takes one step.
#include <gtest/gtest.h>

#include <string>

#include "demcal/dem/world.hpp"

namespace demcal::dem {
namespace {

// One step of a resting pair at the given overlap; returns the guard's message ("" if none).
std::string step_pair(double ri, double rj, double overlap) {
  World w;
  w.settings.local_damping = 0.0;
  w.ball_law.effective_modulus = 1e8;
  w.stage = "guard-test";
  w.bodies.add_sphere({0, 0, 0}, ri, 2500.0);
  w.bodies.add_sphere({ri + rj - overlap, 0, 0}, rj, 2500.0);
  try {
    w.step();
  } catch (const DemError& e) {
    EXPECT_EQ(e.kind(), DemError::Kind::Overlap);
    return e.what();
  }
  return "";
}

TEST(OverlapGuard, LimitFollowsMeanRadiusCappedAtTwiceTheSmaller) {
  EXPECT_DOUBLE_EQ(overlap_limit(0.5, 0.01, 0.01), 0.005);         // equal: f * r
  EXPECT_DOUBLE_EQ(overlap_limit(0.5, 0.01, 0.02), 0.5 * 0.015);   // mean 15 mm < 2 rmin
  EXPECT_DOUBLE_EQ(overlap_limit(0.5, 0.004, 0.0165), 0.5 * 0.008);  // capped: 2 rmin = 8 mm
  EXPECT_DOUBLE_EQ(overlap_limit(0.5, 0.0165, 0.004), 0.5 * 0.008);  // symmetric
}

TEST(OverlapGuard, EqualPairStopsJustPastHalfTheRadius) {
  EXPECT_EQ(step_pair(0.01, 0.01, 0.45 * 0.01), "");
  const std::string m = step_pair(0.01, 0.01, 0.55 * 0.01);
  EXPECT_NE(m.find("excessive overlap"), std::string::npos) << m;
  EXPECT_NE(m.find("stage guard-test"), std::string::npos) << m;
  EXPECT_NE(m.find("bodies 0 (radius 0.01 m) and 1"), std::string::npos) << m;
  EXPECT_NE(m.find("lower the timestep safety factor"), std::string::npos) << m;
}

TEST(OverlapGuard, GravelMatrixPairAllowsTheSoftContactsDeeperOverlap) {
  // 8 mm matrix ball against a 33 mm gravel ball (the standard level's extreme pair): the
  // limit is 0.5 * 2 * 4 mm = 4 mm, i.e. one smaller radius.
  EXPECT_EQ(step_pair(0.004, 0.0165, 0.6 * 0.004), "");
  EXPECT_EQ(step_pair(0.0165, 0.004, 0.95 * 0.004), "");
  const std::string m = step_pair(0.004, 0.0165, 1.05 * 0.004);
  EXPECT_NE(m.find("more than the limit 0.004 m"), std::string::npos) << m;
}

}  // namespace
}  // namespace demcal::dem
