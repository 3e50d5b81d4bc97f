// The serial and thread backends and the choice of backend (executor.hpp).
#include "demcal/ens/executor.hpp"

#include <sched.h>

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "job_runner.hpp"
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

// Serial and thread backends: the calling thread and threads - 1 more pull the next job
// index under a lock; on_done runs under the same lock, so never twice at once.
class LocalExecutor final : public Executor {
 public:
  LocalExecutor(Backend backend, int threads)
      : Executor(backend == Backend::serial ? 1 : threads), backend_(backend) {}

  Backend backend() const override { return backend_; }
  std::vector<RankWork> work() const override { return {work_}; }

 protected:
  std::vector<Bytes> run_batch(const std::string& name, const std::vector<Bytes>& inputs,
                               const OnDone& on_done) override {
    const JobFunction& f = kind(name);
    const std::size_t n = inputs.size();
    std::vector<Finished> done(n);
    std::mutex lock;
    std::size_t next = 0;
    std::exception_ptr callback_error;
    const int per_job = job_threads(threads(), n);
    const auto loop = [&] {
      for (;;) {
        std::size_t i;
        {
          std::lock_guard g(lock);
          if (callback_error || next >= n) return;
          i = next++;
        }
        Finished d = run_job(f, i, inputs[i], per_job);
        std::lock_guard g(lock);
        done[i] = std::move(d);
        ++work_.jobs;
        work_.job_seconds += done[i].seconds;
        if (done[i].ok && on_done && !callback_error) {
          try {
            on_done(i, done[i].result);
          } catch (...) {
            callback_error = std::current_exception();
          }
        }
      }
    };
    std::vector<std::thread> pool;
    const std::size_t workers = std::min<std::size_t>(n, std::max(1, threads()));
    for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(loop);
    if (n > 0) loop();
    for (auto& t : pool) t.join();
    if (callback_error) std::rethrow_exception(callback_error);
    std::vector<Bytes> results(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (!done[i].ok)
        throw std::runtime_error("job " + std::to_string(i) + " of \"" + name +
                                 "\" failed: " + done[i].result);
      results[i] = std::move(done[i].result);
    }
    return results;
  }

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

int Executor::job_threads(int threads, std::size_t jobs) {
  const std::size_t running = std::max<std::size_t>(1, std::min<std::size_t>(jobs, threads));
  return std::max(1, threads / static_cast<int>(running));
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
