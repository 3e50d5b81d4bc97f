// dem_bench: the engine's speed on the peers' scene (a dense polydisperse packing under slow
// one-wall compression, /work/shared/peers/README.md): ball-steps per second, contacts and bytes
// per ball, the 2-thread speed-up, and the machine it ran on. `--make-pack` makes a packing.
// The side-by-side with LAMMPS and LIGGGHTS is bench/peers/run_peers.sh, which drives this.
#include <omp.h>
#include <sys/resource.h>
#include <sys/utsname.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bench_scene.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/exit_code.hpp"
#include "state_hash.hpp"
#include "demcal/io/provenance.hpp"

#ifndef DEMCAL_BENCH_DATA_DIR
#define DEMCAL_BENCH_DATA_DIR "bench/data"
#endif

namespace {

using namespace demcal;
using bench::Model;
using bench::Packing;

struct Options {
  std::vector<std::string> packs;  // packing files, one case size each
  std::vector<Model> models{Model::Linear, Model::LinearPbond};
  std::vector<int> threads{1, 2};
  int reps = 3;
  long warmup = 1000;
  long steps = -1;  // timed steps; -1: 20000 below 10,000 balls, else 5000 (1e8 ball-steps)
  long sample_every = 1000;
  bool morton = false;
  std::vector<long> guard_every;  // World guards' check interval per case; empty: the default
  std::string csv;
  // --make-pack
  int make_n = 0;
  unsigned seed = 1;
  std::string out;
};

const char* kUsage =
    "usage: dem_bench [--quick] [--pack FILE]... [--models linear,linear_pbond]\n"
    "                 [--threads 1,2] [--reps 3] [--warmup 1000] [--steps N]\n"
    "                 [--sample-every 1000] [--sort morton] [--guard-every 0,100]\n"
    "                 [--csv FILE]\n"
    "       dem_bench --make-pack N [--seed S] --out FILE\n"
    "Defaults: the 5,000-ball peers' packing and the 20,000-ball packing in " DEMCAL_BENCH_DATA_DIR
    ",\n"
    "both models, 1 and 2 threads, 3 repetitions (median reported), 1000 warm-up steps,\n"
    "20000 timed steps below 10,000 balls, 5000 above. --quick: 5k only (unless --pack),\n1 "
    "repetition, 20 + 100 steps. --guard-every: one case per value, the escape and energy guards\n"
    "checked every N steps (0: off; default: the engine's), to measure what they cost.\n";

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(item);
  return out;
}

Options parse(int argc, char** argv) {
  Options o;
  bool quick = false;
  auto need = [&](int& k) -> std::string {
    if (k + 1 >= argc) {
      std::cerr << argv[k] << " needs a value\n" << kUsage;
      std::exit(io::kExitBadInput);
    }
    return argv[++k];
  };
  int k = 1;
  try {
    for (; k < argc; ++k) {
      const std::string a = argv[k];
      if (a == "--quick") {
        quick = true;
      } else if (a == "--pack") {
        o.packs.push_back(need(k));
      } else if (a == "--models") {
        o.models.clear();
        for (const std::string& m : split(need(k))) {
          if (m == "linear") {
            o.models.push_back(Model::Linear);
          } else if (m == "linear_pbond") {
            o.models.push_back(Model::LinearPbond);
          } else {
            std::cerr << "unknown model '" << m << "' (linear, linear_pbond)\n";
            std::exit(io::kExitBadInput);
          }
        }
      } else if (a == "--threads") {
        o.threads.clear();
        for (const std::string& t : split(need(k))) o.threads.push_back(std::stoi(t));
      } else if (a == "--reps") {
        o.reps = std::stoi(need(k));
      } else if (a == "--warmup") {
        o.warmup = std::stol(need(k));
      } else if (a == "--steps") {
        o.steps = std::stol(need(k));
      } else if (a == "--sample-every") {
        o.sample_every = std::stol(need(k));
      } else if (a == "--sort") {
        const std::string s = need(k);
        if (s != "morton" && s != "none") {
          std::cerr << "--sort takes morton or none\n";
          std::exit(io::kExitBadInput);
        }
        o.morton = s == "morton";
      } else if (a == "--guard-every") {
        for (const std::string& g : split(need(k))) o.guard_every.push_back(std::stol(g));
      } else if (a == "--csv") {
        o.csv = need(k);
      } else if (a == "--make-pack") {
        o.make_n = std::stoi(need(k));
      } else if (a == "--seed") {
        o.seed = static_cast<unsigned>(std::stoul(need(k)));
      } else if (a == "--out") {
        o.out = need(k);
      } else if (a == "-h" || a == "--help") {
        std::cout << kUsage;
        std::exit(0);
      } else {
        std::cerr << "unknown option " << a << "\n" << kUsage;
        std::exit(io::kExitBadInput);
      }
    }
  } catch (const std::logic_error&) {  // std::stoi and friends: not a number, or out of range
    std::cerr << argv[k - 1] << ": expected a number, got \"" << argv[k] << "\"\n" << kUsage;
    std::exit(io::kExitBadInput);
  }
  const bool threads_ok =
      std::all_of(o.threads.begin(), o.threads.end(), [](int t) { return t >= 1; });
  if (o.reps < 1 || !threads_ok || o.warmup < 0 || o.steps < -1 || o.sample_every < 1) {
    std::cerr
        << "--reps, --threads and --sample-every need values >= 1, --warmup >= 0, --steps >= 0\n"
        << kUsage;
    std::exit(io::kExitBadInput);
  }
  if (o.packs.empty()) {
    o.packs = {std::string(DEMCAL_BENCH_DATA_DIR) + "/pack5k.txt"};
    if (!quick) o.packs.push_back(std::string(DEMCAL_BENCH_DATA_DIR) + "/pack20k.txt");
  }
  if (quick) {
    o.reps = 1;
    o.warmup = 20;
    o.steps = 100;
    o.sample_every = 50;
  }
  return o;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

void print_machine() {
  utsname u{};
  uname(&u);
  std::cout << io::version_line("dem_bench") << "\n"
            << "cpu: " << cpu_model() << ", " << std::thread::hardware_concurrency()
            << " logical cpus, omp_get_num_procs " << omp_get_num_procs() << "\n"
            << "compiler: " << __VERSION__ << ", OpenMP " << _OPENMP << "\n"
            << "os: " << u.sysname << " " << u.release << " " << u.machine << "\n";
}

// Bytes the World holds per ball: the arrays we can see (bodies, contact slots, adjacency) by
// capacity, plus the engine-private buffers estimated from their known sizes: per-(wall, body)
// shear history, positions at the last rebuild, the candidate pair keys (kept by World and,
// per thread, by NeighborSearch) and the neighbour grid's per-body arrays.
struct Memory {
  double visible = 0.0;    // bytes per ball
  double estimate = 0.0;   // visible + private estimate
  double wall_hist = 0.0;  // of which wall history
};

template <class T>
double cap_bytes(const std::vector<T>& v) {
  return static_cast<double>(v.capacity() * sizeof(T));
}

// Contact-slot arrays by capacity; a template so it follows the layout the engine has (torques
// as two arrays or one interleaved array, optional per-slot dashpot coefficients).
template <class Contacts>
double slot_bytes(const Contacts& C) {
  double b = cap_bytes(C.i) + cap_bytes(C.j) + cap_bytes(C.shear) + cap_bytes(C.bonded) +
             cap_bytes(C.bond_fn) + cap_bytes(C.bond_fs) + cap_bytes(C.bond_mt) +
             cap_bytes(C.bond_mb) + cap_bytes(C.force) + cap_bytes(C.fn) + cap_bytes(C.broke);
  if constexpr (requires { C.adj; }) b += cap_bytes(C.adj_start) + cap_bytes(C.adj);
  if constexpr (requires { C.torque_i; }) b += cap_bytes(C.torque_i) + cap_bytes(C.torque_j);
  if constexpr (requires { C.torque; }) b += cap_bytes(C.torque);
  if constexpr (requires { C.damp_n; }) b += cap_bytes(C.damp_n) + cap_bytes(C.damp_s);
  return b;
}

Memory memory_per_ball(const dem::World& w) {
  const dem::Bodies& B = w.bodies;
  const dem::BallContacts& C = w.contacts();
  double bodies = cap_bytes(B.pos) + cap_bytes(B.vel) + cap_bytes(B.omega) + cap_bytes(B.force) +
                  cap_bytes(B.torque) + cap_bytes(B.radius) + cap_bytes(B.density) +
                  cap_bytes(B.mass) + cap_bytes(B.inv_mass) + cap_bytes(B.inv_inertia) +
                  cap_bytes(B.flags);
  double slots = slot_bytes(C);
  const double n = static_cast<double>(B.size());
  const double n_walls = static_cast<double>(w.planes.size() + (w.cylinder ? 1 : 0));
  const double wall_hist = n_walls * n * sizeof(dem::Vec3);
  const double pairs = static_cast<double>(C.size()) * 8.0 * 2.0;  // World + per-thread copies
  const double grid = n * (4.0 + 4.0 + 4.0);                       // class, cell, bodies-by-cell
  const double at_rebuild = n * sizeof(dem::Vec3);
  Memory m;
  m.visible = (bodies + slots) / n;
  m.wall_hist = wall_hist / n;
  m.estimate = m.visible + (wall_hist + pairs + grid + at_rebuild) / n;
  return m;
}

struct Run {
  std::string pack;
  std::size_t n = 0;
  Model model = Model::Linear;
  int threads = 1;
  int rep = 0;
  long steps = 0;
  double wall_s = 0.0;
  double bsps = 0.0;                  // ball-steps per second
  double slots_per_ball = 0.0;        // contact slots (candidate pairs) / N
  double z_start = 0.0, z_end = 0.0;  // 2 x touching (or bonded) pairs / N
  double wall_contacts_per_ball = 0.0;
  long bonds = 0, bonds_broken = 0;
  long rebuilds = 0;                                   // in the timed phase
  double top_stress_mean = 0.0, top_stress_end = 0.0;  // Pa
  double kinetic = 0.0;                                // J, after the timed phase
  double cpu_s = 0.0;      // process CPU time (user + sys) of the timed phase, all threads
  double load1 = 0.0;      // 1-minute load average when the run started (other work on the host)
  std::uint64_t hash = 0;  // state_hash after the timed phase
  Memory mem;
  std::string phases = "-";  // several threads: us per step of each range's passes, the region
};

using bench::state_hash;

double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double load_average() {
  std::ifstream in("/proc/loadavg");
  double l = 0.0;
  in >> l;
  return l;
}

double wall_contacts(const dem::World& w) {
  long k = 0;
  for (std::size_t b = 0; b < w.bodies.size(); ++b)
    for (const dem::PlaneWall& p : w.planes)
      if (dot(w.bodies.pos[b] - p.point, p.normal) < w.bodies.radius[b]) ++k;
  return static_cast<double>(k) / static_cast<double>(w.bodies.size());
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

Run run_case(const Packing& packing, const std::string& tag, Model model, int threads,
             const Options& o, long steps, long guard_every) {
  omp_set_num_threads(threads);
  const bench::SceneParams q;
  Run r;
  r.pack = tag;
  r.n = packing.size();
  r.model = model;
  r.threads = threads;
  r.steps = steps;
  dem::World w = bench::make_world(packing, model, q, &r.bonds);
  if (guard_every >= 0) w.settings.guards.check_every = guard_every;
  w.step(o.warmup);
  r.z_start = w.coordination_number();
  const long rebuilds0 = w.rebuilds();
  const long broken0 = w.bonds_broken();
  double stress_sum = 0.0;
  long samples = 0;
  r.load1 = load_average();
  const double c0 = process_cpu_s();
  w.reset_thread_profile();
  const auto t0 = std::chrono::steady_clock::now();
  for (long done = 0; done < steps;) {
    const long chunk = std::min(o.sample_every, steps - done);
    w.step(chunk);
    done += chunk;
    stress_sum += w.planes[bench::kTopPlane].stress;
    ++samples;
  }
  const auto t1 = std::chrono::steady_clock::now();
  r.cpu_s = process_cpu_s() - c0;
  r.wall_s = std::chrono::duration<double>(t1 - t0).count();
  r.bsps = static_cast<double>(r.n) * static_cast<double>(steps) / r.wall_s;
  r.rebuilds = w.rebuilds() - rebuilds0;
  r.bonds_broken = w.bonds_broken() - broken0;
  r.z_end = w.coordination_number();
  r.slots_per_ball = static_cast<double>(w.contacts().size()) / static_cast<double>(r.n);
  r.wall_contacts_per_ball = wall_contacts(w);
  r.top_stress_mean = samples > 0 ? stress_sum / static_cast<double>(samples) : 0.0;
  r.top_stress_end = w.planes[bench::kTopPlane].stress;
  r.kinetic = w.energies().kinetic;
  r.mem = memory_per_ball(w);
  r.hash = state_hash(w.bodies);
  const dem::World::ThreadProfile prof = w.thread_profile();
  if (prof.steps > 0) {
    const double us = 1e6 / static_cast<double>(prof.steps);
    auto list = [&](const std::vector<double>& v) {
      std::string out;
      for (std::size_t k = 0; k < v.size(); ++k) {
        if (k > 0) out += '/';
        out += fmt("%.1f", v[k] * us);
      }
      return out;
    };
    r.phases = "contact:" + list(prof.contact_s) + ",body:" + list(prof.body_s) +
               ",region:" + fmt("%.1f", prof.region_s * us) + ",wall:" +
               fmt("%.1f", r.wall_s * 1e6 / static_cast<double>(steps));
  }
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}


int make_pack(const Options& o) {
  if (o.out.empty() || o.make_n < 2) {
    std::cerr << "--make-pack N needs N >= 2 and --out FILE\n";
    return io::kExitBadInput;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Packing p = bench::make_packing(o.make_n, o.seed, bench::SceneParams{}, std::cout);
  bench::write_packing(o.out, p);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "wrote " << o.out << " (" << p.size() << " balls, porosity " << p.porosity()
            << ") in " << s << " s\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  try {
    // The CSV's directory is checked before the runs, so none of them is lost to it.
    if (!o.csv.empty()) {
      const std::filesystem::path parent = std::filesystem::path(o.csv).parent_path();
      io::ensure_directory(parent.empty() ? "." : parent.string());
    }
    if (o.make_n > 0) return make_pack(o);
    print_machine();
    std::vector<Packing> packs;
    std::vector<std::string> tags;
    std::vector<long> guards;  // per case; -1: the engine's default
    const std::vector<long> guard_values =
        o.guard_every.empty() ? std::vector<long>{-1} : o.guard_every;
    for (const std::string& f : o.packs) {
      const Packing pack = bench::read_packing(f);
      for (long g : guard_values) {
        packs.push_back(pack);
        if (o.morton) bench::morton_sort(packs.back());
        tags.push_back(f.substr(f.find_last_of('/') + 1) +
                       (g >= 0 ? "@guard_every=" + std::to_string(g) : ""));
        guards.push_back(g);
      }
      std::cout << "packing " << f << ": " << packs.back().size() << " balls, porosity "
                << fmt("%.4f", packs.back().porosity()) << (o.morton ? ", Morton-sorted" : "")
                << "\n";
    }
    std::cout << "scene: kn 2e6 N/m, ks 2/7 kn (direct), mu 0.5 (walls 0), beta_n 0.0926, "
                 "beta_s 0.0866, beta_n(wall) 0.131, no local damping, no gravity, dt 1.5e-6 s, "
                 "skin 1 mm, top wall in at 0.02 m/s; warm-up "
              << o.warmup << " steps; median of " << o.reps << "\n";
    std::vector<Run> runs;
    // Interleaved like the peers' run_bench.sh: repetition outermost.
    for (int rep = 1; rep <= o.reps; ++rep)
      for (std::size_t p = 0; p < packs.size(); ++p)
        for (Model m : o.models)
          for (int t : o.threads) {
            const long steps = o.steps > 0 ? o.steps : (packs[p].size() < 10000 ? 20000 : 5000);
            Run r = run_case(packs[p], tags[p], m, t, o, steps, guards[p]);
            r.rep = rep;
            std::printf(
                "RUN pack=%s N=%zu model=%s threads=%d rep=%d steps=%ld wall_s=%.4f "
                "bsps=%.4e slots_per_ball=%.3f Z_start=%.4f Z_end=%.4f wall_contacts_per_ball=%.3f "
                "bonds=%ld broken=%ld rebuilds=%ld top_stress_mean_Pa=%.6e "
                "top_stress_end_Pa=%.6e KE_J=%.6e bytes_per_ball=%.0f cpu_s=%.4f load1=%.2f "
                "state=%016llx phases_us=%s\n",
                r.pack.c_str(), r.n, bench::model_name(r.model), r.threads, r.rep, r.steps,
                r.wall_s, r.bsps, r.slots_per_ball, r.z_start, r.z_end, r.wall_contacts_per_ball,
                r.bonds, r.bonds_broken, r.rebuilds, r.top_stress_mean, r.top_stress_end, r.kinetic,
                r.mem.estimate, r.cpu_s, r.load1, static_cast<unsigned long long>(r.hash),
                r.phases.c_str());
            std::fflush(stdout);
            runs.push_back(r);
          }
    if (!o.csv.empty()) {
      std::ostringstream csv;
      csv << "pack,N,model,threads,rep,steps,wall_s,bsps,slots_per_ball,z_start,z_end,"
             "wall_contacts_per_ball,bonds,broken,rebuilds,top_stress_mean_Pa,top_stress_end_Pa,"
             "KE_J,bytes_visible,bytes_estimate,cpu_s,load1\n";
      for (const Run& r : runs)
        csv << r.pack << ',' << r.n << ',' << bench::model_name(r.model) << ',' << r.threads << ','
            << r.rep << ',' << r.steps << ',' << r.wall_s << ',' << r.bsps << ','
            << r.slots_per_ball << ',' << r.z_start << ',' << r.z_end << ','
            << r.wall_contacts_per_ball << ',' << r.bonds << ',' << r.bonds_broken << ','
            << r.rebuilds << ',' << r.top_stress_mean << ',' << r.top_stress_end << ',' << r.kinetic
            << ',' << r.mem.visible << ',' << r.mem.estimate << ',' << r.cpu_s << ',' << r.load1
            << '\n';
      io::write_text_atomic(o.csv, csv.str());
    }
    // Summary: medians per (pack, model, threads); speed-up against the 1-thread median.
    std::cout
        << "\n| N | model | threads | steps | wall s median (min-max) | ball-steps/s median | "
           "ball-steps per CPU-s median | "
           "speed-up | efficiency | slots/ball | Z start->end | wall contacts/ball | "
           "rebuilds | top-wall stress mean (end) kPa | bytes/ball visible (est. total, of "
           "which wall history) |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    std::map<std::string, double> one_thread;
    for (std::size_t p = 0; p < packs.size(); ++p)
      for (Model m : o.models)
        for (int t : o.threads) {
          std::vector<double> wall, bsps, per_cpu;
          const Run* last = nullptr;
          for (const Run& r : runs)
            if (r.pack == tags[p] && r.model == m && r.threads == t) {
              wall.push_back(r.wall_s);
              bsps.push_back(r.bsps);
              per_cpu.push_back(static_cast<double>(r.n * r.steps) / r.cpu_s);
              last = &r;
            }
          if (!last) continue;
          const double w_med = median(wall);
          const std::string key = tags[p] + bench::model_name(m);
          if (t == 1) one_thread[key] = w_med;
          std::string speedup = "-", eff = "-";
          if (t > 1 && one_thread.count(key)) {
            const double s = one_thread[key] / w_med;
            speedup = fmt("%.2f", s);
            eff = fmt("%.0f %%", 100.0 * s / t);
          }
          std::cout << "| " << last->n
                    << (guards[p] >= 0 ? " (guard_every " + std::to_string(guards[p]) + ")" : "")
                    << " | " << bench::model_name(m) << " | " << t << " | " << last->steps << " | "
                    << fmt("%.2f", w_med) << " ("
                    << fmt("%.2f", *std::min_element(wall.begin(), wall.end())) << "-"
                    << fmt("%.2f", *std::max_element(wall.begin(), wall.end())) << ") | "
                    << fmt("%.3g", median(bsps)) << " | " << fmt("%.3g", median(per_cpu)) << " | "
                    << speedup << " | " << eff << " | " << fmt("%.2f", last->slots_per_ball)
                    << " | " << fmt("%.2f", last->z_start) << "->" << fmt("%.2f", last->z_end)
                    << " | " << fmt("%.2f", last->wall_contacts_per_ball) << " | " << last->rebuilds
                    << " | " << fmt("%.1f", last->top_stress_mean / 1e3) << " ("
                    << fmt("%.1f", last->top_stress_end / 1e3) << ") | "
                    << fmt("%.0f", last->mem.visible) << " (" << fmt("%.0f", last->mem.estimate)
                    << ", " << fmt("%.0f", last->mem.wall_hist) << ") |\n";
        }
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    std::cout << "\npeak RSS of this process: " << fmt("%.1f", u.ru_maxrss / 1024.0) << " MB\n";
  } catch (const std::exception& e) {
    std::cerr << "dem_bench: " << e.what() << "\n";
    return io::exit_code_for(e);
  }
  return 0;
}
