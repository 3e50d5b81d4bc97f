// Version line, provenance collection from the build and the libraries, and its HDF5 form.
#include "demcal/io/provenance.hpp"

#include <hdf5.h>

#include <ctime>

#include "demcal/io/build_info.hpp"
#include "demcal/io/hdf5_file.hpp"

#ifndef DEMCAL_YAML_CPP_VERSION
#define DEMCAL_YAML_CPP_VERSION ""
#endif

namespace demcal::io {
namespace {

std::string quote_argument(const std::string& arg) {
  if (!arg.empty() && arg.find_first_of(" \t\n'\"\\$`*?") == std::string::npos) return arg;
  std::string out = "'";
  for (char c : arg) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

std::string library_versions() {
  const std::string yaml = DEMCAL_YAML_CPP_VERSION;
  std::string out = yaml.empty() ? "yaml-cpp (Debian)" : "yaml-cpp " + yaml;
  unsigned major = 0, minor = 0, release = 0;
  H5get_libversion(&major, &minor, &release);
  out += ", HDF5 " + std::to_string(major) + "." + std::to_string(minor) + "." +
         std::to_string(release);
  return out;
}

std::string utc_now() {
  std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

std::string version_line(const std::string& program) {
  return "demcal " + program + " " + build_info::version + " (git " + build_info::git_revision +
         ", " + build_info::build_type + ", " + build_info::compiler + ")";
}

Provenance make_provenance(const std::string& program, int argc, const char* const* argv) {
  Provenance p;
  p.program = program;
  p.git_revision = build_info::git_revision;
  p.build_type = build_info::build_type;
  p.compiler = build_info::compiler;
  for (int i = 0; i < argc; ++i) {
    if (i > 0) p.command_line += " ";
    p.command_line += quote_argument(argv[i] ? argv[i] : "");
  }
  p.library_versions = library_versions();
  p.started_utc = utc_now();
  return p;
}

void write_provenance(H5Writer& writer, const std::string& group, const Provenance& p) {
  writer.write_attr(group, "program", p.program);
  writer.write_attr(group, "version_line", version_line(p.program));
  writer.write_attr(group, "git_revision", p.git_revision);
  writer.write_attr(group, "build_type", p.build_type);
  writer.write_attr(group, "compiler", p.compiler);
  writer.write_attr(group, "command_line", p.command_line);
  writer.write_attr(group, "seed", p.seed);
  writer.write_attr(group, "library_versions", p.library_versions);
  writer.write_attr(group, "started_utc", p.started_utc);
  writer.write_string(group, "input_yaml", p.input_yaml);
}

Provenance read_provenance(const H5Reader& reader, const std::string& group) {
  Provenance p;
  p.program = reader.read_attr_string(group, "program");
  p.git_revision = reader.read_attr_string(group, "git_revision");
  p.build_type = reader.read_attr_string(group, "build_type");
  p.compiler = reader.read_attr_string(group, "compiler");
  p.command_line = reader.read_attr_string(group, "command_line");
  p.seed = reader.read_attr_int(group, "seed");
  p.library_versions = reader.read_attr_string(group, "library_versions");
  p.started_utc = reader.read_attr_string(group, "started_utc");
  p.input_yaml = reader.read_string(group, "input_yaml");
  return p;
}

}  // namespace demcal::io
