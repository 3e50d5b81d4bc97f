// The drained CTC triaxial test run by the engine: generate (or reuse) a specimen, install
// bonds, consolidate isotropically to sigma_3 by servo, shear at constant platen speed with
// sigma_3 held by the lateral servo, optional unload-reload cycles, stop at a maximum strain
// or once the peak is found and passed.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "demcal/dem/world.hpp"
#include "demcal/exp/scene.hpp"
#include "demcal/exp/triaxial_series.hpp"

namespace demcal::exp {

struct TriaxialRequest {
  double sigma_3 = 0.8e6;        // Pa
  bool cycles = false;           // unload-reload loops (for G); off when G is not wanted
  double peak_estimate = 0.0;    // Pa; 0: estimate from sigma_3 with phi 40 deg
  bool stop_after_peak = false;  // stop once the peak is found and passed
  bool progress = false;         // print progress lines to stderr
  // Particle snapshots while shearing: one every `snapshot_every` samples of the series, plus
  // one at the start and one at the end of shearing. 0: none (and no cost).
  int snapshot_every = 0;
};

struct TriaxialSummary {
  double sigma_3 = 0;  // Pa, target
  double q_f = 0;      // Pa
  double eps_1_f = 0;
  double eps_v_end = 0;
  double sigma_3_max_error = 0;  // max relative deviation of sigma_3 from target while shearing
  double max_inertial_number = 0;
  long balls = 0;
  long steps = 0;
  // Of steps, those before shearing: the equilibration with the test's laws, the bonds'
  // installation and the isotropic consolidation (a ringing servo or a step too large for
  // the scene shows here first).
  long steps_before_shear = 0;
  long bonds_installed = 0;
  long bonds_broken = 0;
  long rebuilds = 0;  // neighbour-list rebuilds of the test (after generation)
  long resorts = 0;   // Morton re-sorts of the bodies (numerics.resort_every)
  double porosity = 0;  // of the generated specimen
  double wall_seconds = 0;
  bool peak_found = false;
};

// Engine state sampled with the series (same length): what a DEM user checks beside the
// stresses and strains.
struct ShearDiagnostics {
  std::vector<double> coordination;  // mean ball-ball contacts per ball
  std::vector<double> bonds_intact;
  std::vector<double> bonds_broken;  // cumulative
  std::vector<double> unbalanced_force_ratio;
  std::vector<double> kinetic_energy;  // J
};

// The balls at one instant of shearing, in float to keep a long run's snapshots small.
struct ParticleSnapshot {
  double time = 0;            // s since the start of shearing
  double eps_1 = 0;           // axial strain at that instant
  std::vector<float> xyz;     // m, x y z per ball (3 per ball)
  std::vector<float> radius;  // m
  std::vector<float> speed;   // m/s, |translational velocity|
  std::size_t balls() const { return radius.size(); }
};

struct TriaxialResult {
  bool ok = false;
  std::string failure;  // why the run stopped, when !ok (a DemError message)
  TriaxialSummary summary;
  TriaxialSeries series;
  ShearDiagnostics diagnostics;
  std::vector<ParticleSnapshot> snapshots;  // empty unless request.snapshot_every > 0
};

// A generated, equilibrated specimen before bonds and consolidation; reusable by every test
// whose scene differs only in parameters that do not change the packing.
struct Specimen;
// Progress of a generation, reported between blocks of steps.
struct GenerationStatus {
  std::string phase;  // "growth k/20", "settle", "rearrange"
  long steps = 0;     // DEM steps so far
  long rebuilds = 0;  // neighbour-list rebuilds so far
  double unbalanced_force_ratio = 0.0;
};
using GenerationProgress = std::function<void(const GenerationStatus&)>;
std::shared_ptr<const Specimen> generate_specimen(const Scene& scene,
                                                  const GenerationProgress& progress = {});
// The key under which a specimen can be reused (grading, fidelity, porosity, mu_gen, seed...).
std::string specimen_key(const Scene& scene);

// The cell as run_triaxial builds it before its first step: the scene's numerics and
// ball-ball law, the platens and cylinder with the installed wall law (installed_wall_law:
// the ball-facet law, its friction scaled by the level), the specimen's bodies.
dem::World build_triaxial_world(const Scene& scene, const Specimen& spec);

TriaxialResult run_triaxial(const Scene& scene, const TriaxialRequest& request,
                            std::shared_ptr<const Specimen> specimen = nullptr);

}  // namespace demcal::exp
