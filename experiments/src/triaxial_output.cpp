// results.h5 layout: /provenance (attributes + input YAML), /tests/<group>/ with the series
// (analysis/triaxial_series_io.hpp) and the summary as attributes.
#include "demcal/exp/triaxial_output.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "demcal/exp/analysis/elastic_moduli.hpp"
#include "demcal/exp/analysis/envelope.hpp"
#include "demcal/exp/analysis/stress_strain.hpp"
#include "demcal/exp/analysis/triaxial_series_io.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/csv.hpp"
#include "demcal/io/hdf5_file.hpp"

namespace demcal::exp {

std::string test_group(double sigma_3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "/tests/s3_%04ldkPa", std::lround(sigma_3 / 1e3));
  return buf;
}

namespace {
double mean_loop_g(const TriaxialResult& r) {
  if (r.series.loops.empty()) return NAN;
  double sum = 0;
  int n = 0;
  for (const auto& m : analysis::loop_moduli(r.series))
    if (std::isfinite(m.G)) {
      sum += m.G;
      ++n;
    }
  return n ? sum / n : NAN;
}
std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}
}  // namespace

void write_snapshots(const std::string& h5_file, const std::string& xdmf_file,
                     const TriaxialResult& result) {
  const std::string h5_name = std::filesystem::path(h5_file).filename().string();
  io::H5Writer h5(h5_file);
  h5.write_attr("/", "sigma_3", result.summary.sigma_3);
  h5.write_attr("/", "count", static_cast<long long>(result.snapshots.size()));
  h5.create_group("/snapshots");
  std::vector<double> times, strains;
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n"
    << "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
    << "  <Domain>\n"
    << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < result.snapshots.size(); ++k) {
    const ParticleSnapshot& sn = result.snapshots[k];
    const std::size_t n = sn.balls();
    const std::string g = "/snapshots/" + std::to_string(k);
    h5.write_matrix(g, "position", n, 3, sn.xyz);
    h5.write_float_series(g, "radius", sn.radius);
    h5.write_float_series(g, "speed", sn.speed);
    h5.write_attr(g, "time", sn.time);
    h5.write_attr(g, "eps_1", sn.eps_1);
    h5.write_attr(g, "balls", static_cast<long long>(n));
    times.push_back(sn.time);
    strains.push_back(sn.eps_1);
    const std::string ns = std::to_string(n);
    auto item = [&](const std::string& dims, const std::string& dataset) {
      return "<DataItem Dimensions=\"" + dims +
             "\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">" + h5_name + ":" + g + "/" +
             dataset + "</DataItem>";
    };
    x << "      <Grid Name=\"snapshot_" << k << "\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << number(sn.time) << "\"/>\n"
      << "        <Information Name=\"eps_1\" Value=\"" << number(sn.eps_1) << "\"/>\n"
      << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << ns
      << "\" NodesPerElement=\"1\"/>\n"
      << "        <Geometry GeometryType=\"XYZ\">\n"
      << "          " << item(ns + " 3", "position") << "\n"
      << "        </Geometry>\n";
    for (const char* a : {"radius", "speed"})
      x << "        <Attribute Name=\"" << a << "\" AttributeType=\"Scalar\" Center=\"Node\">\n"
        << "          " << item(ns, a) << "\n"
        << "        </Attribute>\n";
    x << "      </Grid>\n";
  }
  x << "    </Grid>\n"
    << "  </Domain>\n"
    << "</Xdmf>\n";
  h5.write_series("/", "time", times);
  h5.write_series("/", "eps_1", strains);
  h5.commit();
  io::write_text_atomic(xdmf_file, x.str());
}

void write_triaxial_results(const std::string& dir, const Scene& scene,
                            const std::vector<TriaxialResult>& results,
                            const io::Provenance& provenance) {
  io::ensure_directory(dir);
  io::H5Writer h5(dir + "/results.h5");
  io::Provenance p = provenance;
  p.input_yaml = scene.source_yaml;
  p.seed = scene.numerics.seed;
  write_provenance(h5, "/provenance", p);
  h5.write_attr("/", "scene", scene.name);
  h5.write_attr("/", "fidelity", scene.specimen.fidelity.name);
  // What the level installed, where it differs from the scene's text (input_yaml): the walls'
  // friction after the level's wall_friction_scale, the bond gap after its bond_gap_scale.
  h5.write_attr("/", "wall_friction_installed", installed_wall_law(scene).friction);
  h5.write_attr("/", "bond_gap_installed", installed_bond_gap(scene));
  for (const TriaxialResult& r : results) {
    const std::string g = test_group(r.summary.sigma_3);
    h5.create_group(g);
    const TriaxialSummary& s = r.summary;
    h5.write_attr(g, "ok", static_cast<long long>(r.ok));
    h5.write_attr(g, "failure", r.failure);
    h5.write_attr(g, "sigma_3", s.sigma_3);
    h5.write_attr(g, "q_f", s.q_f);
    h5.write_attr(g, "eps_1_f", s.eps_1_f);
    h5.write_attr(g, "eps_v_end", s.eps_v_end);
    h5.write_attr(g, "sigma_3_max_error", s.sigma_3_max_error);
    h5.write_attr(g, "max_inertial_number", s.max_inertial_number);
    h5.write_attr(g, "balls", static_cast<long long>(s.balls));
    h5.write_attr(g, "steps", static_cast<long long>(s.steps));
    h5.write_attr(g, "steps_before_shear", static_cast<long long>(s.steps_before_shear));
    h5.write_attr(g, "bonds_installed", static_cast<long long>(s.bonds_installed));
    h5.write_attr(g, "bonds_broken", static_cast<long long>(s.bonds_broken));
    h5.write_attr(g, "rebuilds", static_cast<long long>(s.rebuilds));
    h5.write_attr(g, "resorts", static_cast<long long>(s.resorts));
    h5.write_attr(g, "porosity", s.porosity);
    h5.write_attr(g, "wall_seconds", s.wall_seconds);
    if (!r.snapshots.empty()) {
      const std::string stem = g.substr(7) + "_snapshots";
      write_snapshots(dir + "/" + stem + ".h5", dir + "/" + stem + ".xdmf", r);
      h5.write_attr(g, "snapshots", stem + ".xdmf");
    }
    if (r.ok) {
      analysis::write_series(h5, g, r.series);
      const auto q = analysis::deviator_stress(r.series);
      const auto p = analysis::mean_stress(r.series);
      std::vector<double> i1(p.size());
      for (std::size_t k = 0; k < p.size(); ++k) i1[k] = 3.0 * p[k];
      h5.write_series(g, "I1", i1);
      const ShearDiagnostics& d = r.diagnostics;
      const std::string dg = g + "/diagnostics";
      h5.write_series(dg, "coordination", d.coordination);
      h5.write_series(dg, "bonds_intact", d.bonds_intact);
      h5.write_series(dg, "bonds_broken", d.bonds_broken);
      h5.write_series(dg, "unbalanced_force_ratio", d.unbalanced_force_ratio);
      h5.write_series(dg, "kinetic_energy", d.kinetic_energy);
      const std::vector<std::string> header = {"time_s",
                                               "eps_1",
                                               "eps_r",
                                               "eps_v",
                                               "sigma_1_Pa",
                                               "sigma_3_Pa",
                                               "q_Pa",
                                               "p_Pa",
                                               "sqrt_J2_Pa",
                                               "gamma",
                                               "coordination",
                                               "bonds_intact",
                                               "bonds_broken",
                                               "unbalanced_force_ratio",
                                               "kinetic_energy_J"};
      io::write_text_atomic(
          dir + "/" + g.substr(7) + ".csv",
          "# demcal triaxial " + scene.name + ", sigma_3 " + std::to_string(s.sigma_3) +
              " Pa; compression positive, engineering strain from the "
              "consolidated state\n" +
              io::to_csv(header,
                         {r.series.time, r.series.eps_1, r.series.eps_r, r.series.eps_v,
                          r.series.sigma_1, r.series.sigma_3, q, p, analysis::sqrt_j2(r.series),
                          analysis::shear_strain_gamma(r.series), d.coordination, d.bonds_intact,
                          d.bonds_broken, d.unbalanced_force_ratio, d.kinetic_energy}));
    }
  }
  h5.commit();
}

void write_synthetic_target(const std::string& yaml_file, const Scene& scene,
                            const std::vector<TriaxialResult>& results) {
  namespace fs = std::filesystem;
  const fs::path file(yaml_file);
  const std::string stem = file.stem().string();
  const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  io::ensure_directory(dir.string());
  std::vector<double> s3, s1;
  for (const TriaxialResult& r : results)
    if (r.ok) {
      s3.push_back(r.summary.sigma_3);
      s1.push_back(r.summary.sigma_3 + r.summary.q_f);
    }
  std::ostringstream y;
  y.precision(9);
  const std::string src = "synthetic: triaxial --emit-target from scene " + scene.name +
                          ", fidelity " + scene.specimen.fidelity.name + ", seed " +
                          std::to_string(scene.numerics.seed);
  y << "# Synthetic target made by the engine from known parameters (the scene below), for\n"
    << "# twin experiments. Uncertainties: 3 % of q_f, 0.005 strain, 10 % of G.\n"
    << "name: " << stem << "\n"
    << "description: \"" << src << "\"\n"
    << "source: \"" << src << "\"\n";
  if (s3.size() >= 2) {
    const analysis::Envelope env = analysis::fit_envelope(s3, s1);
    y << "envelope:\n"
      << "  phi: {value: " << env.phi_mc * 180.0 / 3.141592653589793
      << " deg, uncertainty: 0.5 deg, kind: measured, source: \"" << src << "\"}\n"
      << "  c: {value: " << env.c_mc << " Pa, uncertainty: 0.01 MPa, kind: measured, source: \""
      << src << "\"}\n";
  }
  y << "tests:\n";
  for (const TriaxialResult& r : results) {
    if (!r.ok) continue;
    const TriaxialSummary& s = r.summary;
    const std::string csv = stem + "_" + test_group(s.sigma_3).substr(7) + ".csv";
    y << "  - sigma_3: " << s.sigma_3 << " Pa\n"
      << "    q_f: {value: " << s.q_f << " Pa, uncertainty: " << 0.03 * s.q_f
      << " Pa, kind: measured, source: \"" << src << "\"}\n"
      << "    eps_1_f: {value: " << s.eps_1_f << ", uncertainty: 0.005, kind: measured, source: \""
      << src << "\"}\n"
      << "    eps_v_end: {value: " << s.eps_v_end
      << ", uncertainty: 0.005, kind: measured, source: \"" << src << "\"}\n";
    const double g = mean_loop_g(r);
    if (std::isfinite(g))
      y << "    G: {value: " << g << " Pa, uncertainty: " << 0.1 * g
        << " Pa, kind: measured, source: \"" << src << "\"}\n";
    y << "    curve: {file: " << csv << ", q_uncertainty: " << 0.03 * s.q_f << " Pa}\n";
    // The loading path only, with strictly increasing eps_1.
    std::vector<double> e1, q, ev;
    const auto qs = analysis::deviator_stress(r.series);
    std::size_t loop = 0;
    for (std::size_t k = 0; k < r.series.size(); ++k) {
      while (loop < r.series.loops.size() && k >= r.series.loops[loop].reload_end) ++loop;
      if (loop < r.series.loops.size() && k >= r.series.loops[loop].unload_begin) continue;
      if (!e1.empty() && !(r.series.eps_1[k] > e1.back())) continue;
      e1.push_back(r.series.eps_1[k]);
      q.push_back(qs[k]);
      ev.push_back(r.series.eps_v[k]);
    }
    io::write_text_atomic((dir / csv).string(),
                          "# " + src + "\n" + io::to_csv({"eps_1", "q_Pa", "eps_v"}, {e1, q, ev}));
  }
  io::write_text_atomic(yaml_file, y.str());
}

std::string summary_table(const std::vector<TriaxialResult>& results) {
  std::ostringstream o;
  char line[256];
  std::snprintf(line, sizeof line, "%9s %9s %8s %9s %9s %8s %7s %9s %9s %8s %s\n", "sigma_3",
                "q_f", "eps_1f", "eps_v_end", "G", "wall", "balls", "steps", "to shear",
                "rebuilds", "status");
  o << line;
  std::snprintf(line, sizeof line, "%9s %9s %8s %9s %9s %8s %7s %9s %9s %8s\n", "MPa", "MPa", "%",
                "%", "MPa", "s", "", "", "steps", "");
  o << line;
  for (const TriaxialResult& r : results) {
    const TriaxialSummary& s = r.summary;
    std::snprintf(line, sizeof line, "%9.3f %9.3f %8.2f %9.2f %9.1f %8.1f %7ld %9ld %9ld %8ld %s\n",
                  s.sigma_3 / 1e6, s.q_f / 1e6, 100 * s.eps_1_f, 100 * s.eps_v_end,
                  mean_loop_g(r) / 1e6, s.wall_seconds, s.balls, s.steps, s.steps_before_shear,
                  s.rebuilds,
                  r.ok ? (s.peak_found ? "ok" : "ok (no peak)") : ("FAILED: " + r.failure).c_str());
    o << line;
  }
  return o.str();
}

}  // namespace demcal::exp
