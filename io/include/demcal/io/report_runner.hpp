#pragma once
// The report of a run directory (HTML page + Markdown twin with tables and plots), made by the
// python package scripts/demcal_plots (matplotlib) in a child process. This file only finds
// the interpreter, the package and the `analyze` program and runs them; the drawing is theirs.
// Programs call render_report() at their end; a missing python or matplotlib gives a warning,
// never a failed run.
#include <string>

namespace demcal::io {

struct ReportOptions {
  std::string out_dir;      // empty: RUN_DIR/report
  std::string target_file;  // empty: the run's own target (calibration) or its scene's
  bool analyze = true;      // run `analyze` on results.h5 (and best/results.h5) when stale
};

struct ReportOutcome {
  bool ok = false;
  std::string message;  // what was written, or why not (names the missing package)
};

// Writes the report of `run_dir` (a triaxial, analyze, calibrate or study output directory).
// Looks up, in order: the interpreter in $DEMCAL_PYTHON or /usr/bin/python3; the package in
// $DEMCAL_PLOTS_DIR or the source tree's scripts/; `analyze` in $DEMCAL_BIN_DIR or beside the
// running program. Never throws; the python's own messages go to stderr.
ReportOutcome render_report(const std::string& run_dir, const ReportOptions& options = {});

// render_report() with the standard message on stdout/stderr for the end of a program:
// "report: wrote ..." or "<program>: warning: no report: <why>". Returns outcome.ok.
bool report_at_end(const std::string& program, const std::string& run_dir);

}  // namespace demcal::io
