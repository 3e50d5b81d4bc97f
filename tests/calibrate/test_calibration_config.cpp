// Calibration configs: the shipped ones parse against their scene; errors name field and value.
#include <gtest/gtest.h>

#include <algorithm>

#include "demcal/cal/calibration_config.hpp"
#include "demcal/io/diagnostics.hpp"

using namespace demcal;
using namespace demcal::cal;

namespace {
const std::string kRoot = std::string(DEMCAL_SOURCE_DIR) + "/configs";
}

TEST(CalibrationConfig, ShippedConfigsParse) {
  const auto b = load_calibration_config(kRoot + "/calibrations/weng2013_groupB.yaml", kRoot);
  EXPECT_EQ(b.target, "weng2013_groupB");
  EXPECT_EQ(b.fidelity, "calib");  // the main job's level since session 21
  EXPECT_EQ(b.space.size(), 2u);  // mu and bond E* (the config says why E*, n are not free)
  EXPECT_EQ(b.space[1].dim, io::Dim::Pressure);
  EXPECT_DOUBLE_EQ(b.space[1].start, 0.35e6);  // Table 1 bond E*, group B
  EXPECT_EQ(b.space[1].scale, Scale::log);
  EXPECT_EQ(b.fixed.at("specimen.generation_friction"), "0.01");
  const auto ci = load_calibration_config(kRoot + "/calibrations/ci.yaml", kRoot);
  EXPECT_EQ(ci.weights.G, 0);
  EXPECT_EQ(ci.fidelity, "ci");
}

TEST(CalibrationConfig, ErrorsNameFieldValueAndAllowedValues) {
  const YAML::Node doc = YAML::Load(R"(
name: bad
scene: scenes/weng2013_groupB.yaml
target: weng2013_groupB
fidelity: ultra
seeds: [1]
parameters:
  - {path: materials.ball_ball.frction, lower: 0.1, upper: 1.0, start: 0.5}
  - {path: materials.ball_ball.effective_modulus, lower: 50 MPa, upper: 10 MPa, start: 20 MPa}
optimizer: {method: simplex}
)");
  try {
    parse_calibration_config(doc, "bad.yaml", kRoot);
    FAIL();
  } catch (const io::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("fidelity"), std::string::npos) << what;
    EXPECT_NE(what.find("ultra"), std::string::npos) << what;
    EXPECT_NE(what.find("standard"), std::string::npos) << what;
    EXPECT_NE(what.find("parameters[0].path"), std::string::npos) << what;
    EXPECT_NE(what.find("parameters[1].upper"), std::string::npos) << what;
    EXPECT_NE(what.find("simplex"), std::string::npos) << what;
    EXPECT_NE(what.find("bobyqa"), std::string::npos) << what;
  }
}

namespace {
// The problems of a config as "path: message" lines (empty if it parses).
std::vector<std::string> problems_of(const std::string& yaml) {
  try {
    parse_calibration_config(YAML::Load(yaml), "c.yaml", kRoot);
  } catch (const io::ConfigError& e) {
    std::vector<std::string> out;
    for (const auto& p : e.problems()) out.push_back(p.path + ": " + p.message);
    return out;
  }
  return {};
}
std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}
bool has(const std::vector<std::string>& v, const std::string& line) {
  return std::find(v.begin(), v.end(), line) != v.end();
}
}  // namespace

// The start strictly inside the bounds; seeds whole numbers; some weight positive. The
// messages carry the values (reference: the rules in calibration_config.cpp).
TEST(CalibrationConfig, BoundsSeedsAndWeightsWithValues) {
  const auto p = problems_of(R"(
name: bad
scene: scenes/weng2013_groupB.yaml
target: weng2013_groupB
seeds: [1, 2.5]
parameters:
  - {path: materials.ball_ball.friction, lower: 0.2, upper: 0.8, start: 0.8}
  - {path: materials.ball_ball.bond.effective_modulus, lower: 0 MPa, upper: 5 MPa, start: 1 MPa,
     scale: log}
weights: {q_f: 0, eps_1_f: 0, eps_v_end: 0, G: 0, curve: 0}
)");
  const std::string all = joined(p);
  EXPECT_TRUE(has(p,
                  "parameters[0].start: must lie strictly between lower and upper (0.2, 0.8), got "
                  "0.8"))
      << all;
  EXPECT_TRUE(has(p, "parameters[1].scale: log scale needs lower > 0, got lower 0 Pa")) << all;
  EXPECT_TRUE(has(p, "seeds[1]: expected a whole number, got 2.5")) << all;
  EXPECT_TRUE(has(p, "weights: at least one weight must be > 0 (all are 0: nothing to fit)"))
      << all;
}

// A bound the scene itself refuses is reported at the bound, with the scene's own rule
// (materials.ball_ball.friction >= 0, specimen.porosity in [0.05, 0.6]), before any DEM run.
TEST(CalibrationConfig, BoundsAreCheckedAgainstTheScene) {
  const auto p = problems_of(R"(
name: bad
scene: scenes/weng2013_groupB.yaml
target: weng2013_groupB
seeds: [1]
parameters:
  - {path: materials.ball_ball.friction, lower: -0.1, upper: 0.8, start: 0.5}
  - {path: specimen.porosity, lower: 0.1, upper: 0.7, start: 0.2}
)");
  const std::string all = joined(p);
  ASSERT_EQ(p.size(), 2u) << all;
  EXPECT_NE(all.find("parameters[0].lower: the scene refuses this value: "
                     "materials.ball_ball.friction: must be >= 0, got -0.1"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("parameters[1].upper: the scene refuses this value: specimen.porosity: "
                     "must be in [0.05, 0.6], got 0.7"),
            std::string::npos)
      << all;
}

// A fixed value that breaks the scene is reported against the scene, naming the scene path.
TEST(CalibrationConfig, FixedValuesAreCheckedAgainstTheScene) {
  const auto p = problems_of(R"(
name: bad
scene: scenes/weng2013_groupB.yaml
target: weng2013_groupB
seeds: [1]
parameters:
  - {path: materials.ball_ball.friction, lower: 0.1, upper: 0.8, start: 0.5}
fixed: {specimen.generation_friction: "-1"}
)");
  ASSERT_EQ(p.size(), 1u) << joined(p);
  EXPECT_NE(p[0].find("scene: with the fixed values and the starts"), std::string::npos) << p[0];
  EXPECT_NE(p[0].find("specimen.generation_friction: must be in [0, 2], got -1"),
            std::string::npos)
      << p[0];
}

TEST(CalibrationConfig, MissingSceneAndMissingFile) {
  const auto p = problems_of(R"(
name: bad
scene: scenes/nope.yaml
target: weng2013_groupB
seeds: [1]
parameters:
  - {path: materials.ball_ball.friction, lower: 0.1, upper: 0.8, start: 0.5}
)");
  ASSERT_EQ(p.size(), 1u) << joined(p);
  EXPECT_NE(p[0].find("scene: file " + kRoot + "/scenes/nope.yaml does not exist"),
            std::string::npos)
      << p[0];
  try {
    load_calibration_config(kRoot + "/calibrations/nope.yaml", kRoot);
    FAIL();
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open config file"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("nope.yaml"), std::string::npos);
  }
}
