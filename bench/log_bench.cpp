// log_bench: the cost of flushing the calibration log, which calibrate rewrites whole (temp
// file, fsync, rename) after every evaluation. Prints the time of the last append at several
// log sizes, with a layout like a calibration's (3 parameters, 5 tests, 10 residuals).
//   log_bench [DIR]   (default: a directory under /tmp)
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "demcal/cal/evaluation_log.hpp"

using namespace demcal::cal;

int main(int argc, char** argv) {
  const std::string dir =
      argc > 1 ? argv[1] : (std::filesystem::temp_directory_path() / "demcal_log_bench").string();
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/log.h5";
  LogHeader h;
  h.target = "bench";
  h.parameter_paths = {"materials.ball_ball.friction", "materials.ball_ball.bond.effective_modulus",
                       "specimen.porosity"};
  // Not "r" + std::to_string(k): GCC 12 warns on it with a false -Wrestrict (GCC bug 105651).
  for (int k = 0; k < 10; ++k) h.residual_names.push_back(std::string("r").append(std::to_string(k)));
  h.n_tests = 5;
  h.input_yaml = std::string(3000, '#');  // about the size of a config plus its target
  for (int n : {10, 100, 300, 1000}) {
    std::filesystem::remove(path);
    EvaluationLog log(path, h);
    Evaluation e;
    e.x = {0.5, 0.35e6, 0.2};
    e.fidelity = "ci";
    e.residuals.assign(10, 1.0);
    e.macro.tests.resize(5);
    e.stage = "ceres";
    double last = 0, total = 0;
    for (int k = 0; k < n; ++k) {
      e.index = k;
      e.x[0] = 0.1 + 1e-3 * k;
      const auto t0 = std::chrono::steady_clock::now();
      log.append({e});
      last = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      total += last;
    }
    std::printf("log of %4d evaluations: last append %.1f ms, all appends %.2f s, file %.0f kB\n",
                n, 1e3 * last, total, static_cast<double>(std::filesystem::file_size(path)) / 1e3);
  }
  std::filesystem::remove_all(dir);
  return 0;
}
