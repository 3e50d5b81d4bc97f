// Running one job the same way on every backend (private to the ensemble library): the
// result or the message of what the job threw, and the seconds it took.
#pragma once

#include <chrono>
#include <exception>

#include "demcal/ens/executor.hpp"

namespace demcal::ens {

struct Finished {
  std::size_t job = 0;
  bool ok = false;
  Bytes result;  // the job's result, or what it threw when !ok
  double seconds = 0;
};

inline Finished run_job(const JobFunction& f, std::size_t job, const Bytes& input, int threads) {
  Finished d;
  d.job = job;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    d.result = f(input, threads);
    d.ok = true;
  } catch (const std::exception& e) {
    d.result = e.what();
  } catch (...) {
    d.result = "unknown exception";
  }
  d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return d;
}

}  // namespace demcal::ens
