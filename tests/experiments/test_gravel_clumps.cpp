// The gravel shapes of the aspect-ratio study: the rod template (sphere count, L/S, union
// volume against the lens formula) and a ci specimen with clumps (same particles and solid
// volume as the ball specimen it replaces, every clump oriented differently).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "demcal/exp/gravel_clump.hpp"
#include "demcal/exp/scene.hpp"
#include "demcal/exp/specimen.hpp"
#include "demcal/exp/triaxial.hpp"

namespace demcal::exp {
namespace {

constexpr double kPi = std::numbers::pi;

double extent_along_x(const dem::ClumpShape& s) {
  double lo = 1e9, hi = -1e9;
  for (std::size_t k = 0; k < s.centre.size(); ++k) {
    lo = std::min(lo, s.centre[k].x - s.radius[k]);
    hi = std::max(hi, s.centre[k].x + s.radius[k]);
  }
  return hi - lo;
}

TEST(GravelTemplate, RodsHaveTheAspectRatioAndLensVolume) {
  // Reference: L / S from the member spheres; volume of two spheres of radius r at distance d
  // = 2 (4/3 pi r^3) - pi (4r + d)(2r - d)^2 / 12 (lens formula).
  EXPECT_EQ(gravel_template(1.0).shape.centre.size(), 1u);
  const GravelTemplate t12 = gravel_template(1.2), t20 = gravel_template(2.0);
  ASSERT_EQ(t12.shape.centre.size(), 2u);
  ASSERT_EQ(t20.shape.centre.size(), 3u);
  EXPECT_NEAR(extent_along_x(t12.shape) / (2 * t12.shape.radius[0]), 1.2, 1e-12);
  EXPECT_NEAR(extent_along_x(t20.shape) / (2 * t20.shape.radius[0]), 2.0, 1e-12);
  const double r = 0.5, d = 0.2;
  const double v =
      2 * 4.0 / 3.0 * kPi * r * r * r - kPi * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12;
  EXPECT_NEAR(t12.props.volume, v, 2e-5 * v);  // column integration, see test_clumps
  // Scaled to a ball's volume.
  const double vb = kPi / 6.0 * 0.012 * 0.012 * 0.012;
  EXPECT_NEAR(scaled_props(t20, vb).volume, vb, 1e-12 * vb);
  EXPECT_THROW(gravel_template(0.9), std::invalid_argument);
}

TEST(GravelClumps, CiSpecimenKeepsParticlesAndSolidVolume) {
  // Reference: the ball specimen of the same scene and seed. The clumps replace gravel balls
  // one for one at equal volume, so the particle count and the PFC porosity agree.
  Scene scene = load_scene(std::string(DEMCAL_SOURCE_DIR) + "/configs/scenes/weng2013_groupB.yaml");
  const auto balls = generate_specimen(scene);
  scene.specimen.gravel_aspect_ratio = 2.0;
  const auto rods = generate_specimen(scene);
  ASSERT_GT(rods->clumps.size(), 10u);
  std::size_t members = 0;
  for (const SpecimenClump& c : rods->clumps) members += c.members;
  EXPECT_EQ(rods->pos.size() - members + rods->clumps.size(), balls->pos.size());
  EXPECT_EQ(members, 3 * rods->clumps.size());
  // The radius expansion ends at scale s0 + (1 - s0) * 20 / 20, 1 to rounding.
  EXPECT_NEAR(rods->porosity, balls->porosity, 1e-9);
  // Random orientations: the long axes do not line up (mean |cos| to z about 1/2).
  double mean_cos = 0.0;
  for (const SpecimenClump& c : rods->clumps)
    mean_cos += std::abs(dem::rotate(c.orient, dem::Vec3{1, 0, 0}).z);
  mean_cos /= static_cast<double>(rods->clumps.size());
  EXPECT_NEAR(mean_cos, 0.5, 0.15);
  EXPECT_NE(specimen_key(scene), "");
}

}  // namespace
}  // namespace demcal::exp
