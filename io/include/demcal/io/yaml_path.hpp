#pragma once
// Dotted-path access to scalars of a YAML document ("materials.ball_ball.friction",
// "stages[2].rate"), used to apply calibration parameters as named overrides.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace demcal::io {

// Replaces the scalar at `dotted_path` with `value` (the text as it would appear in the file,
// e.g. "0.42" or "55 GPa"). The path must already exist and name a scalar; otherwise throws
// ConfigError naming the path and the keys available where it failed. Overrides never add keys.
// YAML::Node copies share data: apply overrides to YAML::Clone(document), not to a copy.
void set_scalar_by_path(YAML::Node& root, const std::string& dotted_path, const std::string& value);

// As set_scalar_by_path, but a missing key (and missing maps on the way) is added. List items
// are never added (ConfigError). For documents whose parser rejects keys it does not know, so
// a misspelt path still fails there, with its path (the scene parser does).
void set_or_add_scalar_by_path(YAML::Node& root, const std::string& dotted_path,
                               const std::string& value);

// The scalar text at `dotted_path`; throws ConfigError if absent or not a scalar.
std::string get_scalar_by_path(const YAML::Node& root, const std::string& dotted_path);

// Whether `dotted_path` exists (any node type).
bool has_path(const YAML::Node& root, const std::string& dotted_path);

// Splits "a.b[2].c" into {"a", "b", "[2]", "c"}; throws ConfigError on malformed paths.
std::vector<std::string> split_yaml_path(const std::string& dotted_path);

}  // namespace demcal::io
