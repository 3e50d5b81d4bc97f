// The serial and thread backends, the local job runner they share with the MPI backend, and
// the choice of backend (executor.hpp).
#include "demcal/ens/executor.hpp"

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include "mpi_executor.hpp"

namespace demcal::ens {
namespace {

int positive_env(const char* name) {
  const char* env = std::getenv(name);
  if (!env) return 0;
  char* end = nullptr;
  const long v = std::strtol(env, &end, 10);
  // OpenMP allows a list ("4,2") for nested levels: its first entry is the outer level.
  return end != env && v > 0 && (*end == '\0' || *end == ',') ? static_cast<int>(v) : 0;
}

class LocalExecutor final : public Executor {
 public:
  LocalExecutor(Backend backend, int threads)
      : Executor(backend == Backend::serial ? 1 : threads), backend_(backend) {}

  std::vector<Bytes> run(const std::string& name, const std::vector<Bytes>& inputs) override {
    const JobFunction& f = kind(name);
    std::vector<const Bytes*> jobs;
    for (const auto& in : inputs) jobs.push_back(&in);
    std::vector<Bytes> results;
    std::vector<char> ok;
    run_local(f, jobs, results, ok, work_);
    for (std::size_t i = 0; i < ok.size(); ++i)
      if (!ok[i])
        throw std::runtime_error("job " + std::to_string(i) + " of \"" + name +
                                 "\" failed: " + results[i]);
    return results;
  }
  Backend backend() const override { return backend_; }
  std::vector<RankWork> work() const override { return {work_}; }

 private:
  Backend backend_;
  RankWork work_;
};

}  // namespace

const char* backend_name(Backend b) {
  switch (b) {
    case Backend::serial:
      return "serial";
    case Backend::threads:
      return "threads";
    case Backend::mpi:
      return "mpi";
  }
  return "?";
}

void Executor::add_kind(const std::string& name, JobFunction function) {
  kinds_[name] = std::move(function);
}

const JobFunction& Executor::kind(const std::string& name) const {
  const auto it = kinds_.find(name);
  if (it == kinds_.end()) throw std::runtime_error("executor: no job kind \"" + name + "\"");
  return it->second;
}

void Executor::run_local(const JobFunction& f, const std::vector<const Bytes*>& inputs,
                         std::vector<Bytes>& results, std::vector<char>& ok, RankWork& work) const {
  const std::size_t n = inputs.size();
  results.assign(n, Bytes());
  ok.assign(n, 0);
  if (n == 0) return;
  const std::size_t workers = std::min<std::size_t>(n, std::max(1, threads_));
  // Threads left over when there are fewer jobs than threads go to the jobs' own engines.
  const int job_threads = std::max(1, threads_ / static_cast<int>(workers));
  std::vector<double> seconds(n, 0.0);
  std::atomic<std::size_t> next{0};
  const auto loop = [&] {
    for (std::size_t i; (i = next++) < n;) {
      const auto t0 = std::chrono::steady_clock::now();
      try {
        results[i] = f(*inputs[i], job_threads);
        ok[i] = 1;
      } catch (const std::exception& e) {
        results[i] = e.what();
      } catch (...) {
        results[i] = "unknown exception";
      }
      seconds[i] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(loop);
  loop();
  for (auto& t : pool) t.join();
  work.jobs += static_cast<long>(n);
  for (double s : seconds) work.job_seconds += s;
}

int default_threads() {
  if (const int n = positive_env("OMP_NUM_THREADS")) return n;
  int cpus = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // Ranks on one node share its cores; mpirun's default binding to a socket would otherwise
  // give each of them all the socket's cores.
  if (const int local = positive_env("OMPI_COMM_WORLD_LOCAL_SIZE"))
    cpus = std::max(1, cpus / local);
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0)
    cpus = std::min(cpus, CPU_COUNT(&set));
  return cpus;
}

bool launched_by_mpi() {
  // OpenMPI's mpirun sets OMPI_COMM_WORLD_SIZE; PMIx and Slurm's PMI launchers set the others.
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

std::unique_ptr<Executor> make_executor(const ExecutorOptions& options) {
  const int threads = options.threads > 0 ? options.threads : default_threads();
  using Choice = ExecutorOptions::Choice;
  if (options.choice == Choice::serial) return std::make_unique<LocalExecutor>(Backend::serial, 1);
  if (options.choice == Choice::automatic && launched_by_mpi()) {
    if (mpi_available()) return make_mpi_executor(threads);
    const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
    if (size && std::atoi(size) > 1)
      throw std::runtime_error(
          "started by mpirun with several ranks, but this demcal was built without MPI "
          "(configure with -DDEMCAL_MPI=ON and libopenmpi-dev installed)");
  }
  return std::make_unique<LocalExecutor>(Backend::threads, threads);
}

}  // namespace demcal::ens
