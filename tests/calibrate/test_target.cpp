// Targets: the shipped Weng (2013) targets parse, validation reports every problem by path,
// an unknown target lists the known ones, curves are windowed.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "demcal/cal/target.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/diagnostics.hpp"

using namespace demcal;
using namespace demcal::cal;

namespace {
const std::string kRoot = std::string(DEMCAL_SOURCE_DIR) + "/configs";
}

TEST(Target, ShippedTargetsParse) {
  for (const char* name : {"weng2013_groupA", "weng2013_groupB"}) {
    const Target t = load_target_file(resolve_target(name, kRoot));
    EXPECT_EQ(t.name, name);
    ASSERT_EQ(t.tests.size(), 5u);
    EXPECT_DOUBLE_EQ(t.tests[2].sigma_3, 0.8e6);
    ASSERT_TRUE(t.phi && t.c);
    EXPECT_EQ(t.phi->kind, ValueKind::measured);
    for (const auto& test : t.tests) {
      ASSERT_TRUE(test.q_f && test.G);
      EXPECT_EQ(test.q_f->kind, ValueKind::reconstructed);
      // q_f follows from the envelope: sigma_1f = K_p s3 + 2 c sqrt(K_p).
      const double s = std::sin(t.phi->value), kp = (1 + s) / (1 - s);
      EXPECT_NEAR(test.q_f->value, (kp - 1) * test.sigma_3 + 2 * t.c->value * std::sqrt(kp), 1e3);
      EXPECT_GT(test.G->uncertainty, 0);
    }
    EXPECT_TRUE(t.tests[2].eps_1_f && t.tests[2].eps_v_end);
  }
  const Target b = load_target_file(resolve_target("weng2013_groupB", kRoot));
  EXPECT_NEAR(b.phi->value * 180 / M_PI, 39.1, 1e-9);
  EXPECT_NEAR(b.c->value, 0.114e6, 1e-6);
}

TEST(Target, UnknownNameListsKnownTargets) {
  try {
    resolve_target("weng2013_groupC", kRoot);
    FAIL();
  } catch (const io::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("weng2013_groupC"), std::string::npos);
    EXPECT_NE(what.find("weng2013_groupA, weng2013_groupB"), std::string::npos) << what;
  }
}

TEST(Target, ValidationCollectsEveryProblem) {
  const YAML::Node doc = YAML::Load(R"(
name: bad
source: test
tests:
  - sigma_3: 0.8
    q_f: {value: 3 MPa, uncertainty: -1 MPa, kind: guessed, source: x}
  - sigma_3: 0.4 MPa
    colour: blue
)");
  try {
    parse_target(doc, "bad.yaml", ".");
    FAIL();
  } catch (const io::ConfigError& e) {
    std::string paths;
    for (const auto& p : e.problems()) paths += p.path + "|";
    EXPECT_NE(paths.find("tests[0].sigma_3"), std::string::npos) << paths;
    EXPECT_NE(paths.find("tests[0].q_f.uncertainty"), std::string::npos) << paths;
    EXPECT_NE(paths.find("tests[0].q_f.kind"), std::string::npos) << paths;
    EXPECT_NE(paths.find("tests[1]"), std::string::npos) << paths;  // unknown key, no values
    EXPECT_GE(e.problems().size(), 4u);
  }
}

TEST(Target, CurvesAreReadInsideTheirStrainWindow) {
  const auto dir = std::filesystem::temp_directory_path() / "demcal_target_curve";
  std::filesystem::create_directories(dir);
  io::write_text_atomic(
      (dir / "c.csv").string(),
      "eps_1,q_Pa,eps_v\n0,0,0\n0.01,1e6,0.001\n0.02,2e6,0.0\n0.05,2.5e6,-0.01\n");
  const YAML::Node doc = YAML::Load(R"(
name: curve
source: test
tests:
  - sigma_3: 0.8 MPa
    curve: {file: c.csv, strain_min: 0.005, strain_max: 0.03, q_uncertainty: 0.1 MPa}
)");
  const Target t = parse_target(doc, "curve.yaml", dir.string());
  ASSERT_TRUE(t.tests[0].curve);
  EXPECT_EQ(t.tests[0].curve->eps_1.size(), 2u);
  EXPECT_TRUE(t.tests[0].curve->has_eps_v);
  EXPECT_TRUE(t.tests[0].needs_full_test());
}
