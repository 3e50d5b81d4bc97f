// The fidelity study (issue 7): run time against error of triaxial sets at several settings
// (a fidelity level plus scene overrides) against one reference setting, over seeds. This file
// owns the study file (configs/studies/fidelity.yaml) and the scene of one setting and seed;
// the runs are bench/fidelity_study.cpp's, the arithmetic is tally.hpp's.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "demcal/exp/scene.hpp"

namespace demcal::exp::fidelity {

// One point of the chart: a fidelity level and scene values changed from the study's scene.
struct Setting {
  std::string label;                             // unique in the study ("default", "I 5e-3")
  std::string level;                             // ci, calib, fast, standard, high, full
  std::map<std::string, std::string> overrides;  // scene YAML path -> text (`set:`)
  std::vector<long> seeds;                       // the study's unless the setting names its own
  bool reference = false;
};

struct Study {
  std::string name;
  std::string file;                                    // the study YAML
  std::string scene_file;                              // resolved (relative to the study file)
  std::vector<double> pressures{0.2e6, 0.8e6, 1.6e6};  // Pa
  bool cycles = true;                                  // unload-reload loops, for G
  std::vector<long> seeds;
  std::vector<Setting> settings;  // in file order, the reference among them
  std::size_t reference = 0;      // index into settings
};

// Reads and validates a study file. Every problem is reported at once with its YAML path
// (io::ConfigError); each setting's scene is built once here, so a `set:` path the scene does
// not take, or a value it rejects, is reported as settings[k].set.PATH before any run.
Study load_study(const std::string& file);

// The scene of one setting and seed: the study's scene with the setting's overrides, its level
// and seed, and `threads` engine threads. An override whose key the scene file does not write
// (e.g. protocol.inertial_number) is added, so the scene parser validates it like any key.
Scene setting_scene(const Study& study, const Setting& setting, long seed, int threads = 1);

}  // namespace demcal::exp::fidelity
