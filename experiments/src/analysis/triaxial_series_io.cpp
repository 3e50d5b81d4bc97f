// Writes and reads the HDF5 layout of one triaxial record (described in the header).
#include "demcal/exp/analysis/triaxial_series_io.hpp"

#include <stdexcept>
#include <vector>

#include "demcal/exp/analysis/stress_strain.hpp"

namespace demcal::exp::analysis {

void write_series(io::H5Writer& writer, const std::string& group, const TriaxialSeries& s) {
  writer.write_series(group, "time", s.time);
  writer.write_series(group, "eps_1", s.eps_1);
  writer.write_series(group, "eps_r", s.eps_r);
  writer.write_series(group, "eps_v", s.eps_v);
  writer.write_series(group, "sigma_1", s.sigma_1);
  writer.write_series(group, "sigma_3", s.sigma_3);
  writer.write_series(group, "q", deviator_stress(s));
  writer.write_series(group, "p", mean_stress(s));
  writer.write_series(group, "sqrt_J2", sqrt_j2(s));
  writer.write_series(group, "gamma", shear_strain_gamma(s));
  std::vector<long long> unload, reload, end;
  for (const LoopIndices& loop : s.loops) {
    unload.push_back(static_cast<long long>(loop.unload_begin));
    reload.push_back(static_cast<long long>(loop.reload_begin));
    end.push_back(static_cast<long long>(loop.reload_end));
  }
  writer.write_int_series(group, "loop_unload_begin", unload);
  writer.write_int_series(group, "loop_reload_begin", reload);
  writer.write_int_series(group, "loop_reload_end", end);
  writer.write_attr(group, "sigma_3_target", s.sigma_3_target);
  writer.write_attr(group, "conventions", std::string(series_conventions));
}

TriaxialSeries read_series(const io::H5Reader& reader, const std::string& group) {
  TriaxialSeries s;
  s.sigma_3_target = reader.read_attr_double(group, "sigma_3_target");
  s.time = reader.read_series(group, "time");
  s.eps_1 = reader.read_series(group, "eps_1");
  s.eps_r = reader.read_series(group, "eps_r");
  s.eps_v = reader.read_series(group, "eps_v");
  s.sigma_1 = reader.read_series(group, "sigma_1");
  s.sigma_3 = reader.read_series(group, "sigma_3");
  const std::size_t n = s.eps_1.size();
  for (const std::vector<double>* v : {&s.time, &s.eps_r, &s.eps_v, &s.sigma_1, &s.sigma_3}) {
    if (v->size() != n) {
      throw std::runtime_error(reader.path() + ": series lengths differ in group \"" + group +
                               "\"");
    }
  }
  const std::vector<long long> unload = reader.read_int_series(group, "loop_unload_begin");
  const std::vector<long long> reload = reader.read_int_series(group, "loop_reload_begin");
  const std::vector<long long> end = reader.read_int_series(group, "loop_reload_end");
  if (reload.size() != unload.size() || end.size() != unload.size()) {
    throw std::runtime_error(reader.path() + ": loop series lengths differ in group \"" + group +
                             "\"");
  }
  for (std::size_t i = 0; i < unload.size(); ++i) {
    s.loops.push_back({static_cast<std::size_t>(unload[i]), static_cast<std::size_t>(reload[i]),
                       static_cast<std::size_t>(end[i])});
  }
  return s;
}

}  // namespace demcal::exp::analysis
