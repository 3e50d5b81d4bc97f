// A TriaxialSeries in an HDF5 results file, through the io layer's H5Writer / H5Reader: the
// layout of one test's record. The file itself (opening, commit) belongs to the caller.
#pragma once

#include <string>

#include "demcal/exp/triaxial_series.hpp"
#include "demcal/io/hdf5_file.hpp"

namespace demcal::exp::analysis {

// The `conventions` attribute written with every series.
inline constexpr const char* series_conventions =
    "compression positive; engineering strain eps_1=-dH/H0, eps_r=-dR/R0, eps_v=eps_1+2eps_r; "
    "gamma=2 sqrt(J2(eps)); SI units";

// Layout under `group`:
//   float64 series  time, eps_1, eps_r, eps_v, sigma_1, sigma_3 (the record) and the derived
//                   q, p, sqrt_J2, gamma (stress_strain.hpp; for readers, never read back)
//   int64 series    loop_unload_begin, loop_reload_begin, loop_reload_end (one entry per loop)
//   attributes      sigma_3_target (Pa), conventions (series_conventions)
// Throws (from the io layer) if any of these names already exists in the group.
void write_series(io::H5Writer& writer, const std::string& group, const TriaxialSeries& series);

// Reads what write_series wrote (the derived series are ignored). Throws std::runtime_error
// if a record series or a loop series is missing or the series lengths differ.
TriaxialSeries read_series(const io::H5Reader& reader, const std::string& group);

}  // namespace demcal::exp::analysis
