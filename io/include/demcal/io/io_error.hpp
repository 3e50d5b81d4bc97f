#pragma once
// The error of an output that cannot be written (a missing or unwritable directory, a full
// disk, a failed rename). Programs map it to their I/O exit code (docs/exit_codes.md);
// problems with input files are ConfigError (diagnostics.hpp) or plain runtime errors.
#include <stdexcept>
#include <string>

namespace demcal::io {

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace demcal::io
