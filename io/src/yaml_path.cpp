// Walking a YAML document along a dotted path for scalar overrides and look-ups.
#include "demcal/io/yaml_path.hpp"

#include <charconv>

#include "demcal/io/diagnostics.hpp"

namespace demcal::io {
namespace {

std::string available_keys(const YAML::Node& n) {
  if (n.IsMap()) {
    std::string out;
    for (const auto& kv : n) {
      if (!out.empty()) out += ", ";
      out += kv.first.IsScalar() ? kv.first.Scalar() : "<complex key>";
    }
    return "keys there: " + (out.empty() ? std::string("none") : out);
  }
  if (n.IsSequence()) return "a list of " + std::to_string(n.size()) + " items there";
  if (n.IsScalar()) return "a scalar there";
  return "nothing there";
}

// Follows `segments` from `root`; returns an invalid node and sets *error when a step fails.
YAML::Node walk(const YAML::Node& root, const std::string& path, std::string* error) {
  YAML::Node node = root;  // shares data; re-seated with reset(), never assigned
  std::string walked;
  for (const std::string& seg : split_yaml_path(path)) {
    const std::string where = walked.empty() ? "the top level" : "\"" + walked + "\"";
    YAML::Node next;
    if (seg.front() == '[') {
      std::size_t index = 0;
      std::from_chars(seg.data() + 1, seg.data() + seg.size() - 1, index);
      if (!node.IsSequence() || index >= node.size()) {
        *error = "no item " + seg + " in " + where + " (" + available_keys(node) + ")";
        return YAML::Node(YAML::NodeType::Undefined);
      }
      const YAML::Node& cnode = node;
      next.reset(cnode[index]);
      walked += seg;
    } else {
      const YAML::Node& cnode = node;
      if (!node.IsMap() || !cnode[seg].IsDefined()) {
        *error = "no key \"" + seg + "\" in " + where + " (" + available_keys(node) + ")";
        return YAML::Node(YAML::NodeType::Undefined);
      }
      next.reset(cnode[seg]);
      walked += (walked.empty() ? "" : ".") + seg;
    }
    node.reset(next);
  }
  return node;
}

// Writes `value` at segments[i..], adding the keys that are missing.
void put(YAML::Node node, const std::vector<std::string>& segments, std::size_t i,
         const std::string& value) {
  if (i + 1 == segments.size()) {
    node[segments[i]] = value;
    return;
  }
  put(node[segments[i]], segments, i + 1, value);
}

}  // namespace

void set_or_add_scalar_by_path(YAML::Node& root, const std::string& dotted_path,
                               const std::string& value) {
  if (has_path(root, dotted_path)) {
    set_scalar_by_path(root, dotted_path, value);
    return;
  }
  const std::vector<std::string> segments = split_yaml_path(dotted_path);
  for (const std::string& s : segments)
    if (s.starts_with("["))
      throw ConfigError("no value at \"" + dotted_path +
                        "\" to override (list items are not added)");
  put(root, segments, 0, value);
}

std::vector<std::string> split_yaml_path(const std::string& dotted_path) {
  std::vector<std::string> out;
  auto bad = [&](const std::string& why) {
    throw ConfigError("malformed config path \"" + dotted_path + "\": " + why);
  };
  std::size_t i = 0;
  const std::size_t n = dotted_path.size();
  if (n == 0) bad("empty");
  while (i < n) {
    if (dotted_path[i] == '[') {
      std::size_t close = dotted_path.find(']', i);
      if (close == std::string::npos) bad("unclosed '['");
      std::string digits = dotted_path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
        bad("list index must be a number, got [" + digits + "]");
      out.push_back("[" + digits + "]");
      i = close + 1;
      if (i < n && dotted_path[i] == '.') {
        ++i;
        if (i == n) bad("ends with '.'");
      }
    } else {
      std::size_t end = dotted_path.find_first_of(".[", i);
      if (end == std::string::npos) end = n;
      if (end == i) bad("empty key");
      out.push_back(dotted_path.substr(i, end - i));
      i = end;
      if (i < n && dotted_path[i] == '.') {
        ++i;
        if (i == n) bad("ends with '.'");
      }
    }
  }
  return out;
}

bool has_path(const YAML::Node& root, const std::string& dotted_path) {
  std::string error;
  return walk(root, dotted_path, &error).IsDefined();
}

std::string get_scalar_by_path(const YAML::Node& root, const std::string& dotted_path) {
  std::string error;
  YAML::Node node = walk(root, dotted_path, &error);
  if (!node.IsDefined()) throw ConfigError("config path \"" + dotted_path + "\": " + error);
  if (!node.IsScalar()) {
    throw ConfigError("config path \"" + dotted_path + "\" is not a scalar value");
  }
  return node.Scalar();
}

void set_scalar_by_path(YAML::Node& root, const std::string& dotted_path,
                        const std::string& value) {
  std::string error;
  YAML::Node node = walk(root, dotted_path, &error);
  if (!node.IsDefined()) {
    throw ConfigError("cannot override \"" + dotted_path + "\": " + error);
  }
  if (!node.IsScalar() && !node.IsNull()) {
    throw ConfigError("cannot override \"" + dotted_path + "\": it is a " +
                      (node.IsMap() ? "map" : "list") + ", not a scalar value");
  }
  node = value;  // node refers into root's data, so this edits the document in place
}

}  // namespace demcal::io
