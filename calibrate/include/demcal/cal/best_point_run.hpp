// The fitted point of a calibration, rerun as a full triaxial set for the report: the same
// scene, fixed values, fidelity and seed as the calibration, with unload-reload cycles and
// shearing to the final strain (so G(p), the plastic flow and the whole curves can be drawn),
// written like `triaxial --out` (results.h5 + CSV) into RUN_DIR/best.
#pragma once

#include <string>

#include "demcal/cal/calibration.hpp"
#include "demcal/cal/calibration_config.hpp"
#include "demcal/ens/executor.hpp"
#include "demcal/io/provenance.hpp"

namespace demcal::cal {

// Runs the best point of `result` (its tests as jobs of `executor`, so under MPI over the
// ranks) and writes `dir`. Returns the summary table (as `triaxial` prints it). Throws
// std::runtime_error on a scene or output error; failed (unstable) tests are recorded in the
// results file like `triaxial` does, not thrown.
std::string write_best_point_run(const std::string& dir, const CalibrationConfig& config,
                                 const Objective& objective, const CalibrationResult& result,
                                 const io::Provenance& provenance, ens::Executor& executor);

}  // namespace demcal::cal
