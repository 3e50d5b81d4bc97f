// Independent jobs run several at once with their results returned in job order: the seam
// behind which an MPI executor can stand (every rank builds the same job list and runs its
// share; results are text so they can cross ranks). The thread executor here runs jobs on
// `parallel` worker threads; each job should itself be serial (numerics.threads = 1).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace demcal::exp {

// A job computes one result, serialised as text. It must not throw for a failed simulation
// (a failure is data: encode it in the result); an exception stops the executor and is
// rethrown from run_jobs after the running jobs finish.
using Job = std::function<std::string()>;

struct ExecutorOptions {
  int parallel = 1;  // jobs at once (>= 1)
  // Called once per finished job, in completion order, never concurrently (under a lock):
  // logging and progress go here.
  std::function<void(std::size_t job, const std::string& result)> on_done;
};

// results[k] = jobs[k](), whatever the order the jobs ran in.
std::vector<std::string> run_jobs(const std::vector<Job>& jobs, const ExecutorOptions& options);

}  // namespace demcal::exp
