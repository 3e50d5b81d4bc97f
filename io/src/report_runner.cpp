// Runs `analyze` and the demcal_plots python package as child processes (report_runner.hpp).
#include "demcal/io/report_runner.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <vector>

#ifndef DEMCAL_SCRIPTS_DIR
#define DEMCAL_SCRIPTS_DIR ""
#endif

extern char** environ;

namespace demcal::io {
namespace {

namespace fs = std::filesystem;

std::string env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::string(v) : fallback;
}

// Exit status of the child, -1 if it could not be started or did not exit normally.
int run(const std::vector<std::string>& argv, const std::vector<std::string>& extra_env,
        bool quiet_stdout) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // The child's environment: ours, with the variables of extra_env ("NAME=value") replaced.
  std::vector<std::string> env_store(extra_env);
  const auto overridden = [&](const std::string& kv) {
    const std::string key = kv.substr(0, kv.find('=') + 1);
    for (const auto& x : extra_env)
      if (x.compare(0, key.size(), key) == 0) return true;
    return false;
  };
  for (char** e = environ; *e; ++e)
    if (!overridden(*e)) env_store.emplace_back(*e);
  std::vector<char*> envp;
  for (auto& kv : env_store) envp.push_back(kv.data());
  envp.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet_stdout) posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0].c_str(), &actions, nullptr, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

std::string self_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

bool newer(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (!fs::exists(b, ec)) return true;
  return fs::last_write_time(a, ec) > fs::last_write_time(b, ec);
}

// analyze DIR/results.h5 --out DIR/analysis, when the analysis is missing or older.
std::string analyze_if_stale(const fs::path& dir, const std::string& analyze) {
  const fs::path results = dir / "results.h5";
  if (!fs::exists(results) || !newer(results, dir / "analysis" / "analysis.h5")) return "";
  if (access(analyze.c_str(), X_OK) != 0)
    return "no analysis (analyze not found at " + analyze + "); ";
  const int rc = run({analyze, results.string(), "--out", (dir / "analysis").string()}, {}, true);
  return rc == 0 ? "" : "analyze failed on " + results.string() + "; ";
}

}  // namespace

ReportOutcome render_report(const std::string& run_dir, const ReportOptions& options) {
  ReportOutcome out;
  try {
    const std::string python = env_or("DEMCAL_PYTHON", "/usr/bin/python3");
    const std::string scripts = env_or("DEMCAL_PLOTS_DIR", DEMCAL_SCRIPTS_DIR);
    const std::string analyze = env_or("DEMCAL_BIN_DIR", self_dir()) + "/analyze";
    if (access(python.c_str(), X_OK) != 0) {
      out.message = python +
                    " not found (install Debian python3-matplotlib python3-h5py "
                    "python3-yaml; scripts/setup_deps.sh does)";
      return out;
    }
    if (!fs::exists(fs::path(scripts) / "demcal_plots" / "__main__.py")) {
      out.message = "the demcal_plots package is not in \"" + scripts +
                    "\" (set DEMCAL_PLOTS_DIR to the source tree's scripts/)";
      return out;
    }
    std::string notes;
    if (options.analyze)
      for (const fs::path& d : {fs::path(run_dir), fs::path(run_dir) / "best"})
        notes += analyze_if_stale(d, analyze);
    std::vector<std::string> argv = {python, "-m", "demcal_plots", "report", run_dir};
    if (!options.out_dir.empty()) argv.insert(argv.end(), {"--out", options.out_dir});
    if (!options.target_file.empty()) argv.insert(argv.end(), {"--target", options.target_file});
    const std::string pythonpath = env_or("PYTHONPATH", "");
    const int rc = run(argv,
                       {"PYTHONPATH=" + scripts + (pythonpath.empty() ? "" : ":" + pythonpath),
                        "MPLBACKEND=Agg", "PYTHONDONTWRITEBYTECODE=1"},
                       true);
    const std::string page =
        (options.out_dir.empty() ? run_dir + "/report" : options.out_dir) + "/index.html";
    if (rc == 0) {
      out.ok = true;
      out.message = notes + "wrote " + page + " and report.md";
    } else if (rc == 4) {
      out.message = notes + "matplotlib, h5py or yaml is missing for " + python +
                    " (install Debian python3-matplotlib python3-h5py python3-yaml; "
                    "scripts/setup_deps.sh does)";
    } else {
      out.message = notes + "the report script failed (exit " + std::to_string(rc) +
                    "); its message is above";
    }
  } catch (const std::exception& e) {
    out.message = e.what();
  }
  return out;
}

bool report_at_end(const std::string& program, const std::string& run_dir) {
  const ReportOutcome r = render_report(run_dir);
  if (r.ok)
    std::cout << "report: " << r.message << std::endl;
  else
    std::cerr << program << ": warning: no report: " << r.message
              << " (the results are written; run `report " << run_dir << "` later)" << std::endl;
  return r.ok;
}

}  // namespace demcal::io
