// compare_logs A/log.h5 B/log.h5: exit 0 when two calibration logs (evaluation_log.hpp) hold
// the same evaluations bit for bit, 1 otherwise, printing every difference. Compared: every
// column of /evaluations (as bit patterns, so NaN equals NaN and -0 differs from +0), every
// text line, and the header. Not compared: the wall-clock columns (wall_seconds,
// test_wall_seconds_<j>), which differ between any two runs, and command_line, which names
// the --out directory. Used to check an MPI run against the serial run of the same command.
#include <cstdio>
#include <cstring>
#include <string>

#include "demcal/io/hdf5_file.hpp"

using demcal::io::H5Reader;

namespace {

int differences = 0;

void differ(const std::string& what) {
  std::printf("differs: %s\n", what.c_str());
  ++differences;
}

bool timing(const std::string& column) {
  return column == "wall_seconds" || column.rfind("test_wall_seconds_", 0) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: compare_logs A.h5 B.h5\n");
    return 2;
  }
  try {
    const H5Reader a(argv[1]), b(argv[2]);
    for (const char* key : {"version_line", "target", "parameter_paths"})
      if (a.read_attr_string("", key) != b.read_attr_string("", key)) differ(key);
    for (const char* key : {"n_parameters", "n_tests", "n_residuals"})
      if (a.read_attr_int("", key) != b.read_attr_int("", key)) differ(key);
    for (const char* name : {"residual_names", "input_yaml"})
      if (a.read_string("", name) != b.read_string("", name)) differ(name);

    const auto ta = a.read_table("", "evaluations"), tb = b.read_table("", "evaluations");
    if (ta.names != tb.names) differ("the columns of /evaluations");
    if (ta.rows() != tb.rows())
      differ("rows: " + std::to_string(ta.rows()) + " vs " + std::to_string(tb.rows()));
    long compared = 0;
    for (std::size_t c = 0; c < ta.names.size() && ta.names == tb.names; ++c) {
      if (timing(ta.names[c])) continue;
      for (std::size_t r = 0; r < ta.rows() && r < tb.rows(); ++r) {
        const double x = ta.columns[c][r], y = tb.columns[c][r];
        if (std::memcmp(&x, &y, sizeof x) != 0) {
          char buf[160];
          std::snprintf(buf, sizeof buf, "/evaluations %s row %zu: %.17g vs %.17g",
                        ta.names[c].c_str(), r, x, y);
          differ(buf);
        }
        ++compared;
      }
    }
    const auto texts = a.list("text");
    if (texts != b.list("text")) differ("the datasets of /text");
    for (const auto& t : texts)
      if (a.read_string("text", t) != b.read_string("text", t)) differ("/text/" + t);
    std::printf(
        "compare_logs: %zu evaluations, %ld values and %zu text datasets compared, %d "
        "differences\n",
        ta.rows(), compared, texts.size(), differences);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "compare_logs: %s\n", e.what());
    return 2;
  }
  return differences ? 1 : 0;
}
