// The outputs of a finished calibration beside the log: summary.yaml (machine-readable: fitted
// parameters with standard errors, phi/c/G(p) against the target, residuals, cost) and
// report.md (the same for a reader, with the non-identifiable parameters and seed spread).
#pragma once

#include <string>

#include "demcal/cal/calibration.hpp"

namespace demcal::cal {

std::string summary_yaml(const CalibrationResult& result, const Objective& objective,
                         const CalibrationConfig& config);
std::string report_markdown(const CalibrationResult& result, const Objective& objective,
                            const CalibrationConfig& config, const std::string& version_line,
                            const std::string& command_line);

// Writes summary.yaml and report.md into `dir` (atomically).
void write_calibration_outputs(const std::string& dir, const CalibrationResult& result,
                               const Objective& objective, const CalibrationConfig& config,
                               const std::string& version_line, const std::string& command_line);

}  // namespace demcal::cal
