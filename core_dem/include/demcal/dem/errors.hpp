// The engine's one error type: a run that cannot go on (non-finite value, excessive overlap,
// bad setup). The message names what, where (body, step) and what to change.
#pragma once

#include <stdexcept>
#include <string>

namespace demcal::dem {

class DemError : public std::runtime_error {
 public:
  enum class Kind { Setup, NonFinite, Overlap, Escape, Unstable, Servo };
  DemError(Kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

}  // namespace demcal::dem
