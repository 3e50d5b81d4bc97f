// `triaxial`: runs the CTC test(s) of a scene and prints the summary table.
//   triaxial --scene configs/scenes/weng2013_groupB.yaml [--confining 0.8MPa]...
//            [--fidelity ci] [--seed 1] [--out DIR] [--cycles] [--stop-after-peak] [--quiet]
//            [--snapshots N]   (particle snapshots every N samples while shearing, with --out:
//                               DIR/<test>_snapshots.h5 + .xdmf for ParaView)
//            [--no-report]     (with --out, DIR/report/index.html + report.md with the plots
//                               are written at the end unless this is given; see `report`)
//            [--save-specimen FILE.h5]  (keep the generated specimen, written before the tests)
//            [--specimen FILE.h5]       (reuse one instead of generating; its specimen key must
//                                        be the scene's: same grading, fidelity, porosity, seed...)
// Exit codes (docs/exit_codes.md): 0 ok, 1 a test failed (unstable run), 2 bad input, 3 an
// output cannot be written (checked before the run, so no run is lost to it).
#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "demcal/exp/specimen.hpp"
#include "demcal/exp/specimen_file.hpp"
#include "demcal/exp/triaxial_output.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/config_node.hpp"
#include "demcal/io/exit_code.hpp"
#include "demcal/io/report_runner.hpp"
#include "demcal/io/units.hpp"

using namespace demcal;

namespace {
int usage(const std::string& why) {
  std::cerr
      << "triaxial: " << why << "\n"
      << "usage: triaxial --scene FILE [--confining P]... [--fidelity "
         "ci|calib|fast|standard|high|full] [--seed N] [--set PATH=VALUE]... [--out DIR] "
         "[--cycles] [--stop-after-peak] [--snapshots N] [--emit-target FILE.yaml] [--no-report] "
         "[--quiet] [--save-specimen FILE.h5 | --specimen FILE.h5]\n";
  return io::kExitBadInput;
}
}  // namespace

int main(int argc, char** argv) {
  std::cout << io::version_line("triaxial") << std::endl;
  std::string scene_file, out_dir, fidelity, emit_target, save_specimen, specimen_file;
  std::map<std::string, std::string> sets;  // --set PATH=VALUE scene overrides
  std::vector<double> pressures;
  long seed = -1;
  int snapshot_every = 0;
  bool cycles = false, stop_after_peak = false, quiet = false, make_report = true;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&](const char* name) -> std::string {
      if (k + 1 >= argc) throw std::runtime_error(std::string(name) + " needs a value");
      return argv[++k];
    };
    try {
      if (a == "--scene")
        scene_file = value("--scene");
      else if (a == "--out")
        out_dir = value("--out");
      else if (a == "--fidelity")
        fidelity = value("--fidelity");
      else if (a == "--seed")
        seed = std::stol(value("--seed"));
      else if (a == "--set") {
        const std::string kv = value("--set");
        const auto eq = kv.find('=');
        if (eq == std::string::npos || eq == 0)
          return usage("--set needs PATH=VALUE (e.g. materials.ball_ball.friction=0.6), got " + kv);
        sets[kv.substr(0, eq)] = kv.substr(eq + 1);
      } else if (a == "--emit-target")
        emit_target = value("--emit-target");
      else if (a == "--save-specimen")
        save_specimen = value("--save-specimen");
      else if (a == "--specimen")
        specimen_file = value("--specimen");
      else if (a == "--snapshots") {
        const std::string v = value("--snapshots");
        std::size_t used = 0;
        int n = -1;
        try {
          n = std::stoi(v, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != v.size() || n < 0) return usage("--snapshots: needs an integer >= 0, got " + v);
        snapshot_every = n;
      } else if (a == "--cycles")
        cycles = true;
      else if (a == "--stop-after-peak")
        stop_after_peak = true;
      else if (a == "--quiet")
        quiet = true;
      else if (a == "--no-report")
        make_report = false;
      else if (a == "--confining") {
        const std::string v = value("--confining");
        std::string why;
        auto p = io::parse_quantity(v, io::Dim::Pressure, &why);
        if (!p || *p <= 0) return usage("--confining: " + (p ? "must be > 0, got " + v : why));
        pressures.push_back(*p);
      } else {
        return usage("unknown argument " + a);
      }
    } catch (const std::exception& e) {
      return usage(e.what());
    }
  }
  if (scene_file.empty()) return usage("--scene is required");
  if (!save_specimen.empty() && !specimen_file.empty())
    return usage("--save-specimen and --specimen exclude each other (a read specimen is "
                 "already on disk)");
  if (snapshot_every > 0 && out_dir.empty())
    std::cerr << "triaxial: warning: --snapshots without --out: snapshots are not written\n";
  exp::Scene scene;
  try {
    std::map<std::string, std::string> overrides;
    overrides = sets;
    if (!fidelity.empty()) overrides["specimen.fidelity"] = fidelity;
    if (seed >= 0) overrides["numerics.seed"] = std::to_string(seed);
    scene = exp::load_scene(scene_file, overrides);
  } catch (const std::exception& e) {
    std::cerr << "triaxial: " << e.what() << "\n";
    return io::kExitBadInput;
  }
  // The output places are checked before hours of DEM, not after.
  try {
    if (!out_dir.empty()) io::ensure_directory(out_dir);
    for (const std::string& f : {emit_target, save_specimen}) {
      if (f.empty()) continue;
      const std::filesystem::path parent = std::filesystem::path(f).parent_path();
      io::ensure_directory(parent.empty() ? "." : parent.string());
    }
  } catch (const std::exception& e) {
    std::cerr << "triaxial: " << e.what() << "\n";
    return io::exit_code_for(e);
  }
  if (pressures.empty()) pressures = scene.protocol.confining_pressures;
  std::printf("scene %s, fidelity %s, seed %ld, %zu test(s)\n", scene.name.c_str(),
              scene.specimen.fidelity.name.c_str(), scene.numerics.seed, pressures.size());
  std::shared_ptr<const exp::Specimen> spec;
  if (!specimen_file.empty()) {
    try {
      // A file written before generation sorted its result gets the same order here (a
      // no-op for a newer file: the sort is idempotent).
      auto read = std::make_shared<exp::Specimen>(
          *exp::read_specimen_file(specimen_file, exp::specimen_key(scene)));
      exp::morton_sort_specimen(*read);
      spec = read;
    } catch (const std::exception& e) {
      std::cerr << "triaxial: --specimen: " << e.what() << "\n";
      return io::kExitBadInput;
    }
    std::printf("specimen read from %s (its generation took %.1f s)\n", specimen_file.c_str(),
                spec->wall_seconds);
  } else try {
    exp::GenerationProgress show;
    if (!quiet && isatty(2)) {
      const auto t0 = std::chrono::steady_clock::now();
      show = [t0](const exp::GenerationStatus& g) {
        const double el =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::fprintf(stderr,
                     "\r  generation %-12s step %7ld  rebuilds %6ld  unbalanced %.3g  %6.1f s   ",
                     g.phase.c_str(), g.steps, g.rebuilds, g.unbalanced_force_ratio, el);
        std::fflush(stderr);
      };
    }
    spec = exp::generate_specimen(scene, show);
    if (show) std::fprintf(stderr, "\n");
  } catch (const std::exception& e) {
    std::cerr << "triaxial: specimen generation failed: " << e.what() << "\n";
    return io::kExitRunFailed;
  }
  if (!save_specimen.empty()) {
    try {
      exp::write_specimen_file(save_specimen, *spec, exp::specimen_key(scene));
      std::printf("wrote specimen %s\n", save_specimen.c_str());
    } catch (const std::exception& e) {
      std::cerr << "triaxial: cannot write the specimen: " << e.what() << "\n";
      return io::kExitIoError;
    }
  }
  for (const std::string& w : spec->warnings) std::cerr << "warning: " << w << "\n";
  std::printf("specimen: %zu balls, porosity %.4f, d50 %.1f mm, %ld generation steps, %.1f s\n",
              spec->pos.size(), spec->porosity, 1e3 * spec->d50, spec->steps,
              spec->wall_seconds);
  std::vector<exp::TriaxialResult> results(pressures.size());
  const bool parallel = pressures.size() > 1;
  auto run_one = [&](std::size_t k) {
    exp::TriaxialRequest req;
    req.sigma_3 = pressures[k];
    req.cycles = cycles;
    req.stop_after_peak = stop_after_peak;
    req.snapshot_every = snapshot_every;
    req.progress = !quiet && !parallel && isatty(2);
    try {
      results[k] = exp::run_triaxial(scene, req, spec);
    } catch (const std::exception& e) {  // an exception must not leave the parallel region
      results[k].ok = false;
      results[k].failure = e.what();
      results[k].summary.sigma_3 = pressures[k];
    }
  };
  // One test runs outside any parallel region: inside one, even a team of one thread (an
  // `if (false)` region), each of the step's parallel regions is nested, and libgomp starts
  // fresh threads for every nested region instead of reusing its pool (measured on the
  // full level, 2 threads: 818 worker threads created in 40 s, libgomp 15 % of the samples).
  if (parallel) {
#pragma omp parallel for schedule(dynamic)
    for (std::size_t k = 0; k < pressures.size(); ++k) run_one(k);
  } else {
    for (std::size_t k = 0; k < pressures.size(); ++k) run_one(k);
  }
  std::cout << exp::summary_table(results);
  if (!out_dir.empty()) {
    try {
      exp::write_triaxial_results(out_dir, scene, results,
                                  io::make_provenance("triaxial", argc, argv));
      std::cout << "wrote " << out_dir << "/results.h5\n";
    } catch (const std::exception& e) {
      std::cerr << "triaxial: cannot write results: " << e.what() << "\n";
      return io::kExitIoError;
    }
  }
  if (!emit_target.empty()) {
    try {
      exp::write_synthetic_target(emit_target, scene, results);
      std::cout << "wrote synthetic target " << emit_target << "\n";
    } catch (const std::exception& e) {
      std::cerr << "triaxial: cannot write the target: " << e.what() << "\n";
      return io::kExitIoError;
    }
  }
  // After the results and the target: a missing python or matplotlib only warns.
  if (!out_dir.empty() && make_report) io::report_at_end("triaxial", out_dir);
  for (const auto& r : results)
    if (!r.ok) return io::kExitRunFailed;
  return io::kExitOk;
}
