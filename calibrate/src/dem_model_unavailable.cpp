// The DEM model in a build whose demcal_experiments has no triaxial protocol yet: calibrate
// still runs on the fake model and says clearly why the DEM cannot be used.
#include <stdexcept>

#include "demcal/cal/dem_model.hpp"

namespace demcal::cal {

BatchModel make_dem_model(const DemModelOptions&) {
  throw std::runtime_error(
      "this build of demcal_experiments has no triaxial protocol (experiments/src/"
      "triaxial.cpp); rebuild once it exists, or use --model fake");
}

bool dem_model_available() {
  return false;
}

}  // namespace demcal::cal
