#pragma once
// The exit codes shared by every demcal program (triaxial, analyze, dem, calibrate, dem_bench),
// documented in docs/exit_codes.md, and the mapping from the exception that ended a program
// to its code. Programs print the exception's message; this file only classifies it.
#include <exception>

#include "demcal/io/diagnostics.hpp"
#include "demcal/io/io_error.hpp"

namespace demcal::io {

enum ExitCode : int {
  kExitOk = 0,
  kExitRunFailed = 1,    // a DEM run failed (DemError) or no calibration evaluation succeeded
  kExitBadInput = 2,     // usage, config values, missing or unreadable input files
  kExitIoError = 3,      // an output could not be written (directory, disk, rename)
  kExitCheckFailed = 4,  // calibrate --check: the fit is outside the stated tolerance
};

// ConfigError -> bad input, IoError -> I/O error, anything else (DemError included) -> run
// failed.
inline int exit_code_for(const std::exception& e) {
  if (dynamic_cast<const ConfigError*>(&e)) return kExitBadInput;
  if (dynamic_cast<const IoError*>(&e)) return kExitIoError;
  return kExitRunFailed;
}

}  // namespace demcal::io
