// Specimen generation for the triaxial test: ball sizes sampled from a grading at a fidelity
// level, placed at random inside the cylinder at reduced radii, then grown (radius
// expansion) to the target PFC porosity with the generation friction mu_gen, and
// equilibrated between fixed walls.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "demcal/dem/vec3.hpp"
#include "demcal/dem/world.hpp"
#include "demcal/exp/scene.hpp"

namespace demcal::exp {

// A gravel clump of a specimen: its members are bodies first_body .. first_body + members - 1
// of pos/radius; the shape is gravel_template(gravel_aspect_ratio) at this union volume.
struct SpecimenClump {
  std::size_t first_body = 0;
  std::size_t members = 0;
  dem::Vec3 centroid;
  dem::Quat orient;  // principal frame -> world
  double volume = 0.0;
};

struct Specimen {
  std::vector<dem::Vec3> pos;  // every sphere, clump members included
  std::vector<double> radius;
  double gravel_aspect_ratio = 1.0;
  std::vector<SpecimenClump> clumps;  // empty at aspect ratio 1
  double cylinder_radius = 0.0;       // m; axis through the origin
  double height = 0.0;                // m; bottom platen at z = 0, top at z = height
  double porosity = 0.0;              // 1 - solid volume / cylinder volume (PFC's: overlaps between
                                      // bodies kept, overlaps inside a clump counted once)
  double mean_overlap_ratio = 0.0;    // mean overlap / smaller radius over touching pairs
  double d50 = 0.0;                   // m, mass-median diameter
  long steps = 0;                     // DEM steps the generation took
  double wall_seconds = 0.0;          // wall time of the generation
  std::vector<std::string> warnings;
};

// Diameters for a cylinder of the level's size at the given porosity (seeded; the same
// arguments give the same list). Matrix balls take the level's matrix diameter; gravel is
// log-uniform by mass inside each sieve interval, capped at the level's maximum size.
std::vector<double> sample_diameters(const Grading& grading, const Fidelity& level, double porosity,
                                     std::uint64_t seed);

// The walls of the triaxial cell: plane 0 the bottom platen (z = 0, normal +z), plane 1 the
// top platen (z = height, normal -z), and the cylinder of the given radius about the z axis
// (its stress height is the platen gap). Replaces the world's walls.
// Adds the specimen's spheres and clumps to w in the specimen's body order (at rest).
void add_specimen_bodies(dem::World& w, const Specimen& spec, double density);

void add_triaxial_walls(dem::World& w, double radius, double height, const dem::LinearLaw& law);

// The bodies in Morton order of their positions, for sphere specimens that step on several
// threads (above WorldSettings::kSerialBelow balls; clump specimens and smaller ones are left
// as they are). The placement is Morton-sorted too, but the balls move while they grow and
// settle; sorted again at the end, the full level's test step ran 1.3x faster on one thread
// and 1.6x on two (specimen_bench --resort, best of 3 alternated runs: 70.4 -> 53.3 and
// 47.1 -> 29.5 ms per step at 197k balls). Idempotent: sorting a sorted specimen keeps it.
// generate_specimen applies it; read_specimen_file callers may (a file written before it).
void morton_sort_specimen(Specimen& spec);

// Keeps a running world's bodies near Morton order (dem::World::sort_bodies_morton every
// `every` steps) for the same worlds morton_sort_specimen sorts: sphere scenes above
// WorldSettings::kSerialBelow balls; otherwise it does nothing. Balls drift from their
// specimen's order as it deforms and the contact kernel's neighbour look-ups then miss the
// caches. It tracks each body's first index (id) for output that names balls.
class BodyOrder {
 public:
  BodyOrder(const dem::World& w, long every);
  // Call between w.step() blocks: sorts when `every` steps have passed since the last sort.
  // Returns the order used (body order[k] became body k), empty if it did not sort.
  std::vector<std::size_t> maybe_sort(dem::World& w);
  bool active() const { return every_ > 0; }
  long sorts() const { return sorts_; }
  // The first index of each current body.
  const std::vector<std::uint32_t>& ids() const { return id_; }

 private:
  long every_ = 0;
  long last_ = 0;
  long sorts_ = 0;
  std::vector<std::uint32_t> id_;
};

// Expected ball count of the same (no sampling), for tables and tests.
double expected_ball_count(const Grading& grading, const Fidelity& level, double porosity);

}  // namespace demcal::exp
