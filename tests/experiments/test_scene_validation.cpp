// Bad input in triaxial scenes, gradings and `dem run` scenes: every problem is reported at
// once, each with its YAML path, the value given and what is allowed. The reference is the
// scene schema (configs/scenes/weng2013_groupB.yaml, configs/scenes/verification/README.md)
// and the ranges stated in scene.cpp, contact_law_config.cpp and dem_scene.cpp.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "demcal/exp/dem_scene.hpp"
#include "demcal/exp/scene.hpp"
#include "demcal/exp/triaxial.hpp"
#include "demcal/io/diagnostics.hpp"

using namespace demcal;

namespace {

const std::string kConfigs = std::string(DEMCAL_SOURCE_DIR) + "/configs";

YAML::Node group_b() {
  return YAML::LoadFile(kConfigs + "/scenes/weng2013_groupB.yaml");
}

// The problems of parsing `doc` as "path: message" lines; empty when it parses.
std::vector<std::string> scene_problems(const YAML::Node& doc, const std::string& root = kConfigs) {
  try {
    exp::parse_scene(doc, "scene.yaml", root);
  } catch (const io::ConfigError& e) {
    std::vector<std::string> out;
    for (const io::Problem& p : e.problems()) out.push_back(p.path + ": " + p.message);
    return out;
  }
  return {};
}

std::vector<std::string> dem_problems(const std::string& text) {
  try {
    exp::parse_dem_scene(YAML::Load(text), "dem.yaml");
  } catch (const io::ConfigError& e) {
    std::vector<std::string> out;
    for (const io::Problem& p : e.problems()) out.push_back(p.path + ": " + p.message);
    return out;
  }
  return {};
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

// True if one line of `problems` is exactly `line`.
bool has(const std::vector<std::string>& problems, const std::string& line) {
  return std::find(problems.begin(), problems.end(), line) != problems.end();
}

class TempRoot {
 public:
  TempRoot() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::path(::testing::TempDir()) /
            ("demcal_scene_" + std::to_string(::getpid()) + "_" + info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_ / "gradings");
  }
  ~TempRoot() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  void write(const std::string& rel, const std::string& text) const {
    std::ofstream(path_ / rel) << text;
  }
  std::string str() const { return path_.string(); }
  std::filesystem::path path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace

TEST(SceneValidation, ShippedScenesParse) {
  EXPECT_TRUE(scene_problems(group_b()).empty()) << joined(scene_problems(group_b()));
  EXPECT_TRUE(scene_problems(YAML::LoadFile(kConfigs + "/scenes/weng2013_groupA.yaml")).empty());
}

// Twelve mistakes in one scene: all twelve come back at once, each with path, value and rule.
TEST(SceneValidation, EveryProblemAtOnceWithPathValueAndRange) {
  YAML::Node doc = group_b();
  doc["materials"]["density"] = "2150 kg";                     // wrong unit
  doc["materials"]["ball_ball"]["effective_modulus"] = "200";  // no unit
  doc["materials"]["ball_ball"]["friction"] = "-0.3";
  doc["materials"]["ball_ball"]["kappa"] = "0";
  doc["materials"]["ball_ball"]["normal_damping"] = "1.0";
  doc["materials"]["ball_ball"]["bond"]["gap"] = "-1 mm";
  doc["specimen"]["porosity"] = "0.7";
  doc["specimen"]["fidelity"] = "ultra";
  doc["numerics"]["local_damping"] = "1.0";
  doc["numerics"]["timestep_safety"] = "1.6";
  doc["numerics"]["max_overlap_fraction"] = "1.2";
  doc["numerics"]["density_scaling"] = "0.5";
  const auto p = scene_problems(doc);
  EXPECT_EQ(p.size(), 12u) << joined(p);
  EXPECT_TRUE(has(p, "numerics.density_scaling: must be in [1, 20], got 0.5")) << joined(p);
  EXPECT_TRUE(has(p, "numerics.max_overlap_fraction: must be in [0, 1], got 1.2")) << joined(p);
  EXPECT_TRUE(has(p, "materials.ball_ball.friction: must be >= 0, got -0.3")) << joined(p);
  EXPECT_TRUE(has(p, "materials.ball_ball.kappa: must be > 0, got 0")) << joined(p);
  EXPECT_TRUE(has(p, "materials.ball_ball.normal_damping: must be in [0, 0.999], got 1.0"))
      << joined(p);
  EXPECT_TRUE(has(p, "materials.ball_ball.bond.gap: must be >= 0 m, got -1 mm")) << joined(p);
  EXPECT_TRUE(has(p, "specimen.porosity: must be in [0.05, 0.6], got 0.7")) << joined(p);
  EXPECT_TRUE(has(p, "numerics.local_damping: must be in [0, 0.99], got 1.0")) << joined(p);
  EXPECT_TRUE(has(p, "numerics.timestep_safety: must be in (0, 1.5], got 1.6")) << joined(p);
  const std::string all = joined(p);
  EXPECT_NE(all.find("materials.ball_ball.effective_modulus: expected a pressure"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("materials.density: "), std::string::npos) << all;
  EXPECT_NE(all.find("\"2150 kg\""), std::string::npos) << all;
  // The unknown fidelity lists the known levels.
  EXPECT_NE(all.find("specimen.fidelity: must be one of \"ci\", \"calib\", \"fast\", "
                     "\"standard\", \"high\", \"full\", got \"ultra\""),
            std::string::npos)
      << all;
}

// Density scaling is refused with clump gravel (the engine does not scale clumps), at parse
// time rather than in every job's generation.
TEST(SceneValidation, DensityScalingWithClumpGravelIsRefused) {
  YAML::Node doc = group_b();
  // The one problem the scene has (a failure if it has another count).
  const auto only_problem = [&] {
    const auto p = scene_problems(doc);
    EXPECT_EQ(p.size(), 1u) << joined(p);
    return p.empty() ? std::string() : p[0];
  };
  doc["specimen"]["gravel_aspect_ratio"] = "1.5";
  doc["numerics"]["density_scaling"] = "2";
  EXPECT_EQ(only_problem(),
            "numerics.density_scaling: must be 1 with clump gravel (specimen.gravel_aspect_ratio "
            "1.5): density scaling does not support clumps");
  doc["numerics"]["density_scaling"] = "1";
  EXPECT_TRUE(scene_problems(doc).empty()) << joined(scene_problems(doc));
  // The generation's own factor is checked the same way, and for its range.
  doc["numerics"]["generation_density_scaling"] = "3";
  EXPECT_EQ(only_problem(),
            "numerics.generation_density_scaling: must be 1 with clump gravel "
            "(specimen.gravel_aspect_ratio 1.5): density scaling does not support clumps");
  doc["specimen"]["gravel_aspect_ratio"] = "1.0";
  doc["numerics"]["generation_density_scaling"] = "25";
  EXPECT_EQ(only_problem(), "numerics.generation_density_scaling: must be in [1, 20], got 25");
}

// The generation's timestep safety defaults to the test's and keys the specimen; given on its
// own it keeps the specimen while the test's step changes (reference: the key's definition in
// specimen.cpp, and the 1.5 limit of scene.hpp from the stability map).
TEST(SceneValidation, GenerationTimestepSafetyKeysTheSpecimen) {
  YAML::Node doc = group_b();
  const exp::Scene base = exp::parse_scene(doc, "scene.yaml", kConfigs);
  EXPECT_EQ(base.numerics.timestep_safety, 0.8);
  EXPECT_EQ(base.numerics.generation_timestep_safety, 0.8);
  doc["numerics"]["timestep_safety"] = "1.2";
  const exp::Scene faster = exp::parse_scene(doc, "scene.yaml", kConfigs);
  EXPECT_EQ(faster.numerics.generation_timestep_safety, 1.2);
  EXPECT_NE(exp::specimen_key(faster), exp::specimen_key(base));
  doc["numerics"]["generation_timestep_safety"] = "0.8";
  const exp::Scene same_specimen = exp::parse_scene(doc, "scene.yaml", kConfigs);
  EXPECT_EQ(same_specimen.numerics.timestep_safety, 1.2);
  EXPECT_EQ(exp::specimen_key(same_specimen), exp::specimen_key(base));
  doc["numerics"]["generation_timestep_safety"] = "1.6";
  const auto p = scene_problems(doc);
  ASSERT_EQ(p.size(), 1u) << joined(p);
  EXPECT_EQ(p[0], "numerics.generation_timestep_safety: must be in (0, 1.5], got 1.6");
}

// With density scaling the safety stops at 1.1 (scene.hpp kMaxScaledTimestepSafety, measured:
// above it the scaled balls ring), for the test's factor and for the generation's, each
// reported once at the key that set the value.
TEST(SceneValidation, DensityScalingCapsTheTimestepSafety) {
  YAML::Node doc = group_b();
  const std::string ring = ": the scaled balls sit at the stability limit and ring above it";
  const auto only = [&] {
    const auto p = scene_problems(doc);
    EXPECT_EQ(p.size(), 1u) << joined(p);
    return p.empty() ? std::string() : p[0];
  };
  doc["numerics"]["timestep_safety"] = "1.2";
  EXPECT_TRUE(scene_problems(doc).empty()) << joined(scene_problems(doc));  // no scaling
  doc["numerics"]["density_scaling"] = "3";
  EXPECT_EQ(only(), "numerics.timestep_safety: must be at most 1.1 with density scaling "
                    "(factor 3), got 1.2" + ring);
  doc["numerics"]["timestep_safety"] = "1.1";
  EXPECT_TRUE(scene_problems(doc).empty()) << joined(scene_problems(doc));
  // The generation's factor alone, with the test's safety as the generation's.
  doc["numerics"]["density_scaling"] = "1";
  doc["numerics"]["generation_density_scaling"] = "2";
  doc["numerics"]["timestep_safety"] = "1.3";
  EXPECT_EQ(only(), "numerics.timestep_safety: must be at most 1.1 with density scaling "
                    "(factor 2), got 1.3" + ring);
  doc["numerics"]["generation_timestep_safety"] = "1.2";
  EXPECT_EQ(only(), "numerics.generation_timestep_safety: must be at most 1.1 with density "
                    "scaling (factor 2), got 1.2" + ring);
  doc["numerics"]["generation_timestep_safety"] = "0.8";
  EXPECT_TRUE(scene_problems(doc).empty()) << joined(scene_problems(doc));
}

TEST(SceneValidation, RelationsAndUnknownKeys) {
  YAML::Node doc = group_b();
  doc["protocol"]["cycle_fractions"] = YAML::Load("[0.55, 0.30]");
  doc["materials"]["ball_facet"]["frictin"] = "0.3";
  doc["materials"]["ball_facet"]["bond"] = YAML::Load("{gap: 1 mm}");
  const auto p = scene_problems(doc);
  EXPECT_TRUE(has(p,
                  "protocol.cycle_fractions[1]: the fractions of the peak must increase, got 0.3 "
                  "after 0.55"))
      << joined(p);
  const std::string all = joined(p);
  EXPECT_NE(all.find("materials.ball_facet.frictin: unknown key (allowed: "), std::string::npos)
      << all;
  EXPECT_NE(all.find("materials.ball_facet.bond: unknown key"), std::string::npos) << all;
}

TEST(SceneValidation, UnknownGradingListsTheKnownOnes) {
  YAML::Node doc = group_b();
  doc["specimen"]["grading"] = "toukoshan";
  const auto p = scene_problems(doc);
  ASSERT_EQ(p.size(), 1u) << joined(p);
  EXPECT_NE(p[0].find("specimen.grading: no grading \"toukoshan\""), std::string::npos) << p[0];
  EXPECT_NE(p[0].find("known: toukoshan_gravel"), std::string::npos) << p[0];
}

// A grading with three broken relations, in its own file: its own paths, all three at once.
TEST(SceneValidation, GradingRelations) {
  TempRoot root;
  root.write("gradings/bad.yaml", R"(
name: bad
matrix_cut: 4.75 mm
matrix_ball_diameter: 6 mm
curve:
  - {diameter: 4.75 mm, passing: 20}
  - {diameter: 19 mm, passing: 60}
  - {diameter: 9.5 mm, passing: 50}
  - {diameter: 25 mm, passing: 90}
)");
  YAML::Node doc = group_b();
  doc["specimen"]["grading"] = "bad";
  try {
    exp::parse_scene(doc, "scene.yaml", root.str());
    FAIL() << "a bad grading parsed";
  } catch (const io::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("4 problems in " + root.str() + "/gradings/bad.yaml"), std::string::npos)
        << what;
    EXPECT_NE(what.find("matrix_ball_diameter: must not exceed matrix_cut (4.75 mm), got 6 mm"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("curve[2].diameter: diameters must increase along the curve, got 9.5 mm "
                        "after 19 mm"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("curve[2].passing: percent passing must not decrease along the curve, "
                        "got 50 after 60"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("curve: the last point must pass 100 %, got 90"), std::string::npos)
        << what;
  }
}

// The ball-friction range over which `calib` was checked against `full` (0.5-0.68,
// reports/fidelity/full_s28/README.md): a scene outside it is warned, naming the friction, the
// range and the check; inside it, or at a level without such a check, nothing is said.
TEST(SceneValidation, FidelityRangeWarningNamesTheFrictionAndTheRange) {
  const std::string file = kConfigs + "/scenes/weng2013_groupB.yaml";
  auto warning = [&](const char* fidelity, const char* mu) {
    return exp::fidelity_range_warning(exp::load_scene(
        file, {{"specimen.fidelity", fidelity}, {"materials.ball_ball.friction", mu}}));
  };
  const std::string w = warning("calib", "0.988913");
  EXPECT_NE(w.find("ball friction 0.9889 is outside 0.5-0.68"), std::string::npos) << w;
  EXPECT_NE(w.find("`calib` was checked against `full`"), std::string::npos) << w;
  EXPECT_NE(w.find("reports/fidelity/full_s28"), std::string::npos) << w;
  EXPECT_NE(w.find("Check this result at `full`"), std::string::npos) << w;
  EXPECT_NE(warning("calib", "0.3"), "");
  EXPECT_NE(warning("calib", "0.69"), "");
  EXPECT_EQ(warning("calib", "0.5"), "");
  EXPECT_EQ(warning("calib", "0.68"), "");  // the range's ends are inside it
  EXPECT_EQ(warning("calib", "0.6"), "");
  EXPECT_EQ(warning("standard", "0.988913"), "");
  EXPECT_EQ(warning("ci", "0.988913"), "");
}

TEST(SceneValidation, MissingSceneFileIsAConfigError) {
  try {
    exp::load_scene("/nonexistent/scene.yaml");
    FAIL();
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.yaml"), std::string::npos);
  }
}

TEST(DemSceneValidation, ShippedVerificationScenesParse) {
  for (const char* f : {"two_sphere_impact.yaml", "sphere_sliding_on_plane.yaml"})
    EXPECT_NO_THROW(exp::load_dem_scene(kConfigs + "/scenes/verification/" + f)) << f;
}

TEST(DemSceneValidation, PackingWallsAndStagesAllAtOnce) {
  const auto p = dem_problems(R"(
name: bad
contacts:
  ball_ball: {model: linear, kn: 1e5 N/m, ks: -1 N/m, friction: 0.5, shear_damping: 1}
  ball_wall: {model: linear, effective_modulus: 0 Pa, friction: 0.3}
packing:
  count: 10
  radius: [5 mm, 2 mm]
  box: {min: ["0 m", "0 m", "0 m"], max: ["1 m", "1 m", "1 m"]}
  density: 2500 kg/m3
  seed: 1
walls:
  planes:
    - {name: floor, point: ["0 m", "0 m", "0 m"], normal: [0, 0, 0],
       servo: {target_stress: -5 kPa, gain: 2}}
  cylinder: {center: ["0 m", "0 m"], radius: 0.1 m, height_between: [{a: 1}, floor]}
stages:
  - {name: s, steps: 10, time: 1 s}
)");
  const std::string all = joined(p);
  EXPECT_TRUE(has(p, "contacts.ball_ball.ks: must be >= 0 N/m, got -1 N/m")) << all;
  EXPECT_TRUE(has(p, "contacts.ball_ball.shear_damping: must be in [0, 0.999], got 1")) << all;
  EXPECT_TRUE(has(p, "contacts.ball_wall.effective_modulus: must be > 0 Pa, got 0 Pa")) << all;
  EXPECT_TRUE(has(p,
                  "packing.radius: expected [min, max] with min <= max, got min 5 mm above max "
                  "2 mm"))
      << all;
  EXPECT_TRUE(has(p, "walls.planes[0].normal: must not be the zero vector")) << all;
  EXPECT_TRUE(has(p, "walls.planes[0].servo.target_stress: must be >= 0 Pa, got -5 kPa")) << all;
  EXPECT_TRUE(has(p, "walls.planes[0].servo.gain: must be in (0, 1], got 2")) << all;
  EXPECT_TRUE(has(p, "walls.cylinder.height_between: expected [plane_a, plane_b]")) << all;
  EXPECT_TRUE(has(p, "stages[0]: give exactly one of steps and time")) << all;
  EXPECT_EQ(p.size(), 9u) << all;
}

TEST(DemSceneValidation, BoxSmallerThanTheBalls) {
  const auto p = dem_problems(R"(
name: bad
contacts:
  ball_ball: {model: linear, effective_modulus: 100 MPa, friction: 0.5}
packing:
  count: 10
  radius: [2 mm, 5 mm]
  box: {min: ["0 m", "0 m", "0 m"], max: ["1 m", "8 mm", "1 m"]}
  density: 2500 kg/m3
  seed: 1
stages:
  - {steps: 10}
)");
  EXPECT_TRUE(has(p,
                  "packing.box: the box must be wider than the largest ball (diameter 10 mm) in x, "
                  "y and z; it is 8 mm in y"))
      << joined(p);
}
