// `report`: the HTML page and Markdown twin of a run directory, with its summary tables and
// plots (a thin wrapper: io/report_runner runs `analyze` where needed and the python package
// scripts/demcal_plots, which draws with matplotlib).
//   report RUN_DIR [--out DIR] [--target FILE.yaml] [--no-analyze]
// RUN_DIR: a `triaxial --out` directory, an `analyze --out` directory, a `calibrate` run
// directory, a fidelity-study directory (fidelity.csv) or any directory of CSV tables.
// Exit codes: 0 written, 1 not written (the reason is printed), 2 bad arguments.
#include <filesystem>
#include <iostream>
#include <string>

#include "demcal/io/provenance.hpp"
#include "demcal/io/report_runner.hpp"

using namespace demcal;

namespace {
int usage(const std::string& why) {
  std::cerr << "report: " << why << "\n"
            << "usage: report RUN_DIR [--out DIR] [--target FILE.yaml] [--no-analyze]\n";
  return 2;
}
}  // namespace

int main(int argc, char** argv) {
  std::cout << io::version_line("report") << std::endl;
  std::string run_dir;
  io::ReportOptions options;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--out" || a == "--target") {
      if (k + 1 >= argc) return usage(a + " needs a value");
      (a == "--out" ? options.out_dir : options.target_file) = argv[++k];
    } else if (a == "--no-analyze") {
      options.analyze = false;
    } else if (a == "-h" || a == "--help") {
      return usage("help");
    } else if (a.starts_with("--") || !run_dir.empty()) {
      return usage("unexpected argument " + a);
    } else {
      run_dir = a;
    }
  }
  if (run_dir.empty()) return usage("RUN_DIR is required");
  if (!std::filesystem::is_directory(run_dir))
    return usage("RUN_DIR \"" + run_dir + "\" is not a directory");
  const io::ReportOutcome r = io::render_report(run_dir, options);
  if (!r.ok) {
    std::cerr << "report: not written: " << r.message << "\n";
    return 1;
  }
  std::cout << "report: " << r.message << "\n";
  return 0;
}
