// Writing and printing triaxial results: results.h5 (series, summaries, provenance), one CSV
// per test, and the summary table the `triaxial` program prints.
#pragma once

#include <string>
#include <vector>

#include "demcal/exp/triaxial.hpp"
#include "demcal/io/provenance.hpp"

namespace demcal::exp {

// Group name of a test in results.h5: "/tests/s3_0800kPa".
std::string test_group(double sigma_3);

// Writes DIR/results.h5 and DIR/<group>.csv atomically (temp name, then rename), and for a
// test with particle snapshots DIR/<group>_snapshots.h5 and DIR/<group>_snapshots.xdmf
// (write_snapshots).
void write_triaxial_results(const std::string& dir, const Scene& scene,
                            const std::vector<TriaxialResult>& results,
                            const io::Provenance& provenance);

// Particle snapshots of one test, for ParaView: `h5_file` holds /snapshots/<k>/{position
// (N x 3 float32), radius, speed (N float32)} with attributes time (s since the start of
// shearing), eps_1 and balls on each /snapshots/<k>; `xdmf_file` is an XDMF 3 temporal
// collection of Polyvertex grids (Time = time; eps_1 as Information) that points at the h5
// file by its name relative to the XDMF file, so keep the two side by side. Both atomic.
void write_snapshots(const std::string& h5_file, const std::string& xdmf_file,
                     const TriaxialResult& result);

// Writes a synthetic calibration target (configs/targets format) made from these results:
// the fitted envelope, q_f, eps_1 at failure, eps_v at the end and loop G per test, and the
// whole loading curve of each test as a CSV beside the YAML (loops left out). For twin
// experiments: a calibration must recover the scene parameters that made it.
void write_synthetic_target(const std::string& yaml_file, const Scene& scene,
                            const std::vector<TriaxialResult>& results);

// The summary table (sigma_3, q_f, eps_1 at peak, eps_v at end, G where cycles ran, wall
// time, balls, steps) as text.
std::string summary_table(const std::vector<TriaxialResult>& results);

}  // namespace demcal::exp
