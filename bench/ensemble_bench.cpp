// ensemble_bench: a mini-ensemble of triaxial tests through the executor, to time it serially,
// on threads or under `mpirun -np K` and see the work per rank. The ensemble: the group-B
// scene at ci fidelity (dense generation), stopped after the peak, at the paper's five
// confining pressures and two ball-ball frictions: 10 tests on two specimens (--quick: 4).
// Prints the wall time, each rank's runs and seconds in runs, q_f per test and a checksum of
// every result's series, which must be the same whatever ran it.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "demcal/exp/triaxial_jobs.hpp"

using namespace demcal;

namespace {

std::uint64_t fnv(std::uint64_t h, const std::vector<double>& v) {
  const auto* p = reinterpret_cast<const unsigned char*>(v.data());
  for (std::size_t i = 0; i < v.size() * sizeof(double); ++i) h = (h ^ p[i]) * 0x100000001b3ULL;
  return h;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  int threads = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") {
      quick = true;
    } else if (a == "--threads" && i + 1 < argc) {
      threads = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: ensemble_bench [--quick] [--threads N]  (or under mpirun)\n");
      return 2;
    }
  }
  try {
    auto executor = ens::make_executor({.threads = threads});
    exp::add_triaxial_jobs(*executor);
    if (!executor->is_root()) {
      executor->serve();
      return 0;
    }
    std::vector<exp::TriaxialJob> jobs;
    const std::vector<double> pressures =
        quick ? std::vector<double>{0.2e6, 0.8e6}
              : std::vector<double>{0.2e6, 0.4e6, 0.8e6, 1.3e6, 1.6e6};
    for (const char* mu : {"0.5", "0.6"})
      for (double s3 : pressures) {
        exp::TriaxialJob j;
        j.scene_file = DEMCAL_BENCH_CONFIG_DIR "/scenes/weng2013_groupB.yaml";
        j.overrides = {{"specimen.generation_friction", "0.01"},
                       {"materials.ball_ball.friction", mu},
                       {"specimen.porosity", std::string(mu) == "0.5" ? "0.2" : "0.21"}};
        j.fidelity = "ci";
        j.request.sigma_3 = s3;
        j.request.stop_after_peak = true;
        jobs.push_back(j);
      }
    const auto t0 = std::chrono::steady_clock::now();
    const auto results = exp::run_triaxial_jobs(*executor, jobs);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (std::size_t k = 0; k < results.size(); ++k) {
      const auto& r = results[k];
      std::printf("test %zu: mu %s sigma_3 %.1f MPa: %s q_f %.6f MPa, %ld steps\n", k,
                  jobs[k].overrides.at("materials.ball_ball.friction").c_str(),
                  jobs[k].request.sigma_3 / 1e6, r.ok ? "ok" : r.failure.c_str(),
                  r.summary.q_f / 1e6, r.summary.steps);
      h = fnv(fnv(fnv(h, r.series.eps_1), r.series.sigma_1), r.series.eps_v);
    }
    std::printf("executor %s: %d rank(s) x %d thread(s), %zu tests, wall %.2f s\n",
                ens::backend_name(executor->backend()), executor->ranks(), executor->threads(),
                jobs.size(), wall);
    for (const auto& w : executor->work())
      std::printf("rank %d: %ld runs, %.2f s in runs\n", w.rank, w.jobs, w.job_seconds);
    std::printf("checksum %016llx\n", static_cast<unsigned long long>(h));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ensemble_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
