#pragma once
// Validated, typed reading of a YAML config: every value is read by key with its unit and range
// checked, problems are collected with their dotted paths, and keys never read are reported.
// Parsing continues after a problem (a placeholder is returned) so all problems show at once.
#include <yaml-cpp/yaml.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "demcal/io/diagnostics.hpp"
#include "demcal/io/range.hpp"
#include "demcal/io/units.hpp"
#include "demcal/io/yaml_path.hpp"

namespace demcal::io {

// A view of one YAML node with its path ("materials.ball_ball", "stages[2]") and the
// Diagnostics it reports to. Copies share the same record of which keys were read.
//
// Typical use:
//   Diagnostics diag;
//   ConfigNode root = load_config_file("scene.yaml", diag);
//   double e = root.child("materials").child("ball_ball").quantity("effective_modulus",
//                                                                 Dim::Pressure,
//                                                                 Range::positive());
//   root.finish();                      // unknown keys anywhere below root
//   throw_if_errors(diag, "scene.yaml");
//
// Every node reached through child/optional_child/list is registered with its parent, so a
// single root.finish() at the end checks the whole tree. A subtree that is never reached
// through these calls is reported as an unknown key of its parent. The Diagnostics must
// outlive every ConfigNode that reports to it. Not thread-safe.
//
// Methods marked "required" report "missing required key" when the key is absent (or null);
// "_or" variants return the default when it is absent or null. Wrong values are reported and
// a placeholder (0, false, "", the default for "_or") is returned.
class ConfigNode {
 public:
  // A root node over `document`; `source` names it in messages (usually the file name).
  ConfigNode(YAML::Node document, Diagnostics& diagnostics, std::string source = "<config>");

  // Whether `key` is present and not null. Counts as asking for `key` (it becomes allowed).
  bool has(const std::string& key) const;

  ConfigNode child(const std::string& key) const;  // required map (or any node)
  std::optional<ConfigNode> optional_child(const std::string& key) const;
  std::vector<ConfigNode> list(const std::string& key) const;  // required sequence
  std::vector<ConfigNode> list_or_empty(const std::string& key) const;
  std::vector<std::string> keys() const;  // map keys in file order; does not mark them read

  double quantity(const std::string& key, Dim dim, Range range = {}) const;  // required, SI
  double quantity_or(const std::string& key, Dim dim, double default_si, Range range = {}) const;
  std::optional<double> optional_quantity(const std::string& key, Dim dim, Range range = {}) const;
  std::vector<double> quantity_list(const std::string& key, Dim dim, Range range = {}) const;

  double number(const std::string& key, Range range = {}) const;  // dimensionless, required
  double number_or(const std::string& key, double default_value, Range range = {}) const;
  std::vector<double> number_list(const std::string& key, Range range = {}) const;

  long integer(const std::string& key, Range range = {}) const;
  long integer_or(const std::string& key, long default_value, Range range = {}) const;

  bool boolean(const std::string& key) const;  // true/false, yes/no, on/off
  bool boolean_or(const std::string& key, bool default_value) const;

  std::string string(const std::string& key) const;
  std::string string_or(const std::string& key, std::string default_value) const;

  // One of `allowed`; otherwise reports `must be one of "a", "b", got "c"`.
  std::string choice(const std::string& key, const std::vector<std::string>& allowed) const;
  std::string choice_or(const std::string& key, const std::vector<std::string>& allowed,
                        std::string default_value) const;

  // Exempts this node's direct keys from the unknown-key check (free-form maps).
  void accept_any_keys() const;

  // Reports every key of this node and of all registered descendants that was never asked for:
  //   "path.key: unknown key (allowed: a, b, c)"
  // Idempotent. Call once on the root after reading everything.
  void finish() const;

  const std::string& path() const;
  std::string path_of(const std::string& key) const;  // path() + "." + key
  Diagnostics& diagnostics() const { return *diagnostics_; }
  const std::string& source() const;
  const YAML::Node& raw() const;

 private:
  struct Record;
  ConfigNode(std::shared_ptr<Record> record, Diagnostics* diagnostics);
  std::optional<YAML::Node> lookup(const std::string& key, bool required) const;
  std::optional<std::string> scalar(const std::string& key, bool required,
                                    const std::string& expectation) const;
  ConfigNode register_child(const std::string& segment, const std::string& child_path,
                            const YAML::Node& node) const;
  long read_integer(const std::string& key, long default_value, Range range, bool required) const;
  bool read_boolean(const std::string& key, bool default_value, bool required) const;
  std::string read_choice(const std::string& key, const std::vector<std::string>& allowed,
                          std::string default_value, bool required) const;
  std::optional<double> checked_quantity(const std::string& key, Dim dim, Range range,
                                         bool required) const;

  std::shared_ptr<Record> record_;
  Diagnostics* diagnostics_;
};

// Reads and parses a YAML file. A missing/unreadable file or a YAML syntax error throws
// ConfigError ("scene.yaml:4:7: YAML syntax error: ..."); value problems go to `diagnostics`.
ConfigNode load_config_file(const std::string& file, Diagnostics& diagnostics);
// The same for text in memory; `name` stands for the file name in messages.
ConfigNode load_config_string(const std::string& text, const std::string& name,
                              Diagnostics& diagnostics);

}  // namespace demcal::io
