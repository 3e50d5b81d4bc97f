// Field-by-field byte encodings of the model seam's types (model_codec.hpp). Each get reads
// the fields in the order its put wrote them.
#include "demcal/cal/model_codec.hpp"

namespace demcal::cal {

void put(ens::ByteWriter& w, const TestRequest& r) {
  w.put(r.sigma_3).put(r.cycles).put(r.stop_after_peak).put(r.want_series).put(r.peak_estimate);
}
void get(ens::ByteReader& r, TestRequest& out) {
  r.get(out.sigma_3);
  r.get(out.cycles);
  r.get(out.stop_after_peak);
  r.get(out.want_series);
  r.get(out.peak_estimate);
}

void put(ens::ByteWriter& w, const ModelInput& in) {
  w.put(in.values).put(in.overrides).put(in.fidelity).put(in.seed);
  w.put<std::uint64_t>(in.tests.size());
  for (const auto& t : in.tests) put(w, t);
}
void get(ens::ByteReader& r, ModelInput& out) {
  r.get(out.values);
  r.get(out.overrides);
  r.get(out.fidelity);
  r.get(out.seed);
  out.tests.resize(r.get<std::uint64_t>());
  for (auto& t : out.tests) get(r, t);
}

void put(ens::ByteWriter& w, const TestOutcome& t) {
  w.put(t.sigma_3).put(t.ok).put(t.failure).put(t.q_f).put(t.eps_1_f).put(t.eps_v_end).put(t.G);
  w.put(t.wall_seconds).put(t.eps_1).put(t.q).put(t.eps_v);
}
void get(ens::ByteReader& r, TestOutcome& out) {
  r.get(out.sigma_3);
  r.get(out.ok);
  r.get(out.failure);
  r.get(out.q_f);
  r.get(out.eps_1_f);
  r.get(out.eps_v_end);
  r.get(out.G);
  r.get(out.wall_seconds);
  r.get(out.eps_1);
  r.get(out.q);
  r.get(out.eps_v);
}

void put(ens::ByteWriter& w, const MacroResult& m) {
  w.put(m.ok).put(m.failure);
  w.put<std::uint64_t>(m.tests.size());
  for (const auto& t : m.tests) put(w, t);
  w.put(m.phi).put(m.c).put(m.dem_runs).put(m.wall_seconds);
}
void get(ens::ByteReader& r, MacroResult& out) {
  r.get(out.ok);
  r.get(out.failure);
  out.tests.resize(r.get<std::uint64_t>());
  for (auto& t : out.tests) get(r, t);
  r.get(out.phi);
  r.get(out.c);
  r.get(out.dem_runs);
  r.get(out.wall_seconds);
}

}  // namespace demcal::cal
