// calibrate: fits scene parameters to a target (DESIGN.md §8). Reads a calibration config,
// runs the optimizer strategy on the DEM (or the analytic fake model), logs every evaluation
// to <out>/log.h5 (resuming from it), and writes summary.yaml and report.md; then, unless
// --no-report, reruns the fitted point with cycles into <out>/best and writes the plotted
// report <out>/report/index.html (io/report_runner; a missing matplotlib only warns).

// Under mpirun the runs of each batch are spread over the ranks; rank 0 alone runs the
// optimizer and writes.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>

#include "demcal/cal/best_point_run.hpp"
#include "demcal/cal/calibration.hpp"
#include "demcal/cal/dem_model.hpp"
#include "demcal/cal/fake_model.hpp"
#include "demcal/cal/report.hpp"
#include "demcal/cal/target.hpp"
#include "demcal/ens/executor.hpp"
#include "demcal/exp/scene.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/diagnostics.hpp"
#include "demcal/io/exit_code.hpp"
#include "demcal/io/io_error.hpp"
#include "demcal/io/provenance.hpp"
#include "demcal/io/report_runner.hpp"

namespace fs = std::filesystem;
using namespace demcal;

namespace {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* kUsage =
    "usage: calibrate --target NAME [--config FILE] [--fidelity ci|calib|fast|standard|high|full]\n"
    "                 [--seed N] [--out DIR] [--budget N] [--wall-time SECONDS]\n"
    "                 [--optimizer ceres|bobyqa|sbplx|crs2|direct_l] [--model dem|fake]\n"
    "                 [--threads N] [--refine-at LEVEL] [--quiet] [--check] [--no-report]\n"
    "  --check: exit 4 unless fitted phi is within 1.0 deg and c within 0.02 MPa of the\n"
    "  target's envelope (the CI calibration check).\n"
    "  --config defaults to configs/calibrations/<target>.yaml; --out to "
    "runs/<target>-<fidelity>.\n"
    "  Rerun the same command with the same --out to resume: finished evaluations are reused.\n"
    "  --refine-at LEVEL: after the fit, correct it at a larger level (standard, say) by up to\n"
    "  3 Gauss-Newton steps with the fit's Jacobian on that level's residuals (the config's\n"
    "  `refine:` sets the steps); one triaxial set at LEVEL to start, one or two a step.\n"
    "  --no-report: skip the rerun of the fitted point with cycles (<out>/best) and the plotted\n"
    "  report (<out>/report/index.html, report.md); `report <out>` makes it later.\n"
    "  Exit codes: 0 ok, 1 no evaluation succeeded, 2 bad input, 3 an output cannot be written,\n"
    "  4 --check failed (docs/exit_codes.md).\n"
    "  --threads: threads per process (per MPI rank); default OMP_NUM_THREADS, else the CPUs\n"
    "  the process may use. Under `mpirun -np K` the DEM runs are spread over K ranks.\n";

std::string join_names(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::string choose(const std::string& flag, const std::string& value,
                   const std::vector<std::string>& allowed) {
  for (const auto& a : allowed)
    if (a == value) return value;
  throw UsageError(flag + ": \"" + value + "\" is not allowed (allowed: " + join_names(allowed) +
                   ")");
}

long to_long(const std::string& flag, const std::string& value, long min) {
  try {
    std::size_t used = 0;
    const long v = std::stol(value, &used);
    if (used == value.size() && v >= min) return v;
  } catch (const std::exception&) {
  }
  throw UsageError(flag + ": expected an integer >= " + std::to_string(min) + ", got \"" + value +
                   "\"");
}

std::string point_text(const cal::ParameterSpace& space, const cal::Point& x) {
  std::string s;
  for (std::size_t i = 0; i < x.size(); ++i)
    s += (i ? ", " : "") + space[i].name + "=" + io::format_quantity(x[i], space[i].dim);
  return s;
}

// Temp files (io::temp_path's names) that a killed run left in `dir` and the folders calibrate
// writes below it (the report's figures and page, the fitted point's rerun): their writer is
// gone, and the complete file under NAME is the previous one. Removing them keeps a resumed
// --out clean. A writer still alive (a killed run's report child, which can outlive it) keeps
// its files.
void remove_stale_temp_files(const std::string& dir) {
  const fs::path d(dir);
  for (const std::string& path : io::remove_stale_temp_files(
           {d.string(), (d / "report").string(), (d / "best").string(),
            (d / "best" / "report").string()}))
    std::cout << "removed " << path << " (left by an interrupted run)\n";
}

int run(int argc, char** argv, ens::Executor& executor) {
  std::cout << io::version_line("calibrate") << std::endl;
  std::map<std::string, std::string> args;
  bool quiet = false;
  bool check = false;
  bool make_report = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return io::kExitOk;
    }
    if (a == "--check") {
      check = true;
      continue;
    }
    if (a == "--quiet") {
      quiet = true;
      continue;
    }
    if (a == "--no-report") {
      make_report = false;
      continue;
    }
    static const std::vector<std::string> flags{"--target",    "--config", "--fidelity",  "--seed",
                                                "--out",       "--budget", "--optimizer", "--model",
                                                "--wall-time", "--threads", "--refine-at"};
    if (std::find(flags.begin(), flags.end(), a) == flags.end())
      throw UsageError("unknown option \"" + a + "\" (allowed: " + join_names(flags) +
                       ", --quiet, --check, --no-report, --help)");
    if (i + 1 >= argc) throw UsageError(a + " needs a value");
    args[a] = argv[++i];
  }
  const std::string root = cal::config_root();
  if (!args.count("--target") && !args.count("--config"))
    throw UsageError(
        "--target is required (known targets: " + join_names(cal::known_targets(root)) + ")");

  std::string config_file = args.count("--config") ? args["--config"] : "";
  if (config_file.empty()) {
    const std::string target = args["--target"];
    cal::resolve_target(target, root);  // an unknown target lists the known ones
    config_file = root + "/calibrations/" + target + ".yaml";
    if (!fs::exists(config_file))
      throw UsageError("no calibration config for target \"" + target + "\" (looked for " +
                       config_file + "); pass one with --config");
  }
  cal::CalibrationConfig config = cal::load_calibration_config(config_file, root);
  if (args.count("--target")) config.target = args["--target"];
  if (args.count("--fidelity"))
    config.fidelity = choose("--fidelity", args["--fidelity"], exp::fidelity_names());
  if (args.count("--seed")) config.seeds = {to_long("--seed", args["--seed"], 0)};
  if (args.count("--budget")) config.max_evaluations = to_long("--budget", args["--budget"], 1);
  if (args.count("--wall-time"))
    config.max_wall_seconds = double(to_long("--wall-time", args["--wall-time"], 1));
  if (args.count("--optimizer")) {
    config.optimizer.method = choose("--optimizer", args["--optimizer"], cal::optimizer_methods());
    config.optimizer.global_stage = "none";
  }
  if (args.count("--model")) config.model = choose("--model", args["--model"], {"dem", "fake"});
  if (args.count("--refine-at"))
    config.refine_fidelity = choose("--refine-at", args["--refine-at"], exp::fidelity_names());
  if (!config.refine_fidelity.empty() &&
      !cal::larger_level(config.refine_fidelity, config.fidelity))
    throw UsageError("the refine level " + config.refine_fidelity +
                     " (--refine-at or the config's refine.fidelity) must be larger than the "
                     "calibration's fidelity " + config.fidelity + " (levels from small to " +
                     "large: " + join_names(exp::fidelity_names()) + ")");

  const cal::Target target = cal::load_target_file(cal::resolve_target(config.target, root));
  const std::string out =
      args.count("--out") ? args["--out"] : "runs/" + target.name + "-" + config.fidelity;
  io::ensure_directory(out);
  remove_stale_temp_files(out);

  cal::BatchModel model;
  if (config.model == "fake") {
    model = cal::make_fake_model(
        {.noise = config.fake_noise, .failure = {}, .delay_seconds = config.fake_delay}, executor);
  } else {
    model = cal::make_dem_model({.scene_file = config.scene_file}, executor);
  }

  cal::ObjectiveOptions oo;
  oo.fidelity = config.fidelity;
  oo.seed = config.seeds.front();
  oo.penalty = config.penalty;
  oo.max_evaluations = config.max_evaluations;
  oo.max_wall_seconds = config.max_wall_seconds;
  oo.fixed = config.fixed;
  cal::Objective objective(config.space, target, config.weights, model, oo);

  std::string command_line;
  for (int i = 0; i < argc; ++i) {
    if (i) command_line += ' ';
    command_line += argv[i];
  }
  cal::LogHeader header;
  header.target = target.name;
  for (const auto& p : config.space.parameters()) header.parameter_paths.push_back(p.path);
  header.residual_names = objective.residual_names();
  header.n_tests = target.tests.size();
  header.version_line = io::version_line("calibrate");
  header.input_yaml = config.source_yaml + "\n---\n" + target.source_yaml;
  if (config.model == "dem") header.scene_yaml = io::read_text_file(config.scene_file);
  header.command_line = command_line;
  const std::string log_path = out + "/log.h5";
  auto log = std::make_shared<cal::EvaluationLog>(log_path, header);
  // A log from another build or other inputs holds evaluations that need not hold now: it is
  // kept under a new name, and the run starts afresh. Otherwise the run resumes from it.
  const std::string why =
      fs::exists(log_path) ? cal::log_resume_mismatch(log_path, header) : std::string();
  if (!why.empty()) {
    std::string aside;
    for (int k = 1; aside.empty() || fs::exists(aside); ++k)
      aside = out + "/log.old-" + std::to_string(k) + ".h5";
    std::error_code ec;
    fs::rename(log_path, aside, ec);
    if (ec)
      throw io::IoError("cannot move the earlier log " + log_path + " aside to " + aside + ": " +
                        ec.message());
    std::cout << "not resuming from " << log_path << ": it was " << why << "; moved it to "
              << aside << " and starting afresh" << std::endl;
  } else if (fs::exists(log_path)) {
    const auto previous = cal::read_evaluation_log(log_path, header);
    log->append(previous);
    objective.prefill(previous);
    std::cout << "resuming from " << log_path << ": " << previous.size()
              << " finished evaluations reused" << std::endl;
  }
  objective.set_log(log);
  objective.set_observer([&](const cal::Evaluation& e, bool cached) {
    if (quiet) return;
    const cal::Evaluation* best = objective.best();
    std::printf("eval %ld/%ld %s%s | %s | objective %.6g | best %.6g | %.0f s left%s%s\n",
                objective.points_asked(), config.max_evaluations, e.stage.c_str(),
                cached ? " (cached)" : "", point_text(objective.space(), e.x).c_str(), e.objective,
                best ? best->objective : NAN, objective.seconds_left(),
                e.ok ? "" : " | FAILED: ", e.ok ? "" : e.failure.c_str());
    std::fflush(stdout);
  });

  std::cout << "calibrating " << config.name << " against " << target.name << " (" << config.model
            << " model, fidelity " << config.fidelity << ", " << config.space.size()
            << " free parameters, budget " << config.max_evaluations << " evaluations) -> " << out
            << std::endl;
  std::cout << "executor: " << ens::backend_name(executor.backend()) << ", " << executor.ranks()
            << " rank(s) x " << executor.threads() << " thread(s)" << std::endl;
  cal::CalibrationResult result = cal::run_calibration(objective, config);
  result.fidelity_warning = cal::best_point_fidelity_warning(config, objective, result);
  if (!quiet)
    for (const ens::RankWork& w : executor.work())
      std::printf("rank %d: %ld runs, %.1f s in runs\n", w.rank, w.jobs, w.job_seconds);
  cal::write_calibration_outputs(out, result, objective, config, header.version_line, command_line);
  if (!result.ok) {
    std::cerr << "calibrate: no evaluation succeeded; see " << out << "/report.md" << std::endl;
    return io::kExitRunFailed;
  }
  constexpr double deg = 180.0 / 3.141592653589793;
  std::printf("best objective %.6g after %ld evaluations (%ld DEM runs, %.1f s)\n",
              result.best.objective, objective.points_asked(), objective.dem_runs(),
              result.wall_seconds);
  for (std::size_t i = 0; i < result.parameters.size(); ++i) {
    const auto& p = result.parameters[i];
    const io::Dim dim = objective.space()[i].dim;
    std::printf("  %-16s %s +- %s%s\n", p.name.c_str(), io::format_quantity(p.value, dim).c_str(),
                std::isfinite(p.std_error) ? io::format_quantity(p.std_error, dim).c_str() : "n/a",
                p.identifiable ? "" : "  (not identifiable)");
  }
  std::printf("  phi %.2f deg (target %.2f), c %s (target %s)\n", result.best.macro.phi * deg,
              target.phi ? target.phi->value * deg : NAN,
              io::format_quantity(result.best.macro.c, io::Dim::Pressure).c_str(),
              target.c ? io::format_quantity(target.c->value, io::Dim::Pressure).c_str() : "-");
  if (!result.fidelity_warning.empty())
    std::cerr << "calibrate: warning: " << result.fidelity_warning << std::endl;
  const cal::RefineResult& rf = result.refine;
  if (!rf.fidelity.empty()) {
    std::printf("refined at %s (%d evaluations; %s):\n", rf.fidelity.c_str(), rf.evaluations,
                rf.message.c_str());
    if (rf.ok) {
      for (std::size_t i = 0; i < rf.parameters.size(); ++i)
        std::printf("  %-16s %s\n", rf.parameters[i].name.c_str(),
                    io::format_quantity(rf.parameters[i].value, objective.space()[i].dim).c_str());
      std::printf("  phi %.2f deg, c %s at %s (the fit there: %.2f deg, %s); objective %.6g "
                  "(the fit there: %.6g)\n",
                  rf.best.macro.phi * deg,
                  io::format_quantity(rf.best.macro.c, io::Dim::Pressure).c_str(),
                  rf.fidelity.c_str(), rf.start.macro.phi * deg,
                  io::format_quantity(rf.start.macro.c, io::Dim::Pressure).c_str(),
                  rf.best.objective, rf.start.objective);
    }
  }
  std::cout << "wrote " << out << "/log.h5, summary.yaml, report.md" << std::endl;
  if (make_report) {
    if (config.model == "dem") {
      try {
        io::Provenance prov = io::make_provenance("calibrate", argc, argv);
        std::cout << "rerunning the fitted point with cycles to the final strain -> " << out
                  << "/best" << std::endl;
        std::cout << cal::write_best_point_run(out + "/best", config, objective, result, prov,
                                               executor);
      } catch (const std::exception& e) {
        std::cerr << "calibrate: warning: the rerun of the fitted point failed: " << e.what()
                  << std::endl;
      }
    }
    io::report_at_end("calibrate", out);
  }
  if (check) {
    const bool phi_ok =
        target.phi && std::abs(result.best.macro.phi - target.phi->value) * deg <= 1.0;
    const bool c_ok = target.c && std::abs(result.best.macro.c - target.c->value) <= 0.02e6;
    std::printf("check: phi %s, c %s\n", phi_ok ? "ok" : "FAILED", c_ok ? "ok" : "FAILED");
    if (!phi_ok || !c_ok) return io::kExitCheckFailed;
  }
  return io::kExitOk;
}

// Threads per process from --threads, read before anything else so that MPI workers, which
// parse nothing more, use the same count as the root.
int threads_flag(int argc, char** argv) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--threads")
      return static_cast<int>(to_long("--threads", argv[i + 1], 1));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    // Workers of an MPI run only serve the root's batches: the root parses, validates, runs
    // the optimizer and writes every file (and releases the workers however it ends).
    auto executor = ens::make_executor({.threads = threads_flag(argc, argv)});
    cal::add_dem_jobs(*executor);
    cal::add_fake_jobs(*executor);
    if (!executor->is_root()) {
      executor->serve();
      return 0;
    }
    return run(argc, argv, *executor);
  } catch (const UsageError& e) {
    std::cerr << "calibrate: " << e.what() << "\n" << kUsage;
    return io::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "calibrate: " << e.what() << std::endl;
    return io::exit_code_for(e);
  }
}
