// fidelity_study: run time against error (issue 7). For each setting of a study file (a
// fidelity level and scene overrides) and each seed, generates one specimen and runs the CTC
// test at every confining pressure (stopping after the peak, with unload-reload loops when the
// study wants G), then compares q_f, phi, c and G with the reference setting, with the
// seed-to-seed spread beside each error, and marks the time/error Pareto front. Writes
// DIR/runs.csv, DIR/fidelity.csv (read by `report DIR`, figures.fidelity_chart) and
// DIR/README.md. The study file and the arithmetic are in demcal/exp/fidelity/.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "demcal/exp/analysis/analyze.hpp"
#include "demcal/exp/fidelity/study.hpp"
#include "demcal/exp/fidelity/tally.hpp"
#include "demcal/exp/specimen.hpp"
#include "demcal/exp/triaxial.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/exit_code.hpp"
#include "demcal/io/provenance.hpp"

using namespace demcal;
using namespace demcal::exp::fidelity;

namespace {

const char* kUsage =
    "usage: fidelity_study --study FILE --out DIR [--only-reference] [--skip-reference]\n"
    "                      [--reference-csv RUNS.csv] [--threads N]\n"
    "  Runs every setting of the study (each seed: one specimen, every pressure), writes\n"
    "  DIR/runs.csv (one line per run), DIR/fidelity.csv (one line per setting: time, errors\n"
    "  against the reference with seed-to-seed sd, Pareto front) and DIR/README.md.\n"
    "  --only-reference   run the reference setting alone\n"
    "  --reference-csv F  take the reference runs from an earlier runs.csv (not rerun)\n"
    "  --skip-reference   do not run the reference (errors are then nan unless\n"
    "                     --reference-csv gives it)\n"
    "  --threads N        runs at once (default 2); each run's engine uses one thread\n";

int usage(const std::string& why) {
  std::cerr << "fidelity_study: " << why << "\n" << kUsage;
  return io::kExitBadInput;
}

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string fmt(const char* f, double v) {
  if (!std::isfinite(v)) return "nan";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// The records of one setting: per seed one specimen, then every (seed, pressure) run, both
// phases spread over `threads` with one engine thread per run (no oversubscription).
std::vector<RunRecord> run_setting(const Study& st, const Setting& set, int threads, int* done,
                                   int total) {
  const auto t0 = Clock::now();
  const std::size_t ns = set.seeds.size(), np = st.pressures.size();
  std::vector<exp::Scene> scenes;
  for (long seed : set.seeds) scenes.push_back(setting_scene(st, set, seed, 1));
  std::vector<std::shared_ptr<const exp::Specimen>> specs(ns);
  std::vector<std::string> gen_failure(ns);
  std::vector<double> gen_s(ns, 0.0);
#pragma omp parallel for schedule(dynamic) num_threads(threads)
  for (std::size_t k = 0; k < ns; ++k) {
    const auto g0 = Clock::now();
    try {
      specs[k] = exp::generate_specimen(scenes[k]);
    } catch (const std::exception& e) {  // an exception must not leave the parallel region
      gen_failure[k] = std::string("specimen generation failed: ") + e.what();
    }
    gen_s[k] = seconds_since(g0);
  }
  std::vector<RunRecord> out(ns * np);
#pragma omp parallel for schedule(dynamic) num_threads(threads)
  for (std::size_t j = 0; j < ns * np; ++j) {
    const std::size_t k = j / np, i = j % np;
    RunRecord& r = out[j];
    r.setting = set.label;
    r.level = set.level;
    r.seed = set.seeds[k];
    r.sigma_3 = st.pressures[i];
    r.generation_s = gen_s[k];
    r.start_s = seconds_since(t0);
    if (!specs[k]) {
      r.failure = gen_failure[k];
    } else {
      exp::TriaxialRequest req;
      req.sigma_3 = st.pressures[i];
      req.cycles = st.cycles;
      req.stop_after_peak = true;
      try {
        const exp::TriaxialResult res = exp::run_triaxial(scenes[k], req, specs[k]);
        r.ok = res.ok;
        r.failure = res.failure;
        r.steps = res.summary.steps;
        r.balls = res.summary.balls;
        r.wall_s = res.summary.wall_seconds;
        if (res.ok) {
          const exp::analysis::TestAnalysis a = exp::analysis::analyze_test(res.series);
          r.q_f = res.summary.q_f;
          r.eps_1_f = res.summary.eps_1_f;
          r.sigma_3_f = a.failure.sigma_3_f;
          r.sigma_1_f = a.failure.sigma_1_f;
          double sum = 0;
          for (const exp::analysis::LoopModuli& l : a.loops)
            if (std::isfinite(l.G) && l.G > 0) {
              sum += l.G;
              ++r.loops;
            }
          r.G = r.loops > 0 ? sum / r.loops : std::nan("");
        }
      } catch (const std::exception& e) {
        r.ok = false;
        r.failure = e.what();
      }
    }
    r.end_s = seconds_since(t0);
#pragma omp critical(fidelity_progress)
    {
      ++*done;
      if (r.ok)
        std::printf(
            "  [%d/%d] %s %s seed %ld sigma_3 %.2f MPa: q_f %.3f MPa, G %.0f MPa, %ld "
            "balls, %ld steps, %.1f s\n",
            *done, total, set.level.c_str(), set.label.c_str(), r.seed, r.sigma_3 / 1e6,
            r.q_f / 1e6, r.G / 1e6, r.balls, r.steps, r.wall_s);
      else
        std::printf("  [%d/%d] %s %s seed %ld sigma_3 %.2f MPa: FAILED: %s\n", *done, total,
                    set.level.c_str(), set.label.c_str(), r.seed, r.sigma_3 / 1e6,
                    r.failure.c_str());
      std::fflush(stdout);
    }
  }
  return out;
}

std::string seeds_text(const std::vector<long>& seeds) {
  std::string s;
  for (long x : seeds) {
    if (!s.empty()) s += ' ';
    s += std::to_string(x);
  }
  return s;
}

struct Row {
  SettingSummary s;
  Errors e;
  bool reference = false, pareto = false;
};

std::string fidelity_csv(const std::vector<Row>& rows, const std::vector<std::string>& comments) {
  std::ostringstream o;
  for (const std::string& c : comments) o << "# " << c << "\n";
  o << "level,setting,seeds,balls,wall_s,sd_wall_s,generation_s,span_s,speedup,err_q_f_pct,sd_q_f_"
       "pct,"
       "ref_sd_q_f_pct,err_phi_deg,sd_phi_deg,ref_sd_phi_deg,err_c_kPa,sd_c_kPa,ref_sd_c_kPa,"
       "err_G_pct,sd_G_pct,ref_sd_G_pct,phi_deg,c_kPa,runs,failed,pareto\n";
  for (const Row& r : rows) {
    const Errors& e = r.e;
    auto g = [](double v) { return fmt("%.6g", v); };
    o << r.s.level << ',' << r.s.setting << ',' << seeds_text(r.s.seeds) << ','
      << fmt("%.0f", r.s.balls) << ',' << g(r.s.wall_s.mean) << ',' << g(r.s.wall_s.sd) << ','
      << g(r.s.generation_s.mean) << ',' << g(r.s.span_s) << ',' << g(e.speedup) << ','
      << g(e.q_f_pct) << ',' << g(e.sd_q_f_pct) << ',' << g(e.ref_sd_q_f_pct) << ',' << g(e.phi_deg)
      << ',' << g(e.sd_phi_deg) << ',' << g(e.ref_sd_phi_deg) << ',' << g(e.c_kPa) << ','
      << g(e.sd_c_kPa) << ',' << g(e.ref_sd_c_kPa) << ',' << g(e.G_pct) << ',' << g(e.sd_G_pct)
      << ',' << g(e.ref_sd_G_pct) << ',' << g(r.s.phi_deg.mean) << ',' << g(r.s.c_kPa.mean) << ','
      << r.s.runs << ',' << r.s.failed << ',' << (r.pareto ? 1 : 0) << "\n";
  }
  return o.str();
}

// "v ± sd", the spread in fsd if given (a signed value's spread is printed unsigned).
std::string pm(const char* f, double v, double sd, const char* fsd = nullptr) {
  return fmt(f, v) + (std::isfinite(sd) ? " ± " + fmt(fsd ? fsd : f, sd) : "");
}

std::string readme(const Study& st, const std::vector<Row>& rows, const Row* ref,
                   const std::string& ref_source, const std::string& command,
                   const std::string& version, double seconds, int threads) {
  std::ostringstream m;
  m << "# Fidelity study `" << st.name << "`: run time against error\n\n"
    << "Study file `" << st.file << "`, scene `" << st.scene_file << "`; confining pressures";
  for (double p : st.pressures) m << " " << p / 1e6;
  m << " MPa; every test stops after its peak" << (st.cycles ? ", with unload-reload loops" : "")
    << ". " << version << ". This run took " << fmt("%.0f", seconds) << " s on " << threads
    << " thread(s).\n\n";
  if (ref)
    m << "Reference: `" << ref->s.level << "` (" << ref->s.setting << "), seeds "
      << seeds_text(ref->s.seeds) << " (" << ref_source << "); phi "
      << fmt("%.2f", ref->s.phi_deg.mean) << " deg, c " << fmt("%.1f", ref->s.c_kPa.mean)
      << " kPa, " << fmt("%.1f", ref->s.wall_s.mean) << " s per set.\n\n";
  else
    m << "No reference (run with --skip-reference and no --reference-csv): errors are nan.\n\n";
  m << "How to read it:\n\n"
    << "- **time** (`wall_s`): one triaxial set (every pressure) of one seed, as its serial cost: "
       "the specimen's generation plus the wall time of each run, each run on one engine "
       "thread; the mean over seeds. `generation_s` is the generation's part (a calibration "
       "reuses the specimen across evaluations). `span_s` is the elapsed time of the setting's "
       "work "
       "divided by its seeds, with runs "
    << threads << " at a time. The machine is shared, so times carry its load.\n"
    << "- **errors**: against the reference's means over its seeds. q_f and G: the mean over "
       "the pressures (where both have a value) of |x - x_ref| / x_ref; phi and c (Mohr-Coulomb "
       "fit through each seed's "
       "failure points): |mean - mean_ref|. G is the mean of a run's loop moduli.\n"
    << "- **± sd**: the setting's seed-to-seed standard deviation in the error's unit (for q_f "
       "and G: sd / x_ref, averaged over the pressures); an error below about that spread is "
       "not resolved by these seeds. The reference's own spread is in its row.\n"
    << "- **Pareto**: no other setting is both at most as slow and at most as wrong in phi "
       "(and better in one).\n\n";
  m << "| level | setting | seeds | balls | time per set (s) | speed-up | q_f error (%) | phi "
       "error (deg) | c error (kPa) | G error (%) | Pareto | failed runs |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    const Errors& e = r.e;
    if (r.reference)
      m << "| " << r.s.level << " | **" << r.s.setting << "** (reference) | "
        << seeds_text(r.s.seeds) << " | " << fmt("%.0f", r.s.balls) << " | "
        << pm("%.1f", r.s.wall_s.mean, r.s.wall_s.sd) << " | 1 | 0 ± "
        << fmt("%.2f", e.ref_sd_q_f_pct) << " | 0 ± " << fmt("%.2f", e.ref_sd_phi_deg) << " | 0 ± "
        << fmt("%.1f", e.ref_sd_c_kPa) << " | 0 ± " << fmt("%.1f", e.ref_sd_G_pct) << " | "
        << (r.pareto ? "yes" : "") << " | " << r.s.failed << " |\n";
    else
      m << "| " << r.s.level << " | " << r.s.setting << " | " << seeds_text(r.s.seeds) << " | "
        << fmt("%.0f", r.s.balls) << " | " << pm("%.1f", r.s.wall_s.mean, r.s.wall_s.sd) << " | "
        << fmt("%.1f", e.speedup) << " | " << pm("%.2f", e.q_f_pct, e.sd_q_f_pct) << " | "
        << pm("%.2f", e.phi_deg, e.sd_phi_deg) << " | " << pm("%.1f", e.c_kPa, e.sd_c_kPa) << " | "
        << pm("%.1f", e.G_pct, e.sd_G_pct) << " | " << (r.pareto ? "yes" : "") << " | "
        << r.s.failed << " |\n";
  }
  m << "\nphi and c as signed differences from the reference (setting - reference) ± the "
       "standard error of the difference, sqrt(sd^2 / n + sd_ref^2 / n_ref):\n\n"
       "| level | setting | phi (deg) | c (kPa) |\n|---|---|---|---|\n";
  for (const Row& r : rows)
    if (!r.reference)
      m << "| " << r.s.level << " | " << r.s.setting << " | "
        << pm("%+.2f", r.e.phi_diff_deg, r.e.se_phi_deg, "%.2f") << " | "
        << pm("%+.1f", r.e.c_diff_kPa, r.e.se_c_kPa, "%.1f") << " |\n";
  m << "\nThe values behind the errors (mean ± sd over seeds):\n\n| level | setting |";
  for (double p : st.pressures) m << " q_f at " << p / 1e6 << " MPa (MPa) |";
  m << " phi (deg) | c (kPa) |";
  for (double p : st.pressures) m << " G at " << p / 1e6 << " MPa (MPa) |";
  m << " span per set (s) |\n|---|---|";
  for (std::size_t k = 0; k < 2 * st.pressures.size() + 3; ++k) m << "---|";
  m << "\n";
  for (const Row& r : rows) {
    m << "| " << r.s.level << " | " << r.s.setting << " |";
    for (const MeanSd& q : r.s.q_f) m << " " << pm("%.3f", q.mean / 1e6, q.sd / 1e6) << " |";
    m << " " << pm("%.2f", r.s.phi_deg.mean, r.s.phi_deg.sd) << " | "
      << pm("%.1f", r.s.c_kPa.mean, r.s.c_kPa.sd) << " |";
    for (const MeanSd& g : r.s.G) m << " " << pm("%.0f", g.mean / 1e6, g.sd / 1e6) << " |";
    m << " " << fmt("%.1f", r.s.span_s) << " |\n";
  }
  m << "\nRegenerate (`runs.csv` holds every run; `report DIR` draws the chart from "
       "`fidelity.csv`):\n\n```\ncmake --build --preset release --target fidelity_study\n"
    << command << "\n```\n";
  return m.str();
}

}  // namespace

int main(int argc, char** argv) {
  std::string study_file, out_dir, reference_csv;
  bool only_reference = false, skip_reference = false;
  int threads = 2;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&]() -> const char* { return k + 1 < argc ? argv[++k] : nullptr; };
    if (a == "--study" || a == "--out" || a == "--reference-csv" || a == "--threads") {
      const char* v = value();
      if (!v) return usage(a + " needs a value");
      if (a == "--study") study_file = v;
      if (a == "--out") out_dir = v;
      if (a == "--reference-csv") reference_csv = v;
      if (a == "--threads") {
        std::size_t used = 0;
        try {
          threads = std::stoi(v, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != std::string(v).size() || threads < 1 || threads > 256)
          return usage("--threads: needs an integer in [1, 256], got " + std::string(v));
      }
    } else if (a == "--only-reference") {
      only_reference = true;
    } else if (a == "--skip-reference") {
      skip_reference = true;
    } else if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      return io::kExitOk;
    } else {
      return usage("unknown argument " + a);
    }
  }
  if (study_file.empty()) return usage("--study is required");
  if (out_dir.empty()) return usage("--out is required");
  if (only_reference && (skip_reference || !reference_csv.empty()))
    return usage(
        "--only-reference runs the reference; it cannot be combined with "
        "--skip-reference or --reference-csv");
  const std::string version = io::version_line("fidelity_study");
  std::cout << version << std::endl;
  const io::Provenance prov = io::make_provenance("fidelity_study", argc, argv);

  Study st;
  try {
    st = load_study(study_file);
  } catch (const std::exception& e) {
    std::cerr << "fidelity_study: " << e.what() << "\n";
    return io::kExitBadInput;
  }
  const Setting& ref = st.settings[st.reference];
  // The reference runs of an earlier study: every seed and pressure of the reference setting.
  std::vector<RunRecord> records;
  if (!reference_csv.empty()) {
    try {
      for (const RunRecord& r : parse_runs_csv(io::read_text_file(reference_csv), reference_csv))
        if (r.setting == ref.label && r.level == ref.level) records.push_back(r);
      for (long seed : ref.seeds)
        for (double p : st.pressures) {
          bool found = false;
          for (const RunRecord& r : records)
            found = found || (r.seed == seed && std::abs(r.sigma_3 - p) <= 1e-9 * p);
          if (!found)
            throw std::runtime_error(reference_csv + ": no run of the reference (" + ref.level +
                                     ", " + ref.label + ") for seed " + std::to_string(seed) +
                                     " at " + fmt("%g", p / 1e6) + " MPa");
        }
    } catch (const std::exception& e) {
      std::cerr << "fidelity_study: --reference-csv: " << e.what() << "\n";
      return io::kExitBadInput;
    }
  }
  try {
    io::ensure_directory(out_dir);
  } catch (const std::exception& e) {
    std::cerr << "fidelity_study: " << e.what() << "\n";
    return io::exit_code_for(e);
  }

  const bool run_reference = !skip_reference && reference_csv.empty();
  std::vector<const Setting*> todo;
  for (const Setting& s : st.settings)
    if (s.reference ? run_reference : !only_reference) todo.push_back(&s);
  int total = 0, done = 0;
  for (const Setting* s : todo) total += static_cast<int>(s->seeds.size() * st.pressures.size());
  std::printf("study %s: %zu setting(s), %d run(s), %d at a time (%u cores)\n", st.name.c_str(),
              todo.size(), total, threads, std::thread::hardware_concurrency());
  const auto t0 = Clock::now();
  try {
    for (const Setting* s : todo) {
      const std::vector<RunRecord> r = run_setting(st, *s, threads, &done, total);
      records.insert(records.end(), r.begin(), r.end());
    }
  } catch (const std::exception& e) {  // a scene that does not build (checked at load already)
    std::cerr << "fidelity_study: " << e.what() << "\n";
    return io::exit_code_for(e);
  }
  const double seconds = seconds_since(t0);

  // One row per setting that has records, in the study's order.
  const bool have_ref = run_reference || !reference_csv.empty();
  const SettingSummary ref_sum = summarize(records, ref.label, ref.level, ref.seeds, st.pressures);
  std::vector<Row> rows;
  for (const Setting& s : st.settings) {
    if (s.reference ? !have_ref : only_reference) continue;
    Row row;
    row.s = summarize(records, s.label, s.level, s.seeds, st.pressures);
    row.reference = s.reference;
    if (have_ref) row.e = compare(row.s, ref_sum);  // else every error stays NaN
    rows.push_back(row);
  }
  std::vector<double> time, err;
  for (const Row& r : rows) {
    time.push_back(r.s.wall_s.mean);
    err.push_back(r.e.phi_deg);
  }
  const std::vector<bool> front = pareto_front(time, err);
  for (std::size_t k = 0; k < rows.size(); ++k) rows[k].pareto = front[k];

  const std::string ref_source = !reference_csv.empty() ? "runs from " + reference_csv : "run here";
  std::vector<std::string> comments{
      "fidelity study " + st.name + " (" + st.file + "), scene " + st.scene_file,
      "reference: " + ref.level + " (" + ref.label + "), seeds " + seeds_text(ref.seeds) + ", " +
          (have_ref ? ref_source : "not available: errors are nan"),
      "seeds: " + seeds_text(st.seeds),
      "git: " + prov.git_revision,
      "command: " + prov.command_line,
      "wall_s: one set (generation + every pressure, one engine thread per run), mean over "
      "seeds; err_* against the reference means; sd_* the setting's seed-to-seed sd, ref_sd_* "
      "the reference's; pareto: front of wall_s against err_phi_deg"};
  int failed = 0;
  for (const RunRecord& r : records) failed += !r.ok;
  try {
    io::write_text_atomic(out_dir + "/runs.csv", runs_csv(records));
    io::write_text_atomic(out_dir + "/fidelity.csv", fidelity_csv(rows, comments));
    const Row* ref_row = nullptr;
    for (const Row& r : rows)
      if (r.reference) ref_row = &r;
    io::write_text_atomic(
        out_dir + "/README.md",
        readme(st, rows, ref_row, ref_source, prov.command_line, version, seconds, threads));
  } catch (const std::exception& e) {
    std::cerr << "fidelity_study: cannot write the results: " << e.what() << "\n";
    return io::kExitIoError;
  }
  std::printf("%d run(s) in %.1f s, %d failed; wrote %s/{runs.csv,fidelity.csv,README.md}\n", total,
              seconds, failed, out_dir.c_str());
  for (const Row& r : rows)
    std::printf(
        "  %-8s %-16s %8.1f s/set  err q_f %6.2f %%  phi %5.2f deg  c %6.1f kPa  G "
        "%6.1f %%%s\n",
        r.s.level.c_str(), r.s.setting.c_str(), r.s.wall_s.mean, r.e.q_f_pct, r.e.phi_deg,
        r.e.c_kPa, r.e.G_pct, r.pareto ? "  pareto" : "");
  return io::kExitOk;
}
