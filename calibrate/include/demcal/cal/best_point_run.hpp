// The fitted point of a calibration, rerun as a full triaxial set for the report: the same
// scene, fixed values, fidelity and seed as the calibration, with unload-reload cycles and
// shearing to the final strain (so G(p), the plastic flow and the whole curves can be drawn),
// written like `triaxial --out` (results.h5 + CSV) into RUN_DIR/best.
#pragma once

#include <map>
#include <string>

#include "demcal/cal/calibration.hpp"
#include "demcal/cal/calibration_config.hpp"
#include "demcal/ens/executor.hpp"
#include "demcal/io/provenance.hpp"

namespace demcal::cal {

// The scene overrides of the best point of `result`: the fixed values, its parameters, the
// fidelity and its seed, as the objective applied them.
std::map<std::string, std::string> best_point_overrides(const CalibrationConfig& config,
                                                        const Objective& objective,
                                                        const CalibrationResult& result);

// For a DEM calibration, exp::fidelity_range_warning of the best point's scene (empty when the
// fit lies where its fidelity level was checked, or for other models).
std::string best_point_fidelity_warning(const CalibrationConfig& config,
                                        const Objective& objective,
                                        const CalibrationResult& result);

// Runs the best point of `result` (its tests as jobs of `executor`, so under MPI over the
// ranks) and writes `dir`. Returns the summary table (as `triaxial` prints it). Throws
// std::runtime_error on a scene or output error; failed (unstable) tests are recorded in the
// results file like `triaxial` does, not thrown.
std::string write_best_point_run(const std::string& dir, const CalibrationConfig& config,
                                 const Objective& objective, const CalibrationResult& result,
                                 const io::Provenance& provenance, ens::Executor& executor);

}  // namespace demcal::cal
