// Calibration configs: the shipped ones parse against their scene; errors name field and value.
#include <gtest/gtest.h>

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
