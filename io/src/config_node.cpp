// ConfigNode: key lookup with read tracking, typed scalar conversion with unit and range checks,
// the unknown-key sweep, and loading YAML text into a root node.
#include "demcal/io/config_node.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>

namespace demcal::io {

struct ConfigNode::Record {
  YAML::Node node;
  std::string path;
  std::string source;
  std::vector<std::string> asked;  // in asking order, unique
  std::vector<std::pair<std::string, std::shared_ptr<Record>>> children;
  bool any_keys = false;
  bool finished = false;
  bool not_map_reported = false;

  void ask(const std::string& key) {
    if (std::find(asked.begin(), asked.end(), key) == asked.end()) asked.push_back(key);
  }
};

namespace {

std::string kind_of(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      return "\"" + n.Scalar() + "\"";
    default:
      return "nothing";
  }
}

std::string key_text(const YAML::Node& key) {
  return key.IsScalar() ? key.Scalar() : std::string("<complex key>");
}

std::string join(const std::vector<std::string>& items, const std::string& quote) {
  std::string out;
  for (const std::string& s : items) {
    if (!out.empty()) out += ", ";
    out += quote + s + quote;
  }
  return out;
}

std::string range_message(const Range& range, Dim dim, const std::string& text) {
  return "must be " + range.describe(dim) + ", got " + text;
}

std::optional<long> parse_integer(const std::string& text) {
  std::string_view t = text;
  while (!t.empty() && t.front() == ' ') t.remove_prefix(1);
  while (!t.empty() && t.back() == ' ') t.remove_suffix(1);
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  long v = 0;
  auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc{} || end != t.data() + t.size() || t.empty()) return std::nullopt;
  return v;
}

std::optional<bool> parse_boolean(const std::string& text) {
  static const std::vector<std::string> yes{"true", "True", "TRUE", "yes", "Yes",
                                            "YES",  "on",   "On",   "ON"};
  static const std::vector<std::string> no{"false", "False", "FALSE", "no", "No",
                                           "NO",    "off",   "Off",   "OFF"};
  if (std::find(yes.begin(), yes.end(), text) != yes.end()) return true;
  if (std::find(no.begin(), no.end(), text) != no.end()) return false;
  return std::nullopt;
}

}  // namespace

ConfigNode::ConfigNode(YAML::Node document, Diagnostics& diagnostics, std::string source)
    : record_(std::make_shared<Record>()), diagnostics_(&diagnostics) {
  record_->node = std::move(document);
  record_->source = std::move(source);
  const auto t = record_->node.Type();
  if (t != YAML::NodeType::Map && t != YAML::NodeType::Null && t != YAML::NodeType::Undefined) {
    diagnostics_->error("",
                        "expected a map of keys at the top level, got " + kind_of(record_->node));
    record_->not_map_reported = true;
  }
}

ConfigNode::ConfigNode(std::shared_ptr<Record> record, Diagnostics* diagnostics)
    : record_(std::move(record)), diagnostics_(diagnostics) {}

const std::string& ConfigNode::path() const {
  return record_->path;
}
const std::string& ConfigNode::source() const {
  return record_->source;
}
const YAML::Node& ConfigNode::raw() const {
  return record_->node;
}

std::string ConfigNode::path_of(const std::string& key) const {
  return record_->path.empty() ? key : record_->path + "." + key;
}

std::optional<YAML::Node> ConfigNode::lookup(const std::string& key, bool required) const {
  record_->ask(key);
  const YAML::Node& n = record_->node;
  if (!n.IsMap()) {
    if (n.IsDefined() && !n.IsNull() && !record_->not_map_reported) {
      diagnostics_->error(record_->path, "expected a map of keys, got " + kind_of(n));
      record_->not_map_reported = true;
    } else if (required && n.IsNull()) {
      // A null node (an empty file or "key:" with nothing) lacks its keys; an undefined node
      // stands for a missing child whose absence the parent already reported.
      diagnostics_->error(path_of(key), "missing required key");
    }
    return std::nullopt;
  }
  YAML::Node v = n[key];
  if (!v.IsDefined() || v.IsNull()) {
    if (required) diagnostics_->error(path_of(key), "missing required key");
    return std::nullopt;
  }
  return v;
}

std::optional<std::string> ConfigNode::scalar(const std::string& key, bool required,
                                              const std::string& expectation) const {
  auto v = lookup(key, required);
  if (!v) return std::nullopt;
  if (!v->IsScalar()) {
    diagnostics_->error(path_of(key), "expected " + expectation + ", got " + kind_of(*v));
    return std::nullopt;
  }
  return v->Scalar();
}

bool ConfigNode::has(const std::string& key) const {
  return lookup(key, false).has_value();
}

ConfigNode ConfigNode::register_child(const std::string& segment, const std::string& child_path,
                                      const YAML::Node& node) const {
  for (auto& [name, rec] : record_->children) {
    if (name == segment) return ConfigNode(rec, diagnostics_);
  }
  auto rec = std::make_shared<Record>();
  rec->node = node;
  rec->path = child_path;
  rec->source = record_->source;
  record_->children.emplace_back(segment, rec);
  return ConfigNode(rec, diagnostics_);
}

ConfigNode ConfigNode::child(const std::string& key) const {
  auto v = lookup(key, true);
  // A missing child still yields a node (over nothing) so reading can go on; its required
  // keys are not reported again because the parent already reported the missing key.
  return register_child(key, path_of(key), v ? *v : YAML::Node(YAML::NodeType::Undefined));
}

std::optional<ConfigNode> ConfigNode::optional_child(const std::string& key) const {
  auto v = lookup(key, false);
  if (!v) return std::nullopt;
  return register_child(key, path_of(key), *v);
}

std::vector<ConfigNode> ConfigNode::list_or_empty(const std::string& key) const {
  std::vector<ConfigNode> out;
  auto v = lookup(key, false);
  if (!v) return out;
  if (!v->IsSequence()) {
    diagnostics_->error(path_of(key), "expected a list, got " + kind_of(*v));
    return out;
  }
  const YAML::Node& seq = *v;
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const std::string segment = key + "[" + std::to_string(i) + "]";
    out.push_back(register_child(segment, path_of(segment), seq[i]));
  }
  return out;
}

std::vector<ConfigNode> ConfigNode::list(const std::string& key) const {
  if (!lookup(key, true)) return {};
  return list_or_empty(key);
}

std::vector<std::string> ConfigNode::keys() const {
  std::vector<std::string> out;
  if (!record_->node.IsMap()) return out;
  for (const auto& kv : record_->node) out.push_back(key_text(kv.first));
  return out;
}

std::optional<double> ConfigNode::checked_quantity(const std::string& key, Dim dim, Range range,
                                                   bool required) const {
  const std::string expectation = dim_name(dim) + " like \"" + example_for(dim) + "\"";
  auto text = scalar(key, required, expectation);
  if (!text) return std::nullopt;
  std::string why;
  auto v = parse_quantity(*text, dim, &why);
  if (!v) {
    diagnostics_->error(path_of(key), why);
    return std::nullopt;
  }
  if (!range.contains(*v)) {
    diagnostics_->error(path_of(key), range_message(range, dim, *text));
    return std::nullopt;
  }
  return v;
}

double ConfigNode::quantity(const std::string& key, Dim dim, Range range) const {
  return checked_quantity(key, dim, range, true).value_or(0.0);
}

double ConfigNode::quantity_or(const std::string& key, Dim dim, double default_si,
                               Range range) const {
  return checked_quantity(key, dim, range, false).value_or(default_si);
}

std::optional<double> ConfigNode::optional_quantity(const std::string& key, Dim dim,
                                                    Range range) const {
  return checked_quantity(key, dim, range, false);
}

std::vector<double> ConfigNode::quantity_list(const std::string& key, Dim dim, Range range) const {
  std::vector<double> out;
  auto v = lookup(key, true);
  if (!v) return out;
  if (!v->IsSequence()) {
    diagnostics_->error(path_of(key), "expected a list like [" + example_for(dim) + ", " +
                                          example_for(dim) + "], got " + kind_of(*v));
    return out;
  }
  const YAML::Node& seq = *v;
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const std::string item_path = path_of(key) + "[" + std::to_string(i) + "]";
    const YAML::Node item = seq[i];
    if (!item.IsScalar()) {
      diagnostics_->error(item_path, "expected " + dim_name(dim) + " like \"" + example_for(dim) +
                                         "\", got " + kind_of(item));
      continue;
    }
    std::string why;
    auto q = parse_quantity(item.Scalar(), dim, &why);
    if (!q) {
      diagnostics_->error(item_path, why);
    } else if (!range.contains(*q)) {
      diagnostics_->error(item_path, range_message(range, dim, item.Scalar()));
    } else {
      out.push_back(*q);
    }
  }
  return out;
}

double ConfigNode::number(const std::string& key, Range range) const {
  return checked_quantity(key, Dim::Dimensionless, range, true).value_or(0.0);
}

double ConfigNode::number_or(const std::string& key, double default_value, Range range) const {
  return checked_quantity(key, Dim::Dimensionless, range, false).value_or(default_value);
}

std::vector<double> ConfigNode::number_list(const std::string& key, Range range) const {
  return quantity_list(key, Dim::Dimensionless, range);
}

long ConfigNode::integer(const std::string& key, Range range) const {
  return read_integer(key, 0, range, true);
}

long ConfigNode::integer_or(const std::string& key, long default_value, Range range) const {
  return read_integer(key, default_value, range, false);
}

long ConfigNode::read_integer(const std::string& key, long default_value, Range range,
                              bool required) const {
  auto text = scalar(key, required, "an integer like \"42\"");
  if (!text) return default_value;
  auto v = parse_integer(*text);
  if (!v) {
    diagnostics_->error(path_of(key), "expected an integer like \"42\", got \"" + *text + "\"");
    return default_value;
  }
  if (!range.contains(static_cast<double>(*v))) {
    diagnostics_->error(path_of(key), range_message(range, Dim::Dimensionless, *text));
    return default_value;
  }
  return *v;
}

bool ConfigNode::boolean(const std::string& key) const {
  return read_boolean(key, false, true);
}

bool ConfigNode::boolean_or(const std::string& key, bool default_value) const {
  return read_boolean(key, default_value, false);
}

bool ConfigNode::read_boolean(const std::string& key, bool default_value, bool required) const {
  auto text = scalar(key, required, "true or false");
  if (!text) return default_value;
  auto v = parse_boolean(*text);
  if (!v) {
    diagnostics_->error(path_of(key), "expected true or false, got \"" + *text + "\"");
    return default_value;
  }
  return *v;
}

std::string ConfigNode::string(const std::string& key) const {
  return scalar(key, true, "a text value").value_or("");
}

std::string ConfigNode::string_or(const std::string& key, std::string default_value) const {
  return scalar(key, false, "a text value").value_or(std::move(default_value));
}

std::string ConfigNode::choice(const std::string& key,
                               const std::vector<std::string>& allowed) const {
  return read_choice(key, allowed, "", true);
}

std::string ConfigNode::choice_or(const std::string& key, const std::vector<std::string>& allowed,
                                  std::string default_value) const {
  return read_choice(key, allowed, std::move(default_value), false);
}

std::string ConfigNode::read_choice(const std::string& key, const std::vector<std::string>& allowed,
                                    std::string default_value, bool required) const {
  auto text = scalar(key, required, "one of " + join(allowed, "\""));
  if (!text) return default_value;
  if (std::find(allowed.begin(), allowed.end(), *text) == allowed.end()) {
    diagnostics_->error(path_of(key),
                        "must be one of " + join(allowed, "\"") + ", got \"" + *text + "\"");
    return default_value;
  }
  return *text;
}

void ConfigNode::accept_any_keys() const {
  record_->any_keys = true;
}

void ConfigNode::finish() const {
  Record& r = *record_;
  if (r.finished) return;
  r.finished = true;
  if (r.node.IsMap()) {
    std::vector<std::string> seen;
    for (const auto& kv : r.node) {
      const std::string key = key_text(kv.first);
      if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
        diagnostics_->error(path_of(key), "duplicate key");
        continue;
      }
      seen.push_back(key);
      if (r.any_keys) continue;
      if (std::find(r.asked.begin(), r.asked.end(), key) == r.asked.end()) {
        diagnostics_->error(path_of(key), r.asked.empty()
                                              ? std::string("unknown key (no keys expected here)")
                                              : "unknown key (allowed: " + join(r.asked, "") + ")");
      }
    }
  }
  for (auto& [name, rec] : r.children) ConfigNode(rec, diagnostics_).finish();
}

ConfigNode load_config_string(const std::string& text, const std::string& name,
                              Diagnostics& diagnostics) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    std::string where = name;
    if (!e.mark.is_null()) {
      where += ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1);
    }
    throw ConfigError(where + ": YAML syntax error: " + e.msg);
  }
  return ConfigNode(std::move(doc), diagnostics, name);
}

ConfigNode load_config_file(const std::string& file, Diagnostics& diagnostics) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw ConfigError("cannot open config file \"" + file + "\": " + std::strerror(errno));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    throw ConfigError("cannot read config file \"" + file + "\": " + std::strerror(errno));
  }
  return load_config_string(text.str(), file, diagnostics);
}

}  // namespace demcal::io
