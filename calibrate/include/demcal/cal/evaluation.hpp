// One finished evaluation of the objective: the point, its fidelity and seed, the macro result,
// the residuals and what it cost. What the cache holds and the HDF5 log records.
#pragma once

#include <string>
#include <vector>

#include "demcal/cal/macro_model.hpp"
#include "demcal/cal/parameter_space.hpp"

namespace demcal::cal {

struct Evaluation {
  long index = 0;  // 0-based, reserved in the order the points were asked for
  Point x;         // physical, clipped to the bounds
  std::string fidelity;
  long seed = 1;
  MacroResult macro;  // per-test series are not kept once residuals are computed
  std::vector<double> residuals;
  double objective = 0;  // sum of squared residuals
  bool ok = false;
  std::string failure;
  double wall_seconds = 0;
  std::string stage;  // optimizer stage that asked for it ("ceres", "bobyqa", "crs2", ...)
  // Whether it counted against the evaluation budget (uncertainty and seed-spread points do
  // not); a resumed run restores the budget from it.
  bool counted = true;
};

// The cache key: exact bit patterns of x, fidelity and seed.
std::string evaluation_key(const Point& x, const std::string& fidelity, long seed);

}  // namespace demcal::cal
