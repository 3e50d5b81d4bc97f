// A one-at-a-time sensitivity study (the paper's §4, Table 4): a base scene, sweeps that each
// change one scene value (by YAML path) through a list, seeds, and the triaxial request every
// run uses. Parsed from configs/studies/*.yaml; the runs it implies are planned here (the base
// point is shared by every sweep and run once per seed) and executed by run_point.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "demcal/exp/scene.hpp"
#include "demcal/exp/sensitivity/morris.hpp"
#include "demcal/exp/specimen.hpp"

namespace demcal::exp::sensitivity {

struct Sweep {
  std::string name;                  // file-name friendly, e.g. "porosity"
  std::string label;                 // for tables, e.g. "Porosity (n)"
  std::string path;                  // scene YAML path, e.g. "specimen.porosity"
  std::vector<std::string> values;   // as written in YAML ("0.15", "200 MPa")
  std::vector<double> numeric;       // the same in SI
  int figure = 0;                    // the paper's figure number (15..19), 0 if none
  std::string paper_beta, paper_xi;  // the paper's Table 4 level: High, Medium or Low
};

// How the influence level is decided (influence.hpp applies it).
struct InfluenceRule {
  double eta_lo = 0.3, eta_hi = 0.95;  // eta_f grid points used
  double medium = 2.0, high = 4.0;     // thresholds on the spread / noise ratio R
};

struct Study {
  std::string name;
  std::string file;        // the study YAML
  std::string scene_file;  // resolved path
  std::string fidelity;
  double sigma_3 = 0.8e6;  // Pa
  bool cycles = true;
  bool stop_after_peak = true;
  std::vector<long> seeds;
  std::vector<Sweep> sweeps;
  InfluenceRule rule;
  int parallel = 2;
  std::optional<MorrisSpec> morris;  // the `morris:` block, if any
};

// Throws io::ConfigError listing every problem with its path.
Study load_study(const std::string& file);

// One DEM run: the scene values that differ from the base scene, and a seed.
struct RunPoint {
  std::map<std::string, std::string> overrides;  // path -> YAML text
  long seed = 1;
  double sigma_3 = 0.0;  // Pa; 0: the study's
  std::string key;       // fidelity, sigma_3, overrides and seed: what a log line is keyed by
};

// Every distinct run of the study; a sweep value written as in the base scene is the base point.
std::vector<RunPoint> plan_runs(const Study& study);
// The run of sweep s at value v with seed.
std::string point_key(const Study& study, std::size_t sweep, std::size_t value, long seed);

// The runs of the Morris design: point j of the design at each of the spec's pressures,
// runs[j * pressures + m], with the study's first seed.
std::vector<RunPoint> morris_runs(const Study& study, const MorrisDesign& design);

// What a run leaves for the analysis.
struct RunRecord {
  std::string key;
  long seed = 0;
  bool ok = false;
  std::string failure;
  double q_f = 0, eps_1_f = 0, G = 0, porosity = 0, wall_seconds = 0;
  long balls = 0;
  std::vector<double> eta, beta_deg, xi;  // the plastic_flow grid
};

// One line of the study log (tab separated, doubles to 17 digits) and back; nullopt for a
// line that is not a complete record (a run interrupted while writing).
std::string format_record(const RunRecord& r);
std::optional<RunRecord> parse_record(const std::string& line);

// Specimens shared by runs whose scenes differ only in test parameters (thread-safe).
class SpecimenCache {
 public:
  std::shared_ptr<const Specimen> get(const Scene& scene);

 private:
  std::mutex lock_;
  std::map<std::string, std::shared_ptr<std::once_flag>> once_;
  std::map<std::string, std::shared_ptr<const Specimen>> made_;
};

// Runs one point (serial engine) and analyses it (analyze_test: G from its loops, beta and xi
// on the eta_f grid). A DEM failure is returned as a record with ok = false.
RunRecord run_point(const Study& study, const RunPoint& point, SpecimenCache& cache);

}  // namespace demcal::exp::sensitivity
