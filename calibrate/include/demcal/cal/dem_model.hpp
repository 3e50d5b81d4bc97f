// The DEM as a BatchModel: each parameter set is applied to the scene file as overrides, and
// every test of a batch (one per confining pressure and parameter set) is one job of the
// ensemble executor (serial, on threads, or on MPI ranks); each test's series is reduced by
// the macro analysis. Results do not depend on where the tests ran or on how many threads.
#pragma once

#include <string>

#include "demcal/cal/macro_model.hpp"
#include "demcal/ens/executor.hpp"

namespace demcal::cal {

struct DemModelOptions {
  std::string scene_file;  // read by every rank: under MPI, a path all ranks can open
  int threads = 0;         // own thread executor only (see below); 0: ens::default_threads()
  bool progress = false;   // pass the protocol's progress lines through to stderr
};

// The job kind of one triaxial test (exp::add_triaxial_jobs). Every process of an MPI run
// calls this before the root's first batch (make_dem_model calls it on the root's executor).
// Each process keeps the specimens it generated, so a specimen shared by many tests is
// generated once per process.
void add_dem_jobs(ens::Executor& executor);

// The DEM model running its tests through `executor`, which must outlive the model.
BatchModel make_dem_model(const DemModelOptions& options, ens::Executor& executor);
// The same on a thread executor of its own with options.threads threads.
BatchModel make_dem_model(const DemModelOptions& options);

// Whether this build links the triaxial protocol.
bool dem_model_available();

}  // namespace demcal::cal
