// Shared helpers of the test_triaxial binary: the group B scene at ci fidelity with overrides,
// a per-process specimen cache, and the thread count the runs use.
//
// Threads: unless OMP_NUM_THREADS is set, the runs use one OpenMP thread. The engine's results
// do not depend on the thread count (DESIGN.md §4; tests/core_dem/test_assembly.cpp checks
// that), and on a machine whose cores are shared with other jobs OpenMP's spinning barriers
// make a ci run of 554 balls several times slower with two threads than with one.
#pragma once

#include <omp.h>

#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "demcal/exp/scene.hpp"
#include "demcal/exp/specimen.hpp"
#include "demcal/exp/triaxial.hpp"

namespace demcal::exp::testing {

inline const char* kGroupB = DEMCAL_SOURCE_DIR "/configs/scenes/weng2013_groupB.yaml";

inline void use_test_threads() {
  const char* env = std::getenv("OMP_NUM_THREADS");
  if (env == nullptr || *env == '\0') omp_set_num_threads(1);
}

// The group B scene (fidelity ci and seed 1 unless overridden).
inline Scene group_b(const std::map<std::string, std::string>& overrides = {}) {
  use_test_threads();
  return load_scene(kGroupB, overrides);
}

// One generated specimen per specimen_key per process (the tests of one process share it).
inline std::shared_ptr<const Specimen> cached_specimen(const Scene& scene) {
  static std::mutex mu;
  static std::map<std::string, std::shared_ptr<const Specimen>> cache;
  const std::lock_guard<std::mutex> lock(mu);
  auto& slot = cache[specimen_key(scene)];
  if (!slot) slot = generate_specimen(scene);
  return slot;
}

}  // namespace demcal::exp::testing
