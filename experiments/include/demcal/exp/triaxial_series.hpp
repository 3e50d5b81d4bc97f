// The measured record of one triaxial test: what the protocol writes and the macro analysis
// reads. SI units; soil-mechanics convention (compression positive, engineering strain).
#pragma once

#include <cstddef>
#include <vector>

namespace demcal::exp {

// One unload-reload cycle as sample indices into a TriaxialSeries: unloading runs over
// [unload_begin, reload_begin), reloading over [reload_begin, reload_end).
struct LoopIndices {
  std::size_t unload_begin = 0;
  std::size_t reload_begin = 0;
  std::size_t reload_end = 0;
};

// Samples of the shearing stage (consolidation excluded; strains are measured from the
// consolidated state, so eps_1 = eps_v = 0 at sample 0).
struct TriaxialSeries {
  double sigma_3_target = 0.0;     // Pa, the confining pressure of the test
  std::vector<double> time;        // s, from the start of shearing
  std::vector<double> eps_1;       // axial strain, -dH/H0
  std::vector<double> eps_r;       // radial strain, -dR/R0
  std::vector<double> eps_v;       // eps_1 + 2 eps_r
  std::vector<double> sigma_1;     // Pa, axial (platen) stress
  std::vector<double> sigma_3;     // Pa, radial (cylinder wall) stress
  std::vector<LoopIndices> loops;  // unload-reload cycles, in order

  std::size_t size() const { return eps_1.size(); }
};

}  // namespace demcal::exp
