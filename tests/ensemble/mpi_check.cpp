// Run under `mpirun -np K`: the MPI backend must return exactly the bytes of the plain serial
// loop over the same jobs (computed on rank 0 as the reference), in job order, with every
// rank doing work; on_done must see every job once with its result; a job that throws must be
// reported with its index and rank; an on_done that throws must stop the batch without
// breaking the next one; and the root must release the workers. Exit 0 when all holds;
// prints what differs otherwise.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "demcal/ens/bytes.hpp"
#include "demcal/ens/executor.hpp"

namespace ens = demcal::ens;

namespace {

ens::Bytes work(const ens::Bytes& input, int) {
  ens::ByteReader r(input);
  const long k = r.get<long>();
  const double x = r.get<double>();
  if (k < 0) throw std::runtime_error("negative job");
  // Long enough that the first jobs are not all gone before a worker rank asks for one.
  std::this_thread::sleep_for(std::chrono::milliseconds(10 + 5 * (k % 3)));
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
    std::vector<int> seen(n, 0);
    bool right = true;
    const auto on_done = [&](std::size_t i, const ens::Bytes& result) {
      ++seen.at(i);
      right = right && result == expected[i];
    };
    if (executor->run("work", jobs, on_done) != expected)
      fail(std::to_string(n) + " jobs: results differ from the serial loop");
    for (long k = 0; k < n; ++k)
      if (seen[k] != 1)
        fail("on_done saw job " + std::to_string(k) + " " + std::to_string(seen[k]) + " times");
    if (!right) fail("on_done was given a wrong result");
  }
  try {
    std::vector<ens::Bytes> jobs;
    for (long k = 0; k < 12; ++k) jobs.push_back(job(k));
    executor->run("work", jobs, [](std::size_t, const ens::Bytes&) {
      throw std::logic_error("the log is full");
    });
    fail("an on_done that threw was not rethrown");
  } catch (const std::logic_error& e) {
    if (std::string(e.what()) != "the log is full") fail("a different exception came back");
  }
  try {
    executor->run("work", {job(1), job(2), job(-1)});
    fail("a throwing job was not reported");
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    if (m.find("job 2") == std::string::npos || m.find("on rank") == std::string::npos ||
        m.find("negative job") == std::string::npos)
      fail("the failure message does not name job 2, its rank and the reason: " + m);
  }
  long jobs = 0;
  for (const auto& w : executor->work()) {
    std::printf("rank %d: %ld jobs, %.3f s\n", w.rank, w.jobs, w.job_seconds);
    jobs += w.jobs;
    if (w.jobs == 0) fail("rank " + std::to_string(w.rank) + " did no job");
  }
  // Every job of the batches above ran once, except that the batch whose on_done threw
  // stops handing out jobs: at least one of its 12 ran, at most all.
  if (jobs < 0 + 1 + 5 + 37 + 1 + 3 || jobs > 0 + 1 + 5 + 37 + 12 + 3)
    fail("jobs per rank do not add up to the jobs run: " + std::to_string(jobs));
  std::printf("%s\n", failures ? "mpi_check: FAILED" : "mpi_check: ok");
  return failures ? 1 : 0;
}
