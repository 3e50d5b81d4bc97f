// The executor behind demcal's ensembles: a list of independent jobs (serialised input ->
// serialised result) run serially, on threads of this process, or spread over MPI ranks, with
// the results returned in job order and bitwise the same whichever backend ran them. It knows
// nothing of DEM, triaxial tests or optimizers; callers encode their jobs with bytes.hpp.
//
// Under MPI the program is driven by rank 0 (the root) alone: it calls run(), writes every
// output, and the other ranks sit in serve() executing the jobs the root hands them. So every
// process registers the same job kinds, then:
//
//   auto executor = ens::make_executor({});       // MPI when launched by mpirun
//   executor->add_kind("exp.triaxial", run_one_test);
//   if (!executor->is_root()) { executor->serve(); return 0; }
//   ... the program, with executor->run("exp.triaxial", jobs) wherever it has an ensemble ...
//
// Jobs are handed out one at a time as threads free up (on every rank, the root's included),
// so long and short jobs balance; each finished job can be reported to the root at once
// (run's on_done), so a program can log it before the batch ends. The root's executor tells
// the workers to stop when it is destroyed (or at finish()), also when the root leaves by an
// exception, so a failing root never leaves ranks hanging.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "demcal/ens/bytes.hpp"

namespace demcal::ens {

// One job kind. `input` is the job's bytes; `threads` is how many threads the job may use
// itself (its engine's OpenMP threads): the rank's threads divided among its running jobs.
// The result must depend on `input` alone (not on `threads`, the rank or the call order) and
// the function must be safe to call from several threads at once. A job that throws makes
// run() throw on the root, naming the kind, the job and the message.
using JobFunction = std::function<Bytes(const Bytes& input, int threads)>;

// Called on the root for each job that finished without throwing, with its index and result,
// in completion order and never two at once. Where a program logs finished work, so that a
// run killed later loses nothing that finished. If it throws, no further job is started; the
// running ones finish and run() rethrows the exception.
using OnDone = std::function<void(std::size_t job, const Bytes& result)>;

enum class Backend { serial, threads, mpi };
const char* backend_name(Backend b);

struct ExecutorOptions {
  // Requested backend. `automatic`: MPI when the process was started by mpirun (and demcal
  // was built with DEMCAL_MPI), otherwise threads.
  enum class Choice { automatic, serial, threads } choice = Choice::automatic;
  // Threads per process (per rank under MPI); 0: default_threads().
  int threads = 0;
};

// Work done by one rank (process) so far: jobs run and the seconds spent inside them.
struct RankWork {
  int rank = 0;
  long jobs = 0;
  double job_seconds = 0;
};

class Executor {
 public:
  virtual ~Executor() = default;

  // Registers a job kind. Under MPI every rank must register the same names.
  void add_kind(const std::string& name, JobFunction function);
  bool has_kind(const std::string& name) const { return kinds_.count(name) > 0; }

  // Runs the function of `kind` on every input and returns the results in input order. On
  // the root only (under MPI the workers take part from serve()). Throws std::runtime_error
  // for an unknown kind, or after the batch for the failed job of lowest index.
  std::vector<Bytes> run(const std::string& kind, const std::vector<Bytes>& inputs,
                         const OnDone& on_done = {}) {
    return run_batch(kind, inputs, on_done);
  }

  // Whether this process drives the program: always, except on MPI ranks other than 0.
  virtual bool is_root() const { return true; }
  // On an MPI worker: executes the root's batches until the root finishes. Elsewhere: returns.
  virtual void serve() {}
  // On the root: releases the workers (idempotent; the destructor calls it).
  virtual void finish() {}

  virtual Backend backend() const = 0;
  virtual int ranks() const { return 1; }
  int threads() const { return threads_; }  // per rank
  // Work per rank since construction, on the root (rank order); one entry per rank.
  virtual std::vector<RankWork> work() const = 0;

 protected:
  explicit Executor(int threads) : threads_(threads) {}
  virtual std::vector<Bytes> run_batch(const std::string& kind, const std::vector<Bytes>& inputs,
                                       const OnDone& on_done) = 0;
  const JobFunction& kind(const std::string& name) const;
  // Threads for each job when `jobs` jobs share `threads` threads: the threads left over when
  // there are fewer jobs than threads go to the jobs' own engines.
  static int job_threads(int threads, std::size_t jobs);

 private:
  std::map<std::string, JobFunction> kinds_;
  int threads_;
};

// Threads per process when none are asked: OMP_NUM_THREADS when set to a positive integer;
// otherwise the node's cores divided by the MPI ranks on the node (OMPI_COMM_WORLD_LOCAL_SIZE,
// 1 without MPI), at most the CPUs of this process's affinity mask (which mpirun and srun
// narrow when they bind ranks to cores).
int default_threads();

// Whether this build has the MPI backend, and whether this process was started by mpirun
// (or another MPI launcher).
bool mpi_available();
bool launched_by_mpi();

// Makes the executor for this process. With Choice::automatic and launched_by_mpi(), it
// initialises MPI (once per process) and returns the MPI backend; MPI is finalised when that
// executor is destroyed. Throws std::runtime_error when mpirun started several processes but
// this build has no MPI (each would otherwise run the whole program and write the same files).
std::unique_ptr<Executor> make_executor(const ExecutorOptions& options);

}  // namespace demcal::ens
