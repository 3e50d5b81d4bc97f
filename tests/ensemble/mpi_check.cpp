// Run under `mpirun -np K`: the MPI backend must return exactly the bytes of the plain serial
// loop over the same jobs (computed on rank 0 as the reference), in job order, with every
// rank doing work; a job that throws must be reported with its job and rank, and the workers
// must be released by the root. Exit 0 when all holds; prints what differs otherwise.
#include <cmath>
#include <cstdio>

#include "demcal/ens/bytes.hpp"
#include "demcal/ens/executor.hpp"

namespace ens = demcal::ens;

namespace {

ens::Bytes work(const ens::Bytes& input, int) {
  ens::ByteReader r(input);
  const long k = r.get<long>();
  const double x = r.get<double>();
  if (k < 0) throw std::runtime_error("negative job");
  double s = 0;
  for (long i = 1; i <= 20000 + 1000 * (k % 7); ++i) s += std::sin(x * double(i)) / double(i);
  ens::ByteWriter w;
  w.put(k).put(s).put(std::vector<double>(k % 4, s * 0.5));
  return w.take();
}

ens::Bytes job(long k) {
  ens::ByteWriter w;
  w.put(k).put(0.01 * double(k) + 0.3);
  return w.take();
}

}  // namespace

int main() {
  auto executor = ens::make_executor({});
  executor->add_kind("work", work);
  if (!executor->is_root()) {
    executor->serve();
    return 0;
  }
  int failures = 0;
  const auto fail = [&](const std::string& what) {
    std::printf("FAILED: %s\n", what.c_str());
    ++failures;
  };
  std::printf("backend %s, %d ranks x %d threads\n", ens::backend_name(executor->backend()),
              executor->ranks(), executor->threads());
  if (executor->backend() != ens::Backend::mpi) fail("not the MPI backend (run under mpirun)");

  for (long n : {0L, 1L, 5L, 37L}) {  // fewer, as many and more jobs than ranks
    std::vector<ens::Bytes> jobs, expected;
    for (long k = 0; k < n; ++k) {
      jobs.push_back(job(k));
      expected.push_back(work(jobs.back(), 1));
    }
    if (executor->run("work", jobs) != expected)
      fail(std::to_string(n) + " jobs: results differ from the serial loop");
  }
  try {
    executor->run("work", {job(1), job(2), job(-1)});
    fail("a throwing job was not reported");
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    const std::string rank = "rank " + std::to_string(2 % executor->ranks());
    if (m.find("job 2") == std::string::npos || m.find(rank) == std::string::npos ||
        m.find("negative job") == std::string::npos)
      fail("the failure message does not name job 2 and " + rank + ": " + m);
  }
  long jobs = 0;
  for (const auto& w : executor->work()) {
    std::printf("rank %d: %ld jobs, %.3f s\n", w.rank, w.jobs, w.job_seconds);
    jobs += w.jobs;
    if (w.jobs == 0) fail("rank " + std::to_string(w.rank) + " did no job");
  }
  if (jobs != 0 + 1 + 5 + 37 + 3) fail("jobs per rank do not add up to the jobs run");
  std::printf("%s\n", failures ? "mpi_check: FAILED" : "mpi_check: ok");
  return failures ? 1 : 0;
}
