// Triaxial tests as jobs of the ensemble executor (demcal/ens/executor.hpp), for studies that
// run many tests (sensitivity sweeps, seeds): each job names a scene file, overrides, and a
// request; it runs where the executor puts it (thread or MPI rank) and its whole result comes
// back bit for bit, so a study gives the same numbers serially, on threads or under mpirun.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "demcal/ens/executor.hpp"
#include "demcal/exp/triaxial.hpp"

namespace demcal::exp {

struct TriaxialJob {
  std::string scene_file;                        // under MPI, a path every rank can open
  std::map<std::string, std::string> overrides;  // scene path -> YAML scalar (load_scene)
  std::string fidelity;                          // empty: the scene's level
  std::optional<long> seed;                      // none: the scene's numerics.seed
  TriaxialRequest request;  // snapshot_every must be 0 (snapshots are not sent between ranks)
};

inline constexpr const char* kTriaxialJob = "exp.triaxial";

// Registers the job kind on `executor`; every process of an MPI run calls it before serving.
// Each process keeps the specimens it generated (by scene file and specimen_key), so tests
// that share a packing generate it once per process.
void add_triaxial_jobs(ens::Executor& executor);

// Runs the jobs through `executor` (registering the kind if needed); one result per job, in
// order, with summary, series and diagnostics. A job whose scene does not load or whose run
// fails gives a result with ok = false and the reason in `failure`; it does not throw.
std::vector<TriaxialResult> run_triaxial_jobs(ens::Executor& executor,
                                              const std::vector<TriaxialJob>& jobs);

}  // namespace demcal::exp
