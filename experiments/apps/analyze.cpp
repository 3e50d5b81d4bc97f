// `analyze`: the macro analysis (analysis/analyze.hpp) over triaxial results files, printed as
// tables and written to DIR/analysis.h5 and CSV. The analysis itself lives in the library.
//   analyze RESULTS.h5... [--out DIR]
// All tests of all files are taken as one material (one envelope, one G(p) fit).
// Exit codes (docs/exit_codes.md): 0 ok, 2 bad input (missing or unreadable file, not a
// results file, no tests), 3 the outputs cannot be written.
#include "demcal/exp/analysis/analyze.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "demcal/exp/analysis/angles.hpp"
#include "demcal/exp/analysis/triaxial_series_io.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/csv.hpp"
#include "demcal/io/exit_code.hpp"
#include "demcal/io/hdf5_file.hpp"
#include "demcal/io/provenance.hpp"

using namespace demcal;
namespace an = demcal::exp::analysis;

namespace {

int usage(const std::string& why) {
  std::cerr << "analyze: " << why << "\n"
            << "usage: analyze RESULTS.h5... [--out DIR]\n";
  return io::kExitBadInput;
}

// One test read from a results file, labelled "file:group" in messages.
struct InputTest {
  std::size_t file_index;  // into the list of input files
  std::string file;
  std::string group;  // e.g. s3_0400kPa
  std::string label;  // group, prefixed by the file's position when there are several files
  exp::TriaxialSeries series;
};

struct InputFile {
  std::string path;
  std::string scene;  // empty if the file does not say
  std::string input_yaml;
};

// Reads every successful test of `path`; failed tests (ok = 0) are skipped with a warning.
// Throws std::runtime_error naming the file when it is not a triaxial results file.
void read_results(const std::string& path, std::vector<InputTest>& tests,
                  std::vector<InputFile>& files) {
  io::H5Reader h5(path);
  if (!h5.exists("/tests"))
    throw std::runtime_error(path + ": not a demcal triaxial results file (no /tests group)");
  InputFile f{path, "", ""};
  if (h5.has_attr("/", "scene")) f.scene = h5.read_attr_string("/", "scene");
  if (h5.exists("/provenance/input_yaml"))
    f.input_yaml = h5.read_string("/provenance", "input_yaml");
  files.push_back(f);
  std::size_t found = 0;
  for (const std::string& name : h5.list("/tests")) {
    const std::string g = "/tests/" + name;
    if (h5.has_attr(g, "ok") && h5.read_attr_int(g, "ok") == 0) {
      const std::string why = h5.has_attr(g, "failure") ? h5.read_attr_string(g, "failure") : "";
      std::cerr << "warning: " << path << ":" << name << " skipped: the test failed"
                << (why.empty() ? "" : " (" + why + ")") << "\n";
      continue;
    }
    try {
      tests.push_back({files.size() - 1, path, name, name, an::read_series(h5, g)});
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ": not a demcal triaxial results file (" + g +
                               " holds no triaxial series: " + e.what() + ")");
    }
    ++found;
  }
  if (found == 0) std::cerr << "warning: " << path << ": no successful test\n";
}

double mpa(double pa) {
  return pa / 1e6;
}
double deg(double rad) {
  return an::deg_from_rad(rad);
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

void print_tables(const std::vector<InputTest>& in, const an::SetAnalysis& s) {
  std::printf("\nFailure points (smoothed peak; 'end' = no peak, q at the final strain)\n");
  std::printf("%-24s %9s %9s %8s %9s %9s %9s %10s %s\n", "test", "sigma_3", "q_f", "eps_1f", "p_f",
              "sigma_1f", "q_resid", "eps_v_end", "peak");
  std::printf("%-24s %9s %9s %8s %9s %9s %9s %10s\n", "", "MPa", "MPa", "%", "MPa", "MPa", "MPa",
              "%");
  for (std::size_t i = 0; i < in.size(); ++i) {
    const an::FailurePoint& f = s.tests[i].failure;
    std::printf("%-24s %9.3f %9.3f %8.2f %9.3f %9.3f %9.3f %10.2f %s\n", in[i].label.c_str(),
                mpa(in[i].series.sigma_3_target), mpa(f.q_f), 100 * f.eps_1_f, mpa(f.p_f),
                mpa(f.sigma_1_f), mpa(f.q_residual), 100 * f.eps_v_final,
                f.peak_found ? "peak" : "end");
  }

  const an::Envelope& e = s.envelope;
  std::printf("\nFailure envelope (%d points, r2 %.4f of the DP fit)\n", e.n, e.r2);
  std::printf("  Drucker-Prager  alpha = %.4f +- %.4f      k = %.4f +- %.4f MPa\n", e.alpha,
              e.alpha_se, mpa(e.k), mpa(e.k_se));
  std::printf("  MC from DP      phi   = %.2f deg             c = %.4f MPa\n", deg(e.phi_dp),
              mpa(e.c_dp));
  std::printf("  MC direct fit   phi   = %.2f +- %.2f deg     c = %.4f +- %.4f MPa\n",
              deg(e.phi_mc), deg(e.phi_mc_se), mpa(e.c_mc), mpa(e.c_mc_se));

  std::printf("\nUnload-reload loops (Eq. 6)\n");
  std::printf("%-24s %4s %9s %9s %8s %9s %8s %7s %4s\n", "test", "loop", "p_mean", "G", "G_se", "K",
              "K_se", "r2_G", "n");
  std::printf("%-24s %4s %9s %9s %8s %9s %8s %7s\n", "", "", "MPa", "MPa", "MPa", "MPa", "MPa", "");
  for (std::size_t i = 0; i < in.size(); ++i)
    for (const an::LoopModuli& l : s.tests[i].loops)
      std::printf("%-24s %4zu %9.3f %9.1f %8.2f %9.1f %8.2f %7.4f %4d\n", in[i].label.c_str(),
                  l.loop, mpa(l.p_mean), mpa(l.G), mpa(l.G_se), mpa(l.K), mpa(l.K_se), l.r2_G, l.n);

  std::printf("\nG(p) = G_ref (p / p_ref)^m, p_ref = %.3f MPa\n", mpa(s.gp_free.p_ref));
  std::printf("  m free   G_ref = %.1f +- %.1f MPa   m = %.3f +- %.3f   (%d loops)\n",
              mpa(s.gp_free.G_ref), mpa(s.gp_free.G_ref_se), s.gp_free.m, s.gp_free.m_se,
              s.gp_free.n);
  std::printf("  m fixed  G_ref = %.1f +- %.1f MPa   m = %.3f           (%d loops)\n",
              mpa(s.gp_sqrt.G_ref), mpa(s.gp_sqrt.G_ref_se), s.gp_sqrt.m, s.gp_sqrt.n);

  std::printf(
      "\nPlastic flow on the eta_f grid: beta (Eq. 7, deg, > 90 dilative) / xi (Eq. 8, %%)\n");
  std::printf("%6s", "eta_f");
  for (const InputTest& t : in) std::printf(" %21s", t.label.c_str());
  std::printf("\n");
  const std::vector<double>& grid =
      s.tests.empty() ? std::vector<double>{} : s.tests.front().flow.eta_f_grid;
  for (std::size_t j = 0; j < grid.size(); ++j) {
    std::printf("%6.2f", grid[j]);
    for (const an::TestAnalysis& t : s.tests)
      std::printf(" %10s %10s", fmt("%.1f", t.flow.beta_deg[j]).c_str(),
                  fmt("%.3f", 100 * t.flow.xi[j]).c_str());
    std::printf("\n");
  }
}

// The column tables shared by the HDF5 file and the CSV files (SI units, angles in degrees
// where the name says so).
struct Tables {
  std::vector<std::string> failure_names = {
      "test",          "sigma_3_target_Pa", "q_f_Pa",       "eps_1_f",
      "p_f_Pa",        "sigma_1_f_Pa",      "sigma_3_f_Pa", "peak_found",
      "q_residual_Pa", "eps_v_final",       "G_flow_Pa",    "K_flow_Pa"};
  std::vector<std::vector<double>> failure;
  std::vector<std::string> envelope_names = {
      "n",          "r2",      "alpha",      "alpha_se",      "k_Pa",    "k_se_Pa",
      "phi_dp_deg", "c_dp_Pa", "phi_mc_deg", "phi_mc_se_deg", "c_mc_Pa", "c_mc_se_Pa"};
  std::vector<std::vector<double>> envelope;
  std::vector<std::string> moduli_names = {
      "test",    "sigma_3_target_Pa", "loop",     "p_mean_Pa", "G_Pa", "G_se_Pa", "K_Pa",
      "K_se_Pa", "q_min_Pa",          "q_max_Pa", "r2_G",      "r2_K", "n"};
  std::vector<std::vector<double>> moduli;
  std::vector<std::string> gp_names = {"m_fixed", "G_ref_Pa", "G_ref_se_Pa", "p_ref_Pa", "m",
                                       "m_se",    "n"};
  std::vector<std::vector<double>> gp;
  std::vector<std::string> flow_names = {"test", "sigma_3_target_Pa", "eta_f", "beta_deg", "xi"};
  std::vector<std::vector<double>> flow;
};

Tables make_tables(const std::vector<InputTest>& in, const an::SetAnalysis& s) {
  Tables t;
  t.failure.resize(t.failure_names.size());
  t.moduli.resize(t.moduli_names.size());
  t.flow.resize(t.flow_names.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    const an::TestAnalysis& a = s.tests[i];
    const an::FailurePoint& f = a.failure;
    const double s3 = in[i].series.sigma_3_target;
    const double row[] = {double(i),    s3,
                          f.q_f,        f.eps_1_f,
                          f.p_f,        f.sigma_1_f,
                          f.sigma_3_f,  double(f.peak_found),
                          f.q_residual, f.eps_v_final,
                          a.G_flow,     a.K_flow};
    for (std::size_t c = 0; c < t.failure.size(); ++c) t.failure[c].push_back(row[c]);
    for (const an::LoopModuli& l : a.loops) {
      const double r[] = {double(i), s3,      double(l.loop), l.p_mean, l.G,    l.G_se,     l.K,
                          l.K_se,    l.q_min, l.q_max,        l.r2_G,   l.r2_K, double(l.n)};
      for (std::size_t c = 0; c < t.moduli.size(); ++c) t.moduli[c].push_back(r[c]);
    }
    for (std::size_t j = 0; j < a.flow.eta_f_grid.size(); ++j) {
      const double r[] = {double(i), s3, a.flow.eta_f_grid[j], a.flow.beta_deg[j], a.flow.xi[j]};
      for (std::size_t c = 0; c < t.flow.size(); ++c) t.flow[c].push_back(r[c]);
    }
  }
  const an::Envelope& e = s.envelope;
  const double env[] = {double(e.n),   e.r2,   e.alpha,       e.alpha_se,       e.k,    e.k_se,
                        deg(e.phi_dp), e.c_dp, deg(e.phi_mc), deg(e.phi_mc_se), e.c_mc, e.c_mc_se};
  for (double v : env) t.envelope.push_back({v});
  t.gp.resize(t.gp_names.size());
  for (const an::GpFit* g : {&s.gp_free, &s.gp_sqrt}) {
    const double r[] = {
        double(g == &s.gp_sqrt), g->G_ref, g->G_ref_se, g->p_ref, g->m, g->m_se, double(g->n)};
    for (std::size_t c = 0; c < t.gp.size(); ++c) t.gp[c].push_back(r[c]);
  }
  return t;
}

void write_outputs(const std::string& dir, const std::vector<InputTest>& in,
                   const std::vector<InputFile>& files, const an::SetAnalysis& s,
                   io::Provenance prov) {
  io::ensure_directory(dir);
  const Tables t = make_tables(in, s);
  io::H5Writer h5(dir + "/analysis.h5");
  for (const InputFile& f : files)
    prov.input_yaml += "# input " + f.path + (f.scene.empty() ? "" : ", scene " + f.scene) + "\n" +
                       f.input_yaml +
                       (f.input_yaml.empty() || f.input_yaml.back() == '\n' ? "" : "\n");
  io::write_provenance(h5, "/provenance", prov);
  h5.write_attr("/", "conventions", an::series_conventions);
  h5.write_attr("/", "units", "SI (Pa, strain as a fraction); *_deg columns in degrees");
  std::string inputs;
  for (const InputFile& f : files) inputs += (inputs.empty() ? "" : "\n") + f.path;
  h5.write_attr("/", "inputs", inputs);
  // The `test` column indexes /inputs; each entry names its file and group.
  for (std::size_t i = 0; i < in.size(); ++i) {
    const std::string g = "/inputs/" + std::to_string(i);
    h5.write_attr(g, "file", in[i].file);
    h5.write_attr(g, "group", "/tests/" + in[i].group);
    h5.write_attr(g, "sigma_3_target", in[i].series.sigma_3_target);
  }
  h5.write_table("/", "failure", t.failure_names, t.failure);
  h5.write_table("/", "envelope", t.envelope_names, t.envelope);
  h5.write_table("/", "moduli", t.moduli_names, t.moduli);
  h5.write_table("/", "gp_fit", t.gp_names, t.gp);
  h5.write_table("/", "plastic_flow", t.flow_names, t.flow);
  for (const char* name : {"failure", "envelope", "moduli", "gp_fit", "plastic_flow"})
    h5.write_attr(std::string("/") + name, "conventions", an::series_conventions);
  h5.commit();

  std::string head = "# demcal analyze; " + std::string(an::series_conventions) + "\n# test: ";
  for (std::size_t i = 0; i < in.size(); ++i)
    head += (i ? ", " : "") + std::to_string(i) + " = " + in[i].file + ":" + in[i].group;
  head += "\n";
  io::write_text_atomic(dir + "/failure.csv", head + io::to_csv(t.failure_names, t.failure));
  io::write_text_atomic(dir + "/envelope.csv", head + io::to_csv(t.envelope_names, t.envelope));
  io::write_text_atomic(dir + "/moduli.csv", head + io::to_csv(t.moduli_names, t.moduli));
  io::write_text_atomic(dir + "/gp_fit.csv",
                        head + "# m_fixed 0: m fitted; 1: m held at the given value\n" +
                            io::to_csv(t.gp_names, t.gp));
  io::write_text_atomic(dir + "/plastic_flow.csv", head + io::to_csv(t.flow_names, t.flow));
}

}  // namespace

int main(int argc, char** argv) {
  std::cout << io::version_line("analyze") << std::endl;
  std::vector<std::string> paths;
  std::string out_dir;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--out") {
      if (k + 1 >= argc) return usage("--out needs a value");
      out_dir = argv[++k];
    } else if (a == "-h" || a == "--help") {
      return usage("help");
    } else if (a.starts_with("--")) {
      return usage("unknown argument " + a);
    } else {
      paths.push_back(a);
    }
  }
  if (paths.empty()) return usage("no results file given");
  try {
    if (!out_dir.empty()) io::ensure_directory(out_dir);  // before reading, not after
  } catch (const std::exception& e) {
    std::cerr << "analyze: " << e.what() << "\n";
    return io::exit_code_for(e);
  }

  std::vector<InputTest> tests;
  std::vector<InputFile> files;
  for (const std::string& p : paths) {
    try {
      read_results(p, tests, files);
    } catch (const std::exception& e) {
      std::cerr << "analyze: " << e.what() << "\n";
      return io::kExitBadInput;
    }
  }
  if (tests.empty()) {
    std::cerr << "analyze: no successful test in the input file(s)\n";
    return io::kExitBadInput;
  }
  if (files.size() > 1)
    for (InputTest& t : tests) t.label = std::to_string(t.file_index + 1) + ":" + t.group;
  std::printf("%zu test(s) from %zu file(s)\n", tests.size(), files.size());

  std::vector<exp::TriaxialSeries> series;
  for (const InputTest& t : tests) series.push_back(t.series);
  const an::SetAnalysis set = an::analyze_set(series);
  print_tables(tests, set);

  if (!out_dir.empty()) {
    try {
      write_outputs(out_dir, tests, files, set, io::make_provenance("analyze", argc, argv));
      std::cout << "\nwrote " << out_dir
                << "/analysis.h5 and failure, envelope, moduli, gp_fit, "
                   "plastic_flow .csv\n";
    } catch (const std::exception& e) {
      std::cerr << "analyze: cannot write results: " << e.what() << "\n";
      return io::kExitIoError;
    }
  }
  return io::kExitOk;
}
