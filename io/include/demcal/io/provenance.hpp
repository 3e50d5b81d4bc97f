#pragma once
// What produced a results file: program, build, libraries, command line, seed and input YAML.
// Every program prints version_line() and stores a Provenance in each HDF5 file it writes.
#include <string>

namespace demcal::io {

class H5Writer;
class H5Reader;

// "demcal <program> 0.1.0 (git abc123def456, Release, GNU 12.2.0)"
std::string version_line(const std::string& program);

struct Provenance {
  std::string program;
  std::string git_revision;
  std::string build_type;
  std::string compiler;
  std::string input_yaml;    // verbatim input document(s); the caller fills it
  std::string command_line;  // argv joined, arguments with spaces or quotes single-quoted
  long long seed = 0;        // the run's seed; the caller fills it
  // "yaml-cpp 0.7.0, HDF5 1.10.8"; callers append e.g. ", Eigen 3.4.0, Ceres 2.1.0".
  std::string library_versions;
  std::string started_utc;  // ISO 8601, "2024-05-01T12:00:00Z", when make_provenance ran
};

// Fills program, build fields, command_line, library_versions and started_utc.
Provenance make_provenance(const std::string& program, int argc, const char* const* argv);

// Writes the fields as attributes of `group` (created if needed; "" is the file root) and
// input_yaml as the text dataset group/input_yaml. Also an attribute "version_line".
void write_provenance(H5Writer& writer, const std::string& group, const Provenance& provenance);

// Reads back what write_provenance wrote.
Provenance read_provenance(const H5Reader& reader, const std::string& group);

}  // namespace demcal::io
