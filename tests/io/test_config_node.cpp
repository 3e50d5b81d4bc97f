// ConfigNode validation against hand-written YAML whose problems (paths and messages) are known:
// all problems are reported at once, with exact dotted paths, and valid values come out in SI.
#include <gtest/gtest.h>

#include <fstream>

#include "demcal/io/config_node.hpp"
#include "temp_dir.hpp"

namespace demcal::io {
namespace {

const char* kScene = R"(
seed: 7
materials:
  ball_ball:
    effective_modulus: 400      # missing unit
    friction: -0.3              # out of range
    density: 2650 kg/m3
    colour: red                 # unknown key
stages:
  - name: consolidate
    rate: 1e-3 /s
  - name: shear
    rate: 2 mm                  # wrong dimension
confining_pressures: [100 kPa, 0.2MPa, -3 MPa]
solver: verlet
)";

std::vector<std::string> lines(const Diagnostics& d) {
  std::vector<std::string> out;
  for (const Problem& p : d.problems()) out.push_back(p.path + ": " + p.message);
  return out;
}

// The full validation of kScene: every problem at once, in reading order, with exact text.
TEST(ConfigNode, ReportsAllProblemsWithPaths) {
  Diagnostics diag;
  ConfigNode root = load_config_string(kScene, "scene.yaml", diag);
  EXPECT_EQ(root.integer("seed", Range::non_negative()), 7);
  ConfigNode bb = root.child("materials").child("ball_ball");
  bb.quantity("effective_modulus", Dim::Pressure, Range::positive());
  bb.number("friction", Range::closed(0.0, 1.0));
  EXPECT_DOUBLE_EQ(bb.quantity("density", Dim::Density, Range::positive()), 2650.0);
  bb.quantity("radius", Dim::Length);  // missing key
  std::vector<double> rates;
  for (const ConfigNode& stage : root.list("stages")) {
    stage.string("name");
    rates.push_back(stage.quantity("rate", Dim::Rate));
  }
  EXPECT_DOUBLE_EQ(rates.at(0), 1e-3);
  auto p = root.quantity_list("confining_pressures", Dim::Pressure, Range::positive());
  EXPECT_EQ(p, (std::vector<double>{1e5, 2e5}));
  root.choice("solver", {"leapfrog", "velocity_verlet"});
  root.finish();

  const std::vector<std::string> expected = {
      "materials.ball_ball.effective_modulus: expected a pressure like \"400 MPa\", got \"400\"",
      "materials.ball_ball.friction: must be in [0, 1], got -0.3",
      "materials.ball_ball.radius: missing required key",
      "stages[1].rate: expected a rate like \"1e-3 /s\", got \"2 mm\" (a length)",
      "confining_pressures[2]: must be > 0 Pa, got -3 MPa",
      "solver: must be one of \"leapfrog\", \"velocity_verlet\", got \"verlet\"",
      "materials.ball_ball.colour: unknown key (allowed: effective_modulus, friction, density, "
      "radius)",
  };
  EXPECT_EQ(lines(diag), expected);

  try {
    throw_if_errors(diag, "scene.yaml");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("7 problems in scene.yaml:\n  materials.ball_ball.effective_modulus: ", 0),
              0u)
        << what;
    EXPECT_EQ(e.problems().size(), 7u);
  }
}

// Optional readers return defaults when absent or null and still validate when present; keys
// asked for but absent are listed as allowed.
TEST(ConfigNode, OptionalValuesAndAllowedList) {
  Diagnostics diag;
  ConfigNode root = load_config_string(R"(
damping: ~
verbose: yes
steps: 12
label: "run A"
extra: 1
)",
                                       "t.yaml", diag);
  EXPECT_DOUBLE_EQ(root.quantity_or("timestep", Dim::Time, 1e-6), 1e-6);
  EXPECT_DOUBLE_EQ(root.number_or("damping", 0.7), 0.7);
  EXPECT_FALSE(root.optional_quantity("gravity", Dim::Velocity));
  EXPECT_TRUE(root.boolean("verbose"));
  EXPECT_FALSE(root.boolean_or("quiet", false));
  EXPECT_EQ(root.integer_or("steps", 5, Range::positive()), 12);
  EXPECT_EQ(root.string("label"), "run A");
  EXPECT_EQ(root.string_or("note", "none"), "none");
  EXPECT_EQ(root.choice_or("mode", {"a", "b"}, "a"), "a");
  EXPECT_FALSE(root.optional_child("walls"));
  EXPECT_TRUE(root.list_or_empty("stages").empty());
  EXPECT_FALSE(root.has("absent"));
  root.finish();
  root.finish();  // idempotent
  ASSERT_EQ(diag.problems().size(), 1u);
  EXPECT_EQ(diag.problems()[0].path, "extra");
  EXPECT_EQ(diag.problems()[0].message,
            "unknown key (allowed: timestep, damping, gravity, verbose, quiet, steps, label, "
            "note, mode, walls, stages, absent)");
}

// Type mismatches: maps where scalars belong, bad integers and booleans, non-list lists.
TEST(ConfigNode, TypeErrors) {
  Diagnostics diag;
  ConfigNode root = load_config_string(R"(
modulus: {value: 3}
count: 2.5
flag: maybe
items: 3
nums: [1, x]
angles: 30 deg
sub: 5
)",
                                       "t.yaml", diag);
  root.quantity("modulus", Dim::Pressure);
  root.integer("count");
  root.boolean("flag");
  root.list("items");
  root.number_list("nums");
  root.quantity_list("angles", Dim::Angle);
  ConfigNode sub = root.child("sub");
  sub.number("a");
  sub.number("b");
  root.child("missing").number("x");  // reported once, at the missing map
  root.finish();
  const std::vector<std::string> expected = {
      "modulus: expected a pressure like \"400 MPa\", got a map",
      "count: expected an integer like \"42\", got \"2.5\"",
      "flag: expected true or false, got \"maybe\"",
      "items: expected a list, got \"3\"",
      "nums[1]: expected a plain number like \"0.5\", got \"x\"",
      "angles: expected a list like [30 deg, 30 deg], got \"30 deg\"",
      "sub: expected a map of keys, got \"5\"",
      "missing: missing required key",
  };
  EXPECT_EQ(lines(diag), expected);
}

// keys() lists a map in file order without marking the keys read; reading them via child()
// registers them so finish() checks their contents too.
TEST(ConfigNode, KeysAndNestedFinish) {
  Diagnostics diag;
  ConfigNode root = load_config_string(R"(
materials:
  sand: {friction: 0.5}
  steel: {friction: 0.2, typo: 1}
)",
                                       "t.yaml", diag);
  ConfigNode m = root.child("materials");
  EXPECT_EQ(m.keys(), (std::vector<std::string>{"sand", "steel"}));
  for (const std::string& k : m.keys()) {
    EXPECT_GT(m.child(k).number("friction", Range::non_negative()), 0.0);
  }
  EXPECT_EQ(m.child("steel").path(), "materials.steel");
  root.finish();
  ASSERT_EQ(lines(diag),
            (std::vector<std::string>{"materials.steel.typo: unknown key (allowed: friction)"}));
}

// accept_any_keys exempts a free-form map; unknown keys of a never-read section are reported
// at the section.
TEST(ConfigNode, AcceptAnyKeysAndUnreadSections) {
  Diagnostics diag;
  ConfigNode root = load_config_string("notes: {a: 1, b: 2}\nignored: {x: 1}\n", "t.yaml", diag);
  root.child("notes").accept_any_keys();
  root.finish();
  ASSERT_EQ(lines(diag), (std::vector<std::string>{"ignored: unknown key (allowed: notes)"}));
}

// Loading: syntax errors name file, line and column; missing files name the file.
TEST(ConfigNode, LoadErrors) {
  Diagnostics diag;
  try {
    load_config_string("a: 1\nb: [1, 2\nc: 3\n", "bad.yaml", diag);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("bad.yaml:", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("YAML syntax error"), std::string::npos) << e.what();
  }
  try {
    load_config_file("/nonexistent/dir/scene.yaml", diag);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot open config file \"/nonexistent/dir/scene.yaml\": No such file or "
              "directory");
  }
  testing::TempDir tmp;
  const std::string file = tmp.file("ok.yaml");
  std::ofstream(file) << "radius: 0.5 mm\n";
  ConfigNode root = load_config_file(file, diag);
  EXPECT_DOUBLE_EQ(root.quantity("radius", Dim::Length), 5e-4);
  EXPECT_EQ(root.source(), file);
  root.finish();
  EXPECT_TRUE(diag.ok());
  EXPECT_NO_THROW(throw_if_errors(diag, file));
}

// An empty document or a scalar document: required keys are missing / the top level is wrong.
TEST(ConfigNode, EmptyAndScalarDocuments) {
  Diagnostics diag;
  ConfigNode empty = load_config_string("", "e.yaml", diag);
  empty.quantity("radius", Dim::Length);
  EXPECT_EQ(lines(diag), (std::vector<std::string>{"radius: missing required key"}));
  Diagnostics diag2;
  load_config_string("42", "s.yaml", diag2);
  ASSERT_EQ(diag2.problems().size(), 1u);
  EXPECT_EQ(diag2.report(), "(top level): expected a map of keys at the top level, got \"42\"\n");
}

}  // namespace
}  // namespace demcal::io
