// The MPI backend's entry points, private to the ensemble library: mpi_executor.cpp when
// demcal is built with DEMCAL_MPI, no_mpi.cpp otherwise.
#pragma once

#include <memory>

#include "demcal/ens/executor.hpp"

namespace demcal::ens {

// Initialises MPI and returns the executor of this rank; `threads` is the rank's threads.
std::unique_ptr<Executor> make_mpi_executor(int threads);

}  // namespace demcal::ens
