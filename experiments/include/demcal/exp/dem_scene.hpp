// A generic DEM scene for the `dem run` program: bodies (explicit or a seeded random packing),
// plane and cylinder walls, the contact laws, gravity, numerics, stages with stop conditions
// and output requests, parsed and validated from YAML. Running the stages and writing the
// output is the program's (experiments/apps/dem.cpp); the engine is dem::World.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "demcal/dem/world.hpp"

namespace demcal::exp {

// One explicit sphere. Its id is its position in the scene's body list (explicit bodies first,
// then the generated packing).
struct DemBodySpec {
  dem::Vec3 position;    // m
  double radius = 0.0;   // m
  double density = 0.0;  // kg/m3
  dem::Vec3 velocity;    // m/s
  dem::Vec3 spin;        // rad/s
  std::uint8_t flags = dem::kFree;
};

// Random sequential placement of `count` non-overlapping spheres, radii uniform in
// [radius_min, radius_max], centres uniform in the box shrunk by each radius (seeded), and
// inside the cylinder wall too when the scene has one.
struct DemPackingSpec {
  long count = 0;
  double radius_min = 0.0, radius_max = 0.0;  // m
  dem::Vec3 box_min, box_max;                 // m
  double density = 0.0;                       // kg/m3
  long seed = 1;
};

struct DemPlaneSpec {
  std::string name;
  dem::PlaneWall wall;  // point, normal (unit), speed, law, servo, area
};

struct DemCylinderSpec {
  std::string name = "cylinder";
  dem::CylinderWall wall;
  // Planes whose distance gives the height for the stress (names resolved to indices).
  std::string height_between_a, height_between_b;
};

// A stage ends after `steps` steps or `time` (whichever is given; one is required), or
// earlier when any of its stop conditions holds, checked every `check_every` steps.
struct DemStageSpec {
  std::string name;
  long steps = 0;                           // 0: use time
  double time = 0.0;                        // s; 0: use steps
  std::optional<double> install_bonds_gap;  // m; bonds installed at the start of the stage
  long check_every = 1;
  // Stop conditions (unset: not used).
  bool stop_when_separated = false;  // every contact open again after one had closed
  std::optional<double> stop_unbalanced_force_below;  // mean |F_net| / mean |F_contact|
  std::optional<double> stop_kinetic_energy_below;    // J
  std::optional<double> stop_servo_within;            // every servo wall within this relative error
};

// What is written, every `every` steps and at the end of each stage.
struct DemOutputSpec {
  long every = 100;
  bool all_bodies = false;
  std::vector<long> body_ids;  // when not all_bodies
  bool walls = false;
  bool energies = false;
};

struct DemScene {
  std::string name;
  std::string description;
  std::string source_yaml;  // the document, verbatim, for provenance
  dem::WorldSettings settings;
  dem::LinearLaw ball_ball;
  std::optional<dem::ParallelBondLaw> bond;  // model linear_pbond
  std::vector<DemBodySpec> bodies;
  std::optional<DemPackingSpec> packing;
  std::vector<DemPlaneSpec> planes;
  std::optional<DemCylinderSpec> cylinder;
  std::vector<DemStageSpec> stages;
  DemOutputSpec output;
  long seed = 1;    // the packing's seed (provenance)
  int threads = 0;  // OpenMP threads; 0: all available (tiny scenes run faster on 1)
};

// Parses and validates a scene document; every problem is collected and thrown at once as
// io::ConfigError with its YAML path (units required, unknown keys are errors).
DemScene parse_dem_scene(const YAML::Node& document, const std::string& source_name);
// Loads and parses a file (a missing file or a YAML syntax error throws io::ConfigError).
DemScene load_dem_scene(const std::string& file);

// Fills an empty world: settings, laws, walls, the explicit bodies and the generated packing.
// Throws std::runtime_error when the packing cannot be placed or a body id in the output
// request does not exist.
void build_world(const DemScene& scene, dem::World& world);

}  // namespace demcal::exp
