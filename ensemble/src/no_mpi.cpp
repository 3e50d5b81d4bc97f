// A build without MPI: the MPI backend does not exist (executor.hpp says what happens then).
#include <stdexcept>

#include "mpi_executor.hpp"

namespace demcal::ens {

bool mpi_available() {
  return false;
}

std::unique_ptr<Executor> make_mpi_executor(int) {
  throw std::runtime_error("this demcal was built without MPI (DEMCAL_MPI off)");
}

}  // namespace demcal::ens
