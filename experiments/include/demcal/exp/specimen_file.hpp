// A generated specimen kept on disk (HDF5), so a long generation (the full-scale specimen
// takes about 25 minutes) is paid once and reused by later tests of the same packing:
//   triaxial ... --save-specimen spec.h5     (generate, run, and keep the specimen)
//   triaxial ... --specimen spec.h5          (skip the generation)
// The file records specimen_key(scene); reading it for a scene with another key is refused,
// since the packing would not be the one the scene asks for.
#pragma once

#include <memory>
#include <string>

#include "demcal/exp/specimen.hpp"

namespace demcal::exp {

// Writes atomically (a temporary name renamed at the end). Positions and radii are stored as
// float64, so a specimen read back is bit for bit the one written.
void write_specimen_file(const std::string& path, const Specimen& spec, const std::string& key);

// Reads a file written by write_specimen_file. Throws std::runtime_error naming the file and
// what is wrong: not a specimen file, a key other than expected_key (both keys are printed),
// or inconsistent arrays.
std::shared_ptr<const Specimen> read_specimen_file(const std::string& path,
                                                   const std::string& expected_key);

}  // namespace demcal::exp
