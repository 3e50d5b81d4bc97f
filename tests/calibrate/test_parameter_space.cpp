// ParameterSpace: unit-cube round trips, log scaling, clipping, validation, scene text.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "demcal/cal/parameter_space.hpp"

using namespace demcal;
using namespace demcal::cal;

namespace {
ParameterSpace space() {
  return ParameterSpace({{"a.mu", "", io::Dim::Dimensionless, 0.1, 0.9, 0.5, Scale::linear},
                         {"a.E", "E", io::Dim::Pressure, 1e6, 1e9, 1e7, Scale::log}});
}
}  // namespace

TEST(ParameterSpace, RoundTripsThroughTheUnitCube) {
  const auto s = space();
  const Point x{0.3, 3.3e7};
  const auto u = s.to_unit(x);
  EXPECT_NEAR(u[0], 0.25, 1e-15);
  EXPECT_NEAR(u[1], std::log(33.0) / std::log(1000.0), 1e-12);
  const Point back = s.from_unit(u);
  EXPECT_NEAR(back[0], 0.3, 1e-15);
  EXPECT_NEAR(back[1] / 3.3e7, 1.0, 1e-12);
  EXPECT_EQ(s[0].name, "mu");  // defaults to the last path segment
}

// A point that came out of from_unit goes back, through to_unit_exact, to unit coordinates
// that give its own bits again; to_unit alone misses that on some points (counted, so that the
// test shows what it checks). Reference: bitwise equality of the round trip. Over the
// spaces of the main job (mu 0.1-1 linear, bond E* 0.05-5 MPa log) and this file's.
TEST(ParameterSpace, ExactRoundTripFromTheUnitCube) {
  const ParameterSpace main_job({{"m.mu", "mu", io::Dim::Dimensionless, 0.1, 1.0, 0.5, Scale::linear},
                                 {"m.Eb", "Eb", io::Dim::Pressure, 0.05e6, 5e6, 0.35e6, Scale::log}});
  std::mt19937_64 rng(20261224);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (const ParameterSpace& s : {space(), main_job}) {
    int plain_misses = 0, exact_misses = 0;
    for (int k = 0; k < 20000; ++k) {
      // Points all over the cube, and within a few ulps of its faces.
      std::vector<double> u{uniform(rng), uniform(rng)};
      if (k % 10 == 0) u[1] = 1e-12 * uniform(rng);
      if (k % 10 == 1) u[1] = 1 - 1e-12 * uniform(rng);
      const Point x = s.from_unit(u);
      plain_misses += s.from_unit(s.to_unit(x)) != x;
      exact_misses += s.from_unit(s.to_unit_exact(x)) != x;
    }
    EXPECT_GT(plain_misses, 0) << "to_unit alone round-trips every point: nothing to show";
    EXPECT_EQ(exact_misses, 0) << "to_unit_exact missed " << exact_misses << " of 20000 ("
                               << plain_misses << " for to_unit)";
    std::printf("round trips that change bits: to_unit %d, to_unit_exact %d of 20000\n",
                plain_misses, exact_misses);
  }
  // A point no unit coordinate maps to keeps to_unit's value, bit for bit. On the log scale
  // one step of u moves x by about 7 of its doubles, so most doubles are such points.
  const ParameterSpace s = space();
  Point x{0.3, 3.3e7};
  while (s.from_unit(s.to_unit_exact(x))[1] == x[1]) x[1] = std::nextafter(x[1], 1e9);
  EXPECT_EQ(s.to_unit_exact(x)[1], s.to_unit(x)[1]);
}

TEST(ParameterSpace, ClipsEveryPointToItsBounds) {
  const auto s = space();
  const Point c = s.clip({-5.0, 1e12});
  EXPECT_EQ(c[0], 0.1);
  EXPECT_EQ(c[1], 1e9);
  const Point f = s.from_unit({1.5, -0.2});
  EXPECT_EQ(f[0], 0.9);
  EXPECT_EQ(f[1], 1e6);
  const Point nan = s.clip({NAN, 2e6});
  EXPECT_EQ(nan[0], 0.5);  // a non-finite value falls back to the start
}

TEST(ParameterSpace, RejectsBadBounds) {
  EXPECT_THROW(ParameterSpace({{"p", "", io::Dim::Dimensionless, 1, 1, 1, Scale::linear}}),
               std::invalid_argument);
  EXPECT_THROW(ParameterSpace({{"p", "", io::Dim::Dimensionless, 0, 1, 2, Scale::linear}}),
               std::invalid_argument);
  EXPECT_THROW(ParameterSpace({{"p", "", io::Dim::Dimensionless, 0, 1, 0.5, Scale::log}}),
               std::invalid_argument);
  EXPECT_THROW(ParameterSpace({{"p", "", io::Dim::Dimensionless, 0, 1, 0.5, Scale::linear},
                               {"p", "", io::Dim::Dimensionless, 0, 1, 0.5, Scale::linear}}),
               std::invalid_argument);
}

TEST(ParameterSpace, SceneTextCarriesTheExactDouble) {
  const auto s = space();
  const double v = 123456789.123456789;
  const std::string text = s.scene_text(1, v);
  std::string why;
  const auto parsed = io::parse_quantity(text, io::Dim::Pressure, &why);
  ASSERT_TRUE(parsed) << why;
  EXPECT_EQ(*parsed, v);
  EXPECT_EQ(s.scene_text(0, 0.25), "0.25");
}

TEST(ParameterSpace, InfersDimensionsFromUnits) {
  EXPECT_EQ(infer_dim("200 MPa"), io::Dim::Pressure);
  EXPECT_EQ(infer_dim("0.5"), io::Dim::Dimensionless);
  EXPECT_EQ(infer_dim("5 mm"), io::Dim::Length);
  EXPECT_FALSE(infer_dim("5 furlongs"));
}
