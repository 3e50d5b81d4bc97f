// The DEM as a BatchModel: each parameter set is applied to the scene file as overrides, its
// tests (one per confining pressure) run with run_triaxial, all tests of a batch in parallel
// with one engine thread each, and each series is reduced by the macro analysis.
#pragma once

#include <string>

#include "demcal/cal/macro_model.hpp"

namespace demcal::cal {

struct DemModelOptions {
  std::string scene_file;
  int threads = 0;        // parallel tests; 0: hardware concurrency
  bool progress = false;  // pass the protocol's progress lines through to stderr
};

// Throws std::runtime_error when demcal was built without the triaxial protocol.
BatchModel make_dem_model(const DemModelOptions& options);

// Whether this build links the triaxial protocol.
bool dem_model_available();

}  // namespace demcal::cal
