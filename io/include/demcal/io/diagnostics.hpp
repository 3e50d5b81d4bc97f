#pragma once
// Collected config problems: each with the YAML path it concerns, reported all at once.
// ConfigNode fills a Diagnostics while parsing; throw_if_errors turns it into a ConfigError.
#include <stdexcept>
#include <string>
#include <vector>

namespace demcal::io {

struct Problem {
  std::string path;     // dotted YAML path, "materials.ball_ball.friction", "stages[2].rate"
  std::string message;  // one sentence, e.g. "must be > 0 Pa, got -3 MPa"
};

// Problems in the order they were found. Not thread-safe; one Diagnostics per parse.
class Diagnostics {
 public:
  void error(std::string path, std::string message);
  bool ok() const { return problems_.empty(); }
  const std::vector<Problem>& problems() const { return problems_; }
  // One line per problem, "path: message\n" ("(top level): message" for the empty path).
  std::string report() const;

 private:
  std::vector<Problem> problems_;
};

// A config that cannot be used. what() is the full report:
//   "3 problems in scene.yaml:\n  materials.ball_ball.friction: must be >= 0, got -1\n  ..."
// Load failures (missing file, YAML syntax) carry a single problem with an empty path and a
// what() like "scene.yaml:4:7: YAML syntax error: ...".
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& source, std::vector<Problem> problems);
  explicit ConfigError(const std::string& message);
  const std::vector<Problem>& problems() const { return problems_; }

 private:
  std::vector<Problem> problems_;
};

// Throws ConfigError naming `source` (usually the file name) if `diagnostics` holds problems.
void throw_if_errors(const Diagnostics& diagnostics, const std::string& source);

}  // namespace demcal::io
