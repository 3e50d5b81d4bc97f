// sensitivity: the one-at-a-time study of the paper's §4 / Table 4. Runs every point of a
// study (configs/studies/*.yaml) through the ensemble executor (several at once on threads,
// or over the ranks of `mpirun -np K sensitivity ...`), logging each finished run to
// <out>/runs.log as it finishes so a rerun skips what is done, then writes the influence
// table beside the paper's and the beta / xi curves (Figs. 15-19) as CSV, and (unless
// --no-report) the plotted page <out>/report/index.html + report.md (io/report_runner; a
// missing matplotlib only warns). Under MPI rank 0 alone reads the study's log and writes
// every file; the other ranks run points.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>

#include "demcal/ens/bytes.hpp"
#include "demcal/ens/executor.hpp"
#include "demcal/exp/analysis/envelope.hpp"
#include "demcal/exp/sensitivity/influence.hpp"
#include "demcal/exp/sensitivity/study.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/csv.hpp"
#include "demcal/io/diagnostics.hpp"
#include "demcal/io/exit_code.hpp"
#include "demcal/io/provenance.hpp"
#include "demcal/io/report_runner.hpp"

using namespace demcal;
using namespace demcal::exp::sensitivity;

namespace {

const char* kUsage =
    "usage: sensitivity --study FILE [--out DIR] [--parallel N] [--report-only] [--no-report]\n"
    "                   [--quiet]\n"
    "  Runs the study's sweeps (resumable: finished runs are read from DIR/runs.log), then\n"
    "  writes DIR/table4.md, DIR/runs.csv and DIR/fig<N>_<sweep>.csv. DIR defaults to\n"
    "  sensitivity_<study name>. --no-report: no plotted page DIR/report/index.html.\n"
    "  --parallel: runs at once (default: the study's `parallel`);\n"
    "  under `mpirun -np K`, runs at once per rank (default OMP_NUM_THREADS, else the cores\n"
    "  per rank), the runs spread over the K ranks.\n";

// One point of a study as an executor job: the study file and the point; the result is the
// point's runs.log line. Every rank loads the study itself (once per file).
constexpr const char* kPointJob = "sensitivity.point";

void add_point_jobs(ens::Executor& executor) {
  struct State {
    std::mutex lock;
    std::map<std::string, Study> studies;
    SpecimenCache specimens;
  };
  auto state = std::make_shared<State>();
  executor.add_kind(kPointJob, [state](const ens::Bytes& bytes, int) {
    ens::ByteReader r(bytes);
    const auto file = r.get<std::string>();
    RunPoint p;
    r.get(p.overrides);
    r.get(p.seed);
    r.get(p.sigma_3);
    r.get(p.key);
    const Study* st;
    {
      std::lock_guard g(state->lock);
      auto it = state->studies.find(file);
      if (it == state->studies.end()) it = state->studies.emplace(file, load_study(file)).first;
      st = &it->second;
    }
    return format_record(run_point(*st, p, state->specimens));
  });
}

struct UsageExit {};

// --parallel before anything else is parsed: MPI workers parse nothing more.
int parallel_flag(int argc, char** argv) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--parallel") {
      try {
        return std::max(0, std::stoi(argv[i + 1]));
      } catch (...) {
        return 0;  // reported by the argument parser
      }
    }
  return 0;
}

std::string fmt(double x, int prec = 3) {
  if (!std::isfinite(x)) return "nan";
  std::ostringstream o;
  o.precision(prec);
  o << x;
  return o.str();
}

std::string mark(const std::string& ours, const std::string& paper) {
  if (ours == "n/a" || paper.empty()) return "?";
  return ours == paper ? "agree" : "DIFFER";
}

}  // namespace

int run(int argc, char** argv, std::unique_ptr<ens::Executor> executor) {
  std::cout << io::version_line("sensitivity") << std::endl;
  std::string study_file, out_dir;
  int parallel = 0;
  bool report_only = false, quiet = false, make_report = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "sensitivity: " << a << " needs a value\n" << kUsage;
        throw UsageExit{};  // not exit(): the executor must release MPI workers
      }
      return argv[++i];
    };
    if (a == "--study")
      study_file = next();
    else if (a == "--out")
      out_dir = next();
    else if (a == "--parallel") {
      const std::string v = next();
      try {
        parallel = std::stoi(v);
      } catch (...) {
        parallel = 0;
      }
      if (parallel < 1) {
        std::cerr << "sensitivity: --parallel must be a whole number >= 1, got \"" << v << "\"\n";
        return 2;
      }
    } else if (a == "--report-only")
      report_only = true;
    else if (a == "--quiet")
      quiet = true;
    else if (a == "--no-report")
      make_report = false;
    else {
      std::cerr << "sensitivity: unknown argument " << a << "\n" << kUsage;
      return 2;
    }
  }
  if (study_file.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const Study st = load_study(study_file);
    if (out_dir.empty()) out_dir = "sensitivity_" + st.name;
    if (!executor) {  // not under MPI: the study says how many runs at once
      if (parallel == 0) parallel = st.parallel;
      executor = ens::make_executor(
          {.choice = ens::ExecutorOptions::Choice::threads, .threads = parallel});
      add_point_jobs(*executor);
    }
    parallel = executor->threads();
    io::ensure_directory(out_dir);
    const std::string log_file = out_dir + "/runs.log";
    std::vector<RunPoint> plan = plan_runs(st);
    MorrisDesign design;
    std::size_t morris_first = plan.size();
    if (st.morris) {
      design = morris_design(st.morris->factors.size(), st.morris->trajectories, st.morris->levels,
                             st.morris->seed);
      for (RunPoint& p : morris_runs(st, design)) plan.push_back(p);
    }

    // Finished runs from an earlier invocation.
    std::map<std::string, RunRecord> done;
    {
      std::ifstream in(log_file);
      for (std::string line; std::getline(in, line);)
        if (auto r = parse_record(line)) done[r->key] = *r;
    }
    std::vector<const RunPoint*> todo;
    for (const RunPoint& p : plan)
      if (!done.count(p.key)) todo.push_back(&p);
    std::cout << "study " << st.name << ": " << plan.size() << " runs (" << st.sweeps.size()
              << " sweeps, " << (plan.size() - morris_first) << " Morris runs, seeds";
    for (long s : st.seeds) std::cout << " " << s;
    std::cout << ", fidelity " << st.fidelity << ", sigma_3 " << st.sigma_3 / 1e6 << " MPa), "
              << plan.size() - todo.size() << " already in " << log_file << ", " << todo.size()
              << " to run, " << parallel << " at once"
              << (executor->ranks() > 1
                      ? " on each of " + std::to_string(executor->ranks()) + " MPI ranks"
                      : "")
              << std::endl;

    std::size_t ran = 0;
    if (!report_only && !todo.empty()) {
      ran = todo.size();
      const std::string study_path = std::filesystem::absolute(study_file).string();
      std::vector<ens::Bytes> jobs;
      for (const RunPoint* p : todo) {
        ens::ByteWriter w;
        w.put(study_path).put(p->overrides).put(p->seed).put(p->sigma_3).put(p->key);
        jobs.push_back(w.take());
      }
      std::size_t finished = 0;
      // On the root, as each run finishes (on any rank): a killed study keeps every run done.
      const auto on_done = [&](std::size_t k, const std::string& line) {
        {
          std::ofstream log(log_file, std::ios::app);
          log << line << '\n';
          log.flush();
          if (!log) throw std::runtime_error("cannot append to " + log_file);
        }
        ++finished;
        const auto r = parse_record(line);
        if (r) done[r->key] = *r;
        if (quiet || !r) return;
        const double el =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double eta_s = el / finished * static_cast<double>(todo.size() - finished);
        std::string what;
        if (todo[k]->sigma_3 > 0) what += "sigma_3=" + fmt(todo[k]->sigma_3 / 1e6) + " MPa ";
        for (const auto& [path, v] : todo[k]->overrides) what += path + "=" + v + " ";
        if (what.empty()) what = "base ";
        std::cout << "[" << finished << "/" << todo.size() << "] " << what << "seed " << r->seed
                  << ": " << (r->ok ? "ok" : "FAILED") << ", q_f " << fmt(r->q_f / 1e6)
                  << " MPa, G " << fmt(r->G / 1e6) << " MPa, " << fmt(r->wall_seconds) << " s"
                  << (r->ok ? "" : " (" + r->failure + ")") << "; elapsed " << fmt(el, 4)
                  << " s, about " << fmt(eta_s, 3) << " s left" << std::endl;
      };
      executor->run(kPointJob, jobs, on_done);
      if (!quiet && executor->ranks() > 1)
        for (const ens::RankWork& w : executor->work())
          std::cout << "rank " << w.rank << ": " << w.jobs << " runs, " << fmt(w.job_seconds, 4)
                    << " s in runs" << std::endl;
    }

    // Tables and curves.
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    double run_seconds = 0;
    long failed = 0, balls = 0;
    for (const RunPoint& p : plan) {
      auto it = done.find(p.key);
      if (it == done.end()) continue;
      run_seconds += it->second.wall_seconds;
      failed += it->second.ok ? 0 : 1;
      balls = std::max(balls, it->second.balls);
    }
    std::ostringstream md;
    md << "# " << st.name << ": influence of micro-parameters on beta and xi (paper Table 4)\n\n";
    md << "Command: `sensitivity --study " << study_file << " --out " << out_dir << "`";
    md << " (" << io::version_line("sensitivity") << ")\n\n";
    md << "Fidelity " << st.fidelity << ", sigma_3 = " << st.sigma_3 / 1e6
       << " MPa, unload-reload cycles " << (st.cycles ? "on" : "off") << ", seeds";
    for (long s : st.seeds) md << " " << s;
    md << "; " << plan.size() << " distinct runs (" << failed << " failed), up to " << balls
       << " balls; sum of run wall times " << fmt(run_seconds, 4) << " s (runs " << parallel
       << " at once"
       << (executor->ranks() > 1 ? " on each of " + std::to_string(executor->ranks()) + " ranks"
                                 : "")
       << "; this invocation ran " << ran << " of them in " << fmt(wall, 4) << " s).\n\n";
    md << "Rule: on the eta_f grid points in [" << st.rule.eta_lo << ", " << st.rule.eta_hi
       << "] where every run of a sweep has a value, S = mean over eta of (max - min) of the "
          "seed-mean curves; sigma = seed-to-seed standard deviation pooled over values and "
          "grid points; R = S / (d_K sigma / sqrt(n_seeds)) with d_K the expected range of K "
          "standard normals (R ~ 1: noise alone). High if R >= "
       << st.rule.high << ", Medium if R >= " << st.rule.medium << ", else Low.\n\n";
    md << "Check of the rule: R_local normalises at each grid point before averaging (the "
          "same thresholds); where the two levels differ the effect is confined to part of the "
          "eta_f range.\n\n";
    md << "| quantity | parameter | values | ours | R | S | sigma | grid pts | paper | | "
          "ours (R_local) | R_local |\n";
    md << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    std::vector<std::vector<double>> run_cols(8);
    for (int q = 0; q < 2; ++q) {
      for (std::size_t s = 0; s < st.sweeps.size(); ++s) {
        const Sweep& w = st.sweeps[s];
        std::vector<std::vector<const RunRecord*>> rec(w.values.size());
        for (std::size_t v = 0; v < w.values.size(); ++v)
          for (long seed : st.seeds) {
            auto it = done.find(point_key(st, s, v, seed));
            rec[v].push_back(it == done.end() ? nullptr : &it->second);
          }
        const Influence inf = influence(rec, q, st.rule);
        const std::string paper = q == 0 ? w.paper_beta : w.paper_xi;
        std::string vals;
        for (const std::string& v : w.values) vals += (vals.empty() ? "" : ", ") + v;
        md << "| " << (q == 0 ? "beta (deg)" : "xi") << " | " << w.label << " | " << vals << " | "
           << inf.level << " | " << fmt(inf.ratio) << " | " << fmt(inf.spread) << " | "
           << fmt(inf.sigma) << " | " << inf.grid_points << " | " << (paper.empty() ? "-" : paper)
           << " | " << mark(inf.level, paper) << " | " << inf.level_local << " | "
           << fmt(inf.ratio_local) << " |\n";
        if (q == 1) {  // curves and runs once per sweep
          const Curves cb = sweep_curves(rec, 0), cx = sweep_curves(rec, 1);
          std::vector<std::string> header{"eta_f"};
          std::vector<std::vector<double>> cols{cb.eta};
          for (std::size_t v = 0; v < w.values.size(); ++v) {
            std::string tag = w.values[v];
            for (char& c : tag)
              if (c == ' ') c = '_';
            header.insert(header.end(), {"beta_deg_mean_" + tag, "beta_deg_sd_" + tag,
                                         "xi_mean_" + tag, "xi_sd_" + tag});
            cols.insert(cols.end(), {cb.mean[v], cb.sd[v], cx.mean[v], cx.sd[v]});
          }
          const std::string name =
              (w.figure ? "fig" + std::to_string(w.figure) + "_" : "") + w.name;
          if (!cb.eta.empty()) io::write_csv(out_dir + "/" + name + ".csv", header, cols);
          for (std::size_t v = 0; v < w.values.size(); ++v)
            for (std::size_t k = 0; k < st.seeds.size(); ++k) {
              const RunRecord* r = rec[v][k];
              const double x[8] = {static_cast<double>(s),
                                   w.numeric[v],
                                   static_cast<double>(st.seeds[k]),
                                   r && r->ok ? 1.0 : 0.0,
                                   r ? r->q_f : NAN,
                                   r ? r->eps_1_f : NAN,
                                   r ? r->G : NAN,
                                   r ? r->wall_seconds : NAN};
              for (int c = 0; c < 8; ++c) run_cols[c].push_back(x[c]);
            }
        }
      }
    }
    md << "\nSweeps (index in runs.csv): ";
    for (std::size_t s = 0; s < st.sweeps.size(); ++s)
      md << s << " " << st.sweeps[s].name << " (" << st.sweeps[s].path << ")"
         << (s + 1 < st.sweeps.size() ? ", " : ".\n");
    if (st.morris) {
      // Per design point: phi, c from the envelope over its pressures (sigma_1f = sigma_3 +
      // q_f; the servo holds sigma_3 within the protocol's tolerance), G, q_f, beta and xi at
      // flow_eta from the flow_pressure test.
      const MorrisSpec& ms = *st.morris;
      const std::size_t k = ms.factors.size(), np = ms.pressures.size();
      const char* names[] = {"phi_deg", "c_kPa", "G_MPa", "q_f_MPa", "beta_deg", "xi"};
      std::vector<std::vector<double>> y(6, std::vector<double>(design.points.size(), NAN));
      for (std::size_t j = 0; j < design.points.size(); ++j) {
        std::vector<double> s3, s1;
        for (std::size_t m = 0; m < np; ++m) {
          auto it = done.find(plan[morris_first + j * np + m].key);
          if (it == done.end() || !it->second.ok) continue;
          const RunRecord& r = it->second;
          s3.push_back(ms.pressures[m]);
          s1.push_back(ms.pressures[m] + r.q_f);
          if (ms.pressures[m] != ms.flow_pressure) continue;
          y[2][j] = r.G / 1e6;
          y[3][j] = r.q_f / 1e6;
          for (std::size_t i = 0; i < r.eta.size(); ++i)
            if (std::abs(r.eta[i] - ms.flow_eta) < 1e-9) {
              y[4][j] = r.beta_deg[i];
              y[5][j] = r.xi[i];
            }
        }
        if (s3.size() >= 2) {
          const exp::analysis::Envelope e = exp::analysis::fit_envelope(s3, s1);
          y[0][j] = e.phi_mc * 180.0 / M_PI;
          y[1][j] = e.c_mc / 1e3;
        }
      }
      std::ostringstream mm;
      mm << "# " << st.name << ": Morris elementary effects\n\n";
      mm << "Command: `sensitivity --study " << study_file << " --out " << out_dir << "`\n\n";
      mm << ms.trajectories << " trajectories, " << ms.levels << " levels, design seed " << ms.seed
         << ", DEM seed " << st.seeds.front() << ", fidelity " << st.fidelity << ", "
         << design.points.size() << " design points x " << np
         << " confining pressures. phi and c: direct Mohr-Coulomb fit over the pressures; "
            "G, q_f, beta and xi (at eta_f = "
         << ms.flow_eta << ") from the " << ms.flow_pressure / 1e6
         << " MPa test. Effects are per unit of each factor's range (low -> high); mu* = mean "
            "|EE| ranks importance, sigma (standard deviation of EE) large against mu* means "
            "interaction or non-linearity. A single DEM seed: the effects include seed noise "
            "(compare the seed-to-seed sigma in table4.md).\n\n";
      mm << "| output | factor | range | mu* | mu | sigma | n |\n|---|---|---|---|---|---|---|\n";
      for (int o = 0; o < 6; ++o) {
        const std::vector<MorrisEffect> ef = morris_effects(design, k, y[o]);
        for (std::size_t i = 0; i < k; ++i) {
          const MorrisFactor& f = ms.factors[i];
          const double unit = f.dim == 0 ? 1.0 : 1e6;
          mm << "| " << names[o] << " | " << f.name << " | " << fmt(f.low / unit) << " - "
             << fmt(f.high / unit) << (f.dim == 0 ? "" : " MPa") << " | " << fmt(ef[i].mu_star)
             << " | " << fmt(ef[i].mu) << " | " << fmt(ef[i].sigma) << " | " << ef[i].n << " |\n";
        }
      }
      io::write_text_atomic(out_dir + "/morris.md", mm.str());
      std::vector<std::string> header;
      std::vector<std::vector<double>> cols;
      for (std::size_t i = 0; i < k; ++i) {
        header.push_back(ms.factors[i].name + "_unit");
        std::vector<double> c;
        for (const auto& x : design.points) c.push_back(x[i]);
        cols.push_back(c);
      }
      for (int o = 0; o < 6; ++o) {
        header.push_back(names[o]);
        cols.push_back(y[o]);
      }
      io::write_csv(out_dir + "/morris_points.csv", header, cols);
      std::cout << mm.str();
    }
    io::write_csv(out_dir + "/runs.csv",
                  {"sweep", "value_si", "seed", "ok", "q_f_Pa", "eps_1_f", "G_Pa", "wall_s"},
                  run_cols);
    if (!st.sweeps.empty()) {
      io::write_text_atomic(out_dir + "/table4.md", md.str());
      std::cout << md.str() << "wrote " << out_dir << "/table4.md, runs.csv and the curve CSVs"
                << std::endl;
    }
    if (make_report) io::report_at_end("sensitivity", out_dir);
    return failed > 0 && failed == static_cast<long>(plan.size()) ? 1 : 0;
  } catch (const io::ConfigError& e) {
    std::cerr << "sensitivity: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sensitivity: " << e.what() << std::endl;
    return io::exit_code_for(e);  // docs/exit_codes.md: an unwritable --out is 3
  }
}

int main(int argc, char** argv) {
  // Under mpirun the executor comes first: the workers only serve the root's runs, and the
  // root parses, runs and writes (and releases the workers however it ends).
  std::unique_ptr<ens::Executor> executor;
  try {
    if (ens::launched_by_mpi()) {
      executor = ens::make_executor({.threads = parallel_flag(argc, argv)});
      add_point_jobs(*executor);
      if (!executor->is_root()) {
        executor->serve();
        return 0;
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "sensitivity: " << e.what() << std::endl;
    return 1;
  }
  try {
    return run(argc, argv, std::move(executor));
  } catch (const UsageExit&) {
    return 2;
  }
}
