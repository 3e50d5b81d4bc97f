// libFuzzer target for the YAML + units front end: parse_quantity on the raw bytes in every
// dimension, the text as a triaxial scene and as a `dem run` scene, and its first line as a
// `--set PATH=VALUE` override of the group-B scene. The contract checked: bad input only ever
// throws io::ConfigError (the programs' exit code 2), and nothing crashes, leaks or reads out
// of bounds (ASan, UBSan). Any other exception escapes and libFuzzer reports it as a crash.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "demcal/exp/dem_scene.hpp"
#include "demcal/exp/scene.hpp"
#include "demcal/io/config_node.hpp"
#include "demcal/io/diagnostics.hpp"
#include "demcal/io/units.hpp"
#include "demcal/io/yaml_path.hpp"

#ifndef DEMCAL_FUZZ_CONFIG_DIR
#define DEMCAL_FUZZ_CONFIG_DIR "configs"
#endif

namespace {

using namespace demcal;

void fuzz_quantities(std::string_view text) {
  for (io::Dim d : {io::Dim::Dimensionless, io::Dim::Length, io::Dim::Pressure, io::Dim::Density,
                    io::Dim::Rate, io::Dim::Velocity, io::Dim::Time, io::Dim::Stiffness,
                    io::Dim::Force, io::Dim::Mass, io::Dim::Angle}) {
    std::string why;
    if (const auto v = io::parse_quantity(text, d, &why)) {
      // What parses prints back and parses again (to the 6 digits format_quantity keeps).
      const std::string back = io::format_quantity(*v, d);
      if (!io::parse_quantity(back, d, nullptr)) __builtin_trap();
    } else if (why.empty()) {
      __builtin_trap();  // a refusal always says why
    }
  }
  (void)io::parse_number(text);
}

// A YAML document from the text; null when it is not YAML (that is load_config_string's job,
// checked separately below).
YAML::Node document(const std::string& text) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception&) {
    return YAML::Node();
  }
}

void fuzz_scenes(const std::string& text) {
  const YAML::Node doc = document(text);
  try {
    exp::parse_scene(doc, "fuzz.yaml", DEMCAL_FUZZ_CONFIG_DIR);
  } catch (const io::ConfigError&) {
  }
  try {
    exp::parse_dem_scene(doc, "fuzz.yaml");
  } catch (const io::ConfigError&) {
  }
  io::Diagnostics diag;
  try {
    io::load_config_string(text, "fuzz.yaml", diag);
  } catch (const io::ConfigError&) {
  }
}

// The first line as PATH=VALUE applied to the group-B scene, as `triaxial --set` does.
void fuzz_override(const std::string& text) {
  static const YAML::Node base =
      YAML::LoadFile(std::string(DEMCAL_FUZZ_CONFIG_DIR) + "/scenes/weng2013_groupB.yaml");
  const std::string line = text.substr(0, text.find('\n'));
  const auto eq = line.find('=');
  if (eq == std::string::npos) return;
  YAML::Node copy = YAML::Clone(base);
  try {
    io::set_scalar_by_path(copy, line.substr(0, eq), line.substr(eq + 1));
    exp::parse_scene(copy, "fuzz.yaml", DEMCAL_FUZZ_CONFIG_DIR);
  } catch (const io::ConfigError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return -1;  // configs are small; longer inputs only slow the search
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz_quantities(text);
  fuzz_scenes(text);
  fuzz_override(text);
  return 0;
}
