// The thread executor: workers pull the next job index from an atomic counter.
#include "demcal/exp/job_executor.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace demcal::exp {

std::vector<std::string> run_jobs(const std::vector<Job>& jobs, const ExecutorOptions& options) {
  std::vector<std::string> results(jobs.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex lock;
  std::exception_ptr error;
  auto worker = [&] {
    while (!stop) {
      const std::size_t k = next++;
      if (k >= jobs.size()) return;
      try {
        std::string r = jobs[k]();
        std::lock_guard<std::mutex> g(lock);
        results[k] = std::move(r);
        if (options.on_done) options.on_done(k, results[k]);
      } catch (...) {
        std::lock_guard<std::mutex> g(lock);
        if (!error) error = std::current_exception();
        stop = true;
      }
    }
  };
  const int n = std::max(1, std::min<int>(options.parallel, static_cast<int>(jobs.size())));
  std::vector<std::thread> threads;
  for (int t = 1; t < n; ++t) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  return results;
}

}  // namespace demcal::exp
