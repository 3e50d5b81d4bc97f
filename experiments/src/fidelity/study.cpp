// The fidelity study file and the scene of one setting and seed.
#include "demcal/exp/fidelity/study.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "demcal/io/config_node.hpp"
#include "demcal/io/yaml_path.hpp"

namespace demcal::exp::fidelity {

namespace {

// Keys the study sets itself: a setting's level, its seeds and the engine threads of a run.
const std::vector<std::string> kOwnedPaths{"specimen.fidelity", "numerics.seed",
                                           "numerics.threads"};

// As load_scene: a scene under <root>/scenes/ finds its gradings beside it.
std::string config_root_of(const std::string& scene_file) {
  const std::filesystem::path p = std::filesystem::absolute(scene_file);
  if (p.parent_path().filename() == "scenes" &&
      std::filesystem::exists(p.parent_path().parent_path() / "gradings"))
    return p.parent_path().parent_path().string();
  return default_config_root();
}

std::vector<long> seed_list(const io::ConfigNode& node, const std::string& key) {
  std::vector<long> seeds;
  for (double s : node.number_list(key, io::Range::closed(0, 1e12))) {
    if (s != std::floor(s))
      node.diagnostics().error(node.path_of(key), "seeds are integers, got " + std::to_string(s));
    seeds.push_back(std::lround(s));
  }
  if (node.has(key) && seeds.empty())
    node.diagnostics().error(node.path_of(key), "at least one seed is needed");
  std::vector<long> sorted = seeds;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    node.diagnostics().error(node.path_of(key), "a seed is listed twice");
  return seeds;
}

}  // namespace

Scene setting_scene(const Study& study, const Setting& setting, long seed, int threads) {
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(study.scene_file);
  } catch (const YAML::Exception& e) {
    throw io::ConfigError(study.scene_file + ": YAML syntax error: " + e.what());
  }
  for (const auto& [path, value] : setting.overrides) io::set_or_add_scalar_by_path(doc, path, value);
  io::set_or_add_scalar_by_path(doc, "specimen.fidelity", setting.level);
  io::set_or_add_scalar_by_path(doc, "numerics.seed", std::to_string(seed));
  io::set_or_add_scalar_by_path(doc, "numerics.threads", std::to_string(threads));
  return parse_scene(doc, study.scene_file, config_root_of(study.scene_file));
}

Study load_study(const std::string& file) {
  io::Diagnostics diag;
  const io::ConfigNode root = io::load_config_file(file, diag);
  Study st;
  st.file = file;
  st.name = root.string("name");
  st.scene_file = study_scene_file(root, file, diag);
  const bool scene_found = !st.scene_file.empty() && std::filesystem::exists(st.scene_file);
  if (root.has("confining_pressures")) {
    st.pressures =
        root.quantity_list("confining_pressures", io::Dim::Pressure, io::Range::positive());
    if (st.pressures.size() < 2)
      diag.error(
          root.path_of("confining_pressures"),
          "phi and c need at least two pressures, got " + std::to_string(st.pressures.size()));
  }
  st.cycles = root.boolean_or("cycles", true);
  st.seeds = seed_list(root, "seeds");

  const std::vector<io::ConfigNode> settings = root.list("settings");
  std::set<std::string> labels;
  std::vector<std::size_t> references;
  std::vector<bool> parsed;  // the setting's own fields are sound: its scene can be built
  for (std::size_t k = 0; k < settings.size(); ++k) {
    const io::ConfigNode& s = settings[k];
    const std::size_t problems_before = diag.problems().size();
    Setting set;
    set.reference = s.boolean_or("reference", false);
    set.level = set.reference ? s.choice_or("level", fidelity_names(), "standard")
                              : s.choice("level", fidelity_names());
    set.label = s.string_or("label", "default");
    if (!labels.insert(set.level + "|" + set.label).second)
      diag.error(s.path_of("label"), "\"" + set.label + "\" is used twice at level " + set.level +
                                         " (each setting needs its own label)");
    if (set.label.find_first_of(",\"\n") != std::string::npos)
      diag.error(s.path_of("label"),
                 "must not contain a comma, a quote or a line break, got \"" + set.label + "\"");
    set.seeds = s.has("seeds") ? seed_list(s, "seeds") : st.seeds;
    if (auto over = s.optional_child("set")) {
      over->accept_any_keys();
      if (!over->raw().IsMap())
        diag.error(s.path_of("set"),
                   "a map of scene paths to values is needed, e.g. "
                   "{numerics.timestep_safety: 0.4}");
      else
        for (const std::string& path : over->keys()) {
          if (std::find(kOwnedPaths.begin(), kOwnedPaths.end(), path) != kOwnedPaths.end()) {
            diag.error(over->path_of(path),
                       "is set by the study (level, seeds, --threads), not "
                       "by set:");
            continue;
          }
          set.overrides[path] = over->string(path);
        }
    }
    if (set.reference) references.push_back(k);
    st.settings.push_back(set);
    parsed.push_back(diag.problems().size() == problems_before);
  }
  if (settings.size() > 0 && references.size() != 1)
    diag.error(root.path_of("settings"), "exactly one setting must have reference: true, got " +
                                             std::to_string(references.size()));
  if (!references.empty()) st.reference = references.front();
  root.finish();

  // Each setting's scene, so a bad override is found now and not after hours of DEM.
  if (scene_found) {
    for (std::size_t k = 0; k < st.settings.size(); ++k) {
      if (!parsed[k]) continue;
      const Setting& set = st.settings[k];
      const std::string at = settings[k].path();
      try {
        (void)setting_scene(st, set, set.seeds.empty() ? 1 : set.seeds.front());
      } catch (const io::ConfigError& e) {
        for (const io::Problem& p : e.problems()) {
          const bool overridden = set.overrides.count(p.path) > 0;
          diag.error(overridden ? at + ".set." + p.path : at,
                     overridden ? p.message + " (in the scene " + st.scene_file + ")"
                                : "the scene rejects it: " + (p.path.empty() ? "" : p.path + ": ") +
                                      p.message);
        }
      }
    }
  }
  io::throw_if_errors(diag, file);
  return st;
}

}  // namespace demcal::exp::fidelity
