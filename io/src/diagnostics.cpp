// Diagnostics collection and the ConfigError report format.
#include "demcal/io/diagnostics.hpp"

namespace demcal::io {
namespace {

std::string problem_line(const Problem& p) {
  return (p.path.empty() ? std::string("(top level)") : p.path) + ": " + p.message;
}

std::string format_report(const std::string& source, const std::vector<Problem>& problems) {
  std::string out = std::to_string(problems.size()) +
                    (problems.size() == 1 ? " problem in " : " problems in ") + source + ":";
  for (const Problem& p : problems) out += "\n  " + problem_line(p);
  return out;
}

}  // namespace

void Diagnostics::error(std::string path, std::string message) {
  problems_.push_back(Problem{std::move(path), std::move(message)});
}

std::string Diagnostics::report() const {
  std::string out;
  for (const Problem& p : problems_) out += problem_line(p) + "\n";
  return out;
}

ConfigError::ConfigError(const std::string& source, std::vector<Problem> problems)
    : std::runtime_error(format_report(source, problems)), problems_(std::move(problems)) {}

ConfigError::ConfigError(const std::string& message)
    : std::runtime_error(message), problems_{Problem{"", message}} {}

void throw_if_errors(const Diagnostics& diagnostics, const std::string& source) {
  if (!diagnostics.ok()) throw ConfigError(source, diagnostics.problems());
}

}  // namespace demcal::io
