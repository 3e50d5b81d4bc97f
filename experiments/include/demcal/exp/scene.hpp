// A triaxial scene as typed, validated values: materials (Table 1 of the paper), the
// specimen (grading, porosity, generation friction, fidelity), the CTC protocol and the
// numerics. Parsed from YAML by the io layer; the calibrator edits the YAML document by path
// (e.g. "materials.ball_ball.friction") before parsing, so every scene value is a parameter.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

#include "demcal/dem/contact_law.hpp"

namespace demcal::io {
class ConfigNode;
class Diagnostics;
}  // namespace demcal::io

namespace demcal::exp {

// A grading curve: percent passing by mass against diameter, matrix lumped below a cut size.
struct Grading {
  std::string name;
  std::vector<double> diameter;          // m, increasing
  std::vector<double> percent_passing;   // 0..100, non-decreasing
  double matrix_cut = 4.75e-3;           // m: finer than this is matrix
  double matrix_ball_diameter = 4.7e-3;  // m, at full scale
};

// The rules that reduce the full-scale specimen (DESIGN.md §5).
struct Fidelity {
  std::string name;                      // ci, calib, fast, standard, high, full
  double specimen_diameter = 0.305;      // m
  double specimen_height = 0.61;         // m
  double matrix_ball_diameter = 4.7e-3;  // m (coarsened matrix at reduced levels)
  double max_ball_diameter = 51.2e-3;    // m (grading truncated above)
  double max_inertial_number = 1e-3;     // loading-rate limit of this level
  // A reduced level's solid fraction is this factor times the scene's (1 - porosity). The
  // factors of ci, fast, standard and high were assumed to keep the relative density of the
  // truncated grading (random-close-packing fractions of about 0.64 for a narrow grading against
  // about 0.8 for the paper's 11:1 grading). Session 28 measured that this makes them weaker
  // than `full`: at `standard`, 0.88 gives q_f 18 % below full's at 0.2 MPa and 1.0 within 3 %
  // (at 0.8 and 1.6 MPa its overlap guard stopped those tests; reports/fidelity/full_s28/).
  // `calib`'s factor is picked against `full`.
  double solid_fraction_scale = 1.0;
  // The overlap guard's fraction while shearing (dem::overlap_limit). 0.5 keeps a small
  // ball's centre outside a large one; `full` needs 1.0 (a small ball may sink its whole radius
  // into a gravel ball): its 4.7 mm / 44.7 mm pairs get the soft deformability spring
  // pi rmin^2 E* / (ri + rj), 5x softer than a matrix-matrix pair, and in a sound run at
  // 0.8 MPa one reached 0.5 x 2 rmin at 4.15 % axial strain, q 3.27 MPa and rising smoothly.
  // `calib` takes 1.0 too since session 28 (its denser packing; see its entry in scene.cpp).
  double shear_overlap_fraction = 0.5;
  // The scene's bond gap is multiplied by this before the bonds are installed. A coarser matrix
  // with the scene's gap bonds fewer neighbours per ball than the reference does; `calib`
  // widens its gap by a factor picked against `full` (reports/fidelity/full_s28/).
  double bond_gap_scale = 1.0;
  // The walls' friction (platens and cylinder, materials.ball_facet) is multiplied by this
  // while the specimen is consolidated and sheared. A rough wall locks the layer of balls
  // that touches it; with coarser balls in a smaller specimen that layer is a larger part of
  // it (a matrix ball is 5 % of calib's height and 20 % of its radius, against 2 % and 8 % at
  // standard), so the same friction adds more strength. From session 24 to 27 `calib` ran its
  // walls at 0.8 (picked against `standard`, reports/fidelity/levels/wall_friction/); against
  // `full` it runs them at 1.1 (session 28, reports/fidelity/full_s28/).
  double wall_friction_scale = 1.0;
  // The balls' friction over which the level was checked against `full` (the fidelity
  // study, at the points full-scale references were run) and where that check is written;
  // both empty at levels not checked so. fidelity_range_warning() names a scene outside it.
  double checked_friction_min = 0.0, checked_friction_max = 0.0;
  const char* checked_note = "";
};

// The PFC porosity a level generates for a scene porosity n: 1 - scale (1 - n).
inline double level_porosity(const Fidelity& f, double porosity) {
  return 1.0 - f.solid_fraction_scale * (1.0 - porosity);
}

struct Materials {
  double density = 2150.0;  // kg/m3
  dem::LinearLaw ball_ball;
  bool bonded = false;
  dem::ParallelBondLaw bond;
  double bond_gap = 5e-4;  // m
  dem::LinearLaw ball_facet;
};

struct SpecimenSpec {
  std::string grading_name;
  Grading grading;
  double porosity = 0.2;             // PFC: 1 - ball volume / specimen volume
  double generation_friction = 0.5;  // mu_gen
  std::string fidelity_name = "ci";
  Fidelity fidelity;
  // The packing is made with this ball modulus whatever the test's E*, so one specimen
  // serves every parameter set that keeps grading, porosity, mu_gen and seed.
  double generation_modulus = 100e6;  // Pa
  // Gravel shape (the paper's Table 3): 1 keeps balls; above 1 every gravel ball (larger than
  // the level's matrix ball) becomes an equal-volume clump of this L/S (gravel_clump.hpp),
  // oriented at random (seeded by numerics.seed).
  double gravel_aspect_ratio = 1.0;
};

struct Protocol {
  std::vector<double> confining_pressures;  // Pa
  double max_axial_strain = 0.15;
  std::vector<double> cycle_fractions{0.30, 0.55};  // of the estimated peak q
  double cycle_unload_fraction = 0.7;      // unload each loop down to this fraction of its q
  // The platens' speed during an unload-reload loop, as a fraction of the shearing speed.
  // At the shearing speed the loop is the reversal's transient, not the elastic response:
  // measured (session 19, ci group B, seeds 1-3, 0.2/0.8/1.6 MPa) the loop G was 680-1014 MPa
  // at 0.8-1.6 MPa with 1, 91-171 at 0.25, 100-187 at 0.1 and 102-192 at 0.05 (0.1 within
  // 2-3 % of 0.05); at 0.2 MPa the unload ended after one sample with 1 (no G). 0.1 made the
  // ci tests with loops 0-50 % longer (0.4-0.5 s -> 0.5-0.7 s at 0.8-1.6 MPa).
  double cycle_speed_fraction = 0.1;
  // At a loop's start and end the platens change speed over the time they take to shear this
  // axial strain at the shearing speed (a constant acceleration), not at once; 0: at once.
  // Measured (session 19, ci group B, seeds 1-3, 0.8 and 1.6 MPa): at once, the reversal
  // dropped q by 0.11-0.19 MPa within one sample and the return to the shearing speed threw q
  // 0.17-0.37 MPa above the same specimen's test without loops; over 0.25 % strain 0.03-0.13
  // MPa above, over 0.5 % 0.001-0.044 MPa with no drop. The loop G moved by -5 to -1 % (within
  // the seed spread). While slowing down the platens still compress, so a loop reverses about
  // a quarter of this strain past the q that starts it.
  double cycle_ramp_strain = 0.005;
  double consolidation_tolerance = 0.005;  // relative sigma_3 error
  double consolidation_ufr = 0.01;         // unbalanced-force ratio to accept consolidation
  long consolidation_max_steps = 400000;   // the run stops if consolidation takes longer
  // a, the servo's relaxation factor (v = a A (target - sigma) / (k dt)). 0.7, not PFC's
  // 0.5: measured (session 5, ci group B, seeds 1-6) the worst sigma_3 error while shearing
  // went from 0.67-1.04 % to 0.29-0.78 % at 0.2 MPa and from 0.14-0.31 % to 0.09-0.25 % at
  // 1.6 MPa, q_f within 0.2 %; 0.35 gave 0.51-1.66 %.
  double servo_gain = 0.7;
  double stop_margin_strain = 0.01;        // shear this far past the peak when stopping early
  double stop_drop_fraction = 0.02;        // and until q fell this much below it
  long sample_every = 100;                 // steps between measurements
  double inertial_number = 0.0;            // loading rate; 0: the fidelity level's limit
};

// The largest timestep safety factor a scene may ask for (dt = safety * min sqrt(m / k_sum),
// k_sum summing a body's contact springs). The stability map (reports/stability) found every
// quasi-static row of both contact models stable up to 1.5 and the base rows unstable at 1.8
// (linear: radius ratio 1; parallel bond: the base point), so the parser stops at 1.5.
inline constexpr double kMaxTimestepSafety = 1.5;
// With quasi-static density scaling (numerics.density_scaling > 1) the limit is 1.1: every
// scaled ball is then at the limit, and above 1.1 some ring (measured; scene.cpp).
inline constexpr double kMaxScaledTimestepSafety = 1.1;

struct Numerics {
  double local_damping = 0.7;
  double timestep_safety = 0.8;
  // The timestep safety the specimen is generated with (part of the specimen key, like
  // generation_density_scaling). Not given: timestep_safety. Setting it lets a test run with
  // another step than its specimen was made with, e.g. to measure the step's error on one
  // packing (configs/studies/timestep_safety.yaml).
  double generation_timestep_safety = 0.8;
  long seed = 1;
  int threads = 0;  // 0: all available
  // Overlap guard while shearing; 0 takes the fidelity level's shear_overlap_fraction.
  double max_overlap_fraction = 0.0;
  // Quasi-static density scaling in generation and test (dem::WorldSettings::
  // density_scaling_factor): the step grows by this factor and the balls whose critical step
  // was shorter (the small ones) get the inertial mass it needs; 1 is off. The shear rate
  // still comes from the real density. Its error is measured by the fidelity study.
  double density_scaling = 1.0;
  // The density scaling the specimen is generated with (part of the specimen key, so a
  // specimen saved with --save-specimen is found again only with the same value). Not given:
  // density_scaling. Setting it lets a test shear with another factor than the one its saved
  // specimen was made with (the test re-consolidates with its own), e.g. to measure the
  // factor's error on one packing.
  double generation_density_scaling = 1.0;
  // Steps between Morton re-sorts of the bodies while generation and tests run (exp::
  // BodyOrder; sphere scenes above WorldSettings::kSerialBelow balls only); 0 is off.
  long resort_every = 2000;
  // Neighbour-list skin as a fraction of the smallest ball radius (dem::WorldSettings::skin);
  // pairs within it get a slot, and the lists are rebuilt when a ball has moved half of it.
  double skin_fraction = 0.4;
  // Rebuild the lists on displacements from the walls' homogeneous deformation
  // (dem::WorldSettings::affine_rebuild); false: on displacements themselves.
  bool affine_rebuild = true;
};

struct Scene {
  std::string name;
  std::string source_yaml;  // the document after overrides, verbatim, for provenance
  Materials materials;
  SpecimenSpec specimen;
  Protocol protocol;
  Numerics numerics;
};

// The gap the bonds are installed with: the scene's, times the level's bond_gap_scale.
inline double installed_bond_gap(const Scene& s) {
  return s.materials.bond_gap * s.specimen.fidelity.bond_gap_scale;
}

// The walls' contact law as installed: the scene's ball_facet, its friction times the
// level's wall_friction_scale.
inline dem::LinearLaw installed_wall_law(const Scene& s) {
  dem::LinearLaw law = s.materials.ball_facet;
  law.friction *= s.specimen.fidelity.wall_friction_scale;
  return law;
}

// Parses and validates a scene document. All problems are collected and thrown at once as
// io::ConfigError with their YAML paths. `config_root` locates configs/gradings.
Scene parse_scene(const YAML::Node& document, const std::string& source_name,
                  const std::string& config_root);

// Loads a scene file, applying overrides {dotted path -> scalar text} to a copy first. A key
// the file does not write is added (io::set_or_add_scalar_by_path); the parser then rejects
// one it does not know, with its path.
Scene load_scene(const std::string& file, const std::map<std::string, std::string>& overrides = {});

// Empty, or a warning that the scene's ball friction lies outside the range its level was
// checked over (Fidelity::checked_friction_min/max), naming the friction, the range, what the
// check found and what to do.
std::string fidelity_range_warning(const Scene& scene);

// The fidelity levels shipped with demcal, by name (ci, calib, fast, standard, high, full).
Fidelity fidelity_level(const std::string& name);
std::vector<std::string> fidelity_names();

// The `scene:` entry of a study file (sensitivity, fidelity), resolved against the study file's
// folder. A missing file is reported at that entry in diag; an empty entry gives "".
std::string study_scene_file(const io::ConfigNode& study_root, const std::string& study_file,
                             io::Diagnostics& diag);

// configs/ of the source tree (DEMCAL_CONFIG_DIR env var overrides it).
std::string default_config_root();

}  // namespace demcal::exp
