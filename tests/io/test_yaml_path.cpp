// set_scalar_by_path/get_scalar_by_path on a small document: existing paths change in place
// (and only in the clone), missing paths and non-scalars throw naming the path.
#include <gtest/gtest.h>

#include "demcal/io/config_node.hpp"

namespace demcal::io {
namespace {

const char* kDoc = R"(
materials:
  ball_ball:
    friction: 0.3
    effective_modulus: 400 MPa
stages:
  - rate: 1e-3 /s
  - rate: 2e-3 /s
)";

TEST(YamlPath, SetsExistingScalarsInAClone) {
  YAML::Node doc = YAML::Load(kDoc);
  YAML::Node copy = YAML::Clone(doc);
  set_scalar_by_path(copy, "materials.ball_ball.friction", "0.42");
  set_scalar_by_path(copy, "stages[1].rate", "5e-3 /s");
  EXPECT_EQ(get_scalar_by_path(copy, "materials.ball_ball.friction"), "0.42");
  EXPECT_EQ(get_scalar_by_path(copy, "stages[1].rate"), "5e-3 /s");
  EXPECT_EQ(get_scalar_by_path(doc, "materials.ball_ball.friction"), "0.3");  // original intact
  EXPECT_EQ(get_scalar_by_path(doc, "stages[1].rate"), "2e-3 /s");

  // The override is seen by the validating reader.
  Diagnostics diag;
  ConfigNode root(copy, diag, "override");
  EXPECT_DOUBLE_EQ(root.child("materials").child("ball_ball").number("friction"), 0.42);
  EXPECT_TRUE(diag.ok());
  EXPECT_TRUE(has_path(copy, "stages[0].rate"));
  EXPECT_FALSE(has_path(copy, "stages[2].rate"));
}

TEST(YamlPath, MissingPathsThrow) {
  YAML::Node doc = YAML::Load(kDoc);
  try {
    set_scalar_by_path(doc, "materials.ball_ball.frictionx", "0.4");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot override \"materials.ball_ball.frictionx\": no key \"frictionx\" in "
              "\"materials.ball_ball\" (keys there: friction, effective_modulus)");
  }
  EXPECT_THROW(set_scalar_by_path(doc, "materials.ball_wall.friction", "0.4"), ConfigError);
  EXPECT_THROW(set_scalar_by_path(doc, "stages[5].rate", "1 /s"), ConfigError);
  EXPECT_THROW(set_scalar_by_path(doc, "materials.ball_ball", "1"), ConfigError);  // a map
  EXPECT_THROW(set_scalar_by_path(doc, "materials..friction", "1"), ConfigError);
  EXPECT_THROW(get_scalar_by_path(doc, "nothing"), ConfigError);
  const YAML::Node& cdoc = doc;
  EXPECT_FALSE(cdoc["materials"]["ball_ball"]["frictionx"].IsDefined());  // nothing was added
  EXPECT_EQ(split_yaml_path("a.b[2].c"), (std::vector<std::string>{"a", "b", "[2]", "c"}));
}

// set_or_add_scalar_by_path: an existing scalar changes in place, a missing key is added with
// the maps on its way, a list item is never added.
TEST(YamlPath, SetOrAddAddsMissingKeysButNotListItems) {
  YAML::Node doc = YAML::Load(kDoc);
  set_or_add_scalar_by_path(doc, "materials.ball_ball.friction", "0.42");
  set_or_add_scalar_by_path(doc, "materials.ball_ball.kappa", "1.5");
  set_or_add_scalar_by_path(doc, "numerics.threads", "2");
  EXPECT_EQ(get_scalar_by_path(doc, "materials.ball_ball.friction"), "0.42");
  EXPECT_EQ(get_scalar_by_path(doc, "materials.ball_ball.kappa"), "1.5");
  EXPECT_EQ(get_scalar_by_path(doc, "numerics.threads"), "2");
  EXPECT_THROW(set_or_add_scalar_by_path(doc, "stages[5].rate", "1 /s"), ConfigError);
  EXPECT_FALSE(has_path(doc, "stages[5]"));
}

}  // namespace
}  // namespace demcal::io
