// Study config, run plan, log records and the run of one point.
#include "demcal/exp/sensitivity/study.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "demcal/exp/analysis/analyze.hpp"
#include "demcal/exp/triaxial.hpp"
#include "demcal/io/config_node.hpp"
#include "demcal/io/units.hpp"

namespace demcal::exp::sensitivity {

namespace {

const std::vector<std::string> kLevels{"High", "Medium", "Low"};

// A sweep value in SI: a number, or a pressure, length or density with its unit.
double value_si(const std::string& text) {
  if (auto x = io::parse_number(text)) return *x;
  std::string why;
  for (io::Dim d : {io::Dim::Pressure, io::Dim::Length, io::Dim::Density})
    if (auto x = io::parse_quantity(text, d, &why)) return *x;
  throw std::invalid_argument(why);
}

std::string join_key(const Study& st, const std::map<std::string, std::string>& ov, long seed,
                     double sigma_3 = 0.0) {
  std::ostringstream k;
  k.precision(17);
  k << "fidelity=" << st.fidelity << "|sigma_3=" << (sigma_3 > 0 ? sigma_3 : st.sigma_3)
    << "|cycles=" << st.cycles << "|stop=" << st.stop_after_peak;
  for (const auto& [p, v] : ov) k << "|" << p << "=" << v;
  k << "|seed=" << seed;
  return k.str();
}

// The base scene's text at a path (a sweep value equal to it is the base point).
std::string base_text(const Study& st, const std::string& path) {
  const YAML::Node doc = YAML::LoadFile(st.scene_file);
  return io::get_scalar_by_path(doc, path);
}

}  // namespace

Study load_study(const std::string& file) {
  io::Diagnostics diag;
  const io::ConfigNode root = io::load_config_file(file, diag);
  Study st;
  st.file = file;
  st.name = root.string("name");
  st.scene_file = study_scene_file(root, file, diag);
  st.fidelity = root.choice_or("fidelity", fidelity_names(), "ci");
  st.sigma_3 = root.quantity("sigma_3", io::Dim::Pressure, io::Range::positive());
  st.cycles = root.boolean_or("cycles", true);
  st.stop_after_peak = root.boolean_or("stop_after_peak", true);
  for (double s : root.number_list("seeds", io::Range::closed(0, 1e12)))
    st.seeds.push_back(std::lround(s));
  if (st.seeds.empty()) diag.error(root.path_of("seeds"), "at least one seed is needed");
  st.parallel = static_cast<int>(root.integer_or("parallel", 2, io::Range::closed(1, 256)));
  if (auto r = root.optional_child("influence_rule")) {
    st.rule.eta_lo = r->number_or("eta_lo", 0.3, io::Range::closed(0, 1));
    st.rule.eta_hi = r->number_or("eta_hi", 0.95, io::Range::closed(0, 1));
    st.rule.medium = r->number_or("medium", 2.0, io::Range::positive());
    st.rule.high = r->number_or("high", 4.0, io::Range::positive());
    if (!(st.rule.eta_lo < st.rule.eta_hi))
      diag.error(r->path_of("eta_lo"), "must be below eta_hi");
    if (!(st.rule.medium < st.rule.high)) diag.error(r->path_of("medium"), "must be below high");
  }
  YAML::Node scene_doc;
  if (std::filesystem::exists(st.scene_file)) scene_doc = YAML::LoadFile(st.scene_file);
  if (auto m = root.optional_child("morris")) {
    MorrisSpec ms;
    ms.trajectories =
        static_cast<int>(m->integer_or("trajectories", 4, io::Range::closed(2, 1000)));
    ms.levels = static_cast<int>(m->integer_or("levels", 4, io::Range::closed(2, 100)));
    if (ms.levels % 2 != 0) diag.error(m->path_of("levels"), "must be even (Morris' Delta)");
    ms.seed = static_cast<std::uint64_t>(m->integer_or("seed", 1, io::Range::closed(0, 1e15)));
    ms.pressures =
        m->quantity_list("confining_pressures", io::Dim::Pressure, io::Range::positive());
    if (ms.pressures.size() < 2)
      diag.error(m->path_of("confining_pressures"), "phi and c need at least two pressures");
    ms.flow_pressure =
        m->quantity_or("flow_pressure", io::Dim::Pressure, st.sigma_3, io::Range::positive());
    if (std::find(ms.pressures.begin(), ms.pressures.end(), ms.flow_pressure) == ms.pressures.end())
      diag.error(m->path_of("flow_pressure"), "must be one of confining_pressures");
    ms.flow_eta = m->number_or("flow_eta", 0.9, io::Range::closed(0.05, 1.0));
    const std::vector<io::ConfigNode> fs = m->list("factors");
    for (std::size_t k = 0; k < fs.size(); ++k) {
      MorrisFactor f;
      f.name = fs[k].string("name");
      f.path = fs[k].string("path");
      const std::string lo = fs[k].string("low"), hi = fs[k].string("high");
      f.dim = io::parse_number(lo) ? 0 : static_cast<int>(io::Dim::Pressure);
      try {
        f.low = value_si(lo);
        f.high = value_si(hi);
      } catch (const std::exception& e) {
        diag.error(fs[k].path_of("low"), std::string("not a number or pressure: ") + e.what());
      }
      if (!(f.high > f.low)) diag.error(fs[k].path_of("high"), "must be above low");
      if (scene_doc && !f.path.empty() && !io::has_path(scene_doc, f.path))
        diag.error(fs[k].path_of("path"), "the scene has no value at \"" + f.path + "\"");
      ms.factors.push_back(f);
    }
    if (ms.factors.size() < 2) diag.error(m->path_of("factors"), "at least two factors");
    st.morris = ms;
  }
  const std::vector<io::ConfigNode> sweeps =
      st.morris ? root.list_or_empty("sweeps") : root.list("sweeps");
  for (std::size_t k = 0; k < sweeps.size(); ++k) {
    const io::ConfigNode& s = sweeps[k];
    Sweep w;
    w.name = s.string("name");
    w.label = s.string_or("label", w.name);
    w.path = s.string("path");
    w.figure = static_cast<int>(s.integer_or("figure", 0, io::Range::closed(0, 1000)));
    w.paper_beta = s.choice_or("paper_beta", kLevels, "");
    w.paper_xi = s.choice_or("paper_xi", kLevels, "");
    if (scene_doc && !w.path.empty() && !io::has_path(scene_doc, w.path))
      diag.error(s.path_of("path"), "the scene has no value at \"" + w.path + "\"");
    const YAML::Node vals = s.raw()["values"];
    if (!vals || !vals.IsSequence() || vals.size() < 2) {
      diag.error(s.path_of("values"), "a list of at least two values is needed");
    } else {
      for (std::size_t v = 0; v < vals.size(); ++v) {
        const std::string text = vals[v].as<std::string>();
        try {
          w.numeric.push_back(value_si(text));
          w.values.push_back(text);
        } catch (const std::exception& e) {
          diag.error(s.path_of("values") + "[" + std::to_string(v) + "]",
                     "not a number or quantity: \"" + text + "\" (" + e.what() + ")");
        }
      }
    }
    s.has("values");
    st.sweeps.push_back(w);
  }
  root.finish();
  io::throw_if_errors(diag, file);
  return st;
}

std::string point_key(const Study& st, std::size_t s, std::size_t v, long seed) {
  std::map<std::string, std::string> ov;
  const Sweep& w = st.sweeps[s];
  if (w.values[v] != base_text(st, w.path)) ov[w.path] = w.values[v];
  return join_key(st, ov, seed);
}

std::vector<RunPoint> plan_runs(const Study& st) {
  std::vector<RunPoint> out;
  std::map<std::string, bool> seen;
  for (long seed : st.seeds) {
    for (std::size_t s = 0; s < st.sweeps.size(); ++s) {
      const Sweep& w = st.sweeps[s];
      for (std::size_t v = 0; v < w.values.size(); ++v) {
        RunPoint p;
        p.seed = seed;
        if (w.values[v] != base_text(st, w.path)) p.overrides[w.path] = w.values[v];
        p.key = join_key(st, p.overrides, seed);
        if (seen[p.key]) continue;
        seen[p.key] = true;
        out.push_back(p);
      }
    }
  }
  return out;
}

std::vector<RunPoint> morris_runs(const Study& st, const MorrisDesign& d) {
  std::vector<RunPoint> out;
  const MorrisSpec& ms = *st.morris;
  for (const std::vector<double>& x : d.points) {
    std::map<std::string, std::string> ov;
    for (std::size_t i = 0; i < ms.factors.size(); ++i) {
      const MorrisFactor& f = ms.factors[i];
      const double v = f.low + x[i] * (f.high - f.low);
      std::ostringstream t;
      t.precision(6);
      if (f.dim == 0)
        t << v;
      else
        t << io::format_quantity(v, static_cast<io::Dim>(f.dim));
      ov[f.path] = t.str();
    }
    for (double p : ms.pressures) {
      RunPoint rp;
      rp.overrides = ov;
      rp.seed = st.seeds.front();
      rp.sigma_3 = p;
      rp.key = join_key(st, ov, rp.seed, p);
      out.push_back(rp);
    }
  }
  return out;
}

std::string format_record(const RunRecord& r) {
  std::ostringstream o;
  o.precision(17);
  auto vec = [&o](const std::vector<double>& x) {
    o << '\t' << x.size();
    for (double v : x) o << ' ' << v;
  };
  std::string failure = r.failure;
  for (char& c : failure)
    if (c == '\t' || c == '\n') c = ' ';
  o << "run\t" << r.key << '\t' << r.seed << '\t' << (r.ok ? 1 : 0) << '\t' << r.q_f << '\t'
    << r.eps_1_f << '\t' << r.G << '\t' << r.porosity << '\t' << r.wall_seconds << '\t' << r.balls;
  vec(r.eta);
  vec(r.beta_deg);
  vec(r.xi);
  o << '\t' << (failure.empty() ? "-" : failure) << "\tend";
  return o.str();
}

std::optional<RunRecord> parse_record(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  for (std::string item; std::getline(ss, item, '\t');) f.push_back(item);
  if (f.size() != 15 || f[0] != "run" || f[14] != "end") return std::nullopt;
  try {
    RunRecord r;
    r.key = f[1];
    r.seed = std::stol(f[2]);
    r.ok = f[3] == "1";
    r.q_f = std::stod(f[4]);
    r.eps_1_f = std::stod(f[5]);
    r.G = std::stod(f[6]);
    r.porosity = std::stod(f[7]);
    r.wall_seconds = std::stod(f[8]);
    r.balls = std::stol(f[9]);
    auto vec = [](const std::string& s) {
      std::istringstream in(s);
      std::size_t n = 0;
      in >> n;
      std::vector<double> x;
      std::string tok;
      while (in >> tok) x.push_back(tok == "nan" || tok == "-nan" ? std::nan("") : std::stod(tok));
      if (x.size() != n) throw std::runtime_error("short vector");
      return x;
    };
    r.eta = vec(f[10]);
    r.beta_deg = vec(f[11]);
    r.xi = vec(f[12]);
    r.failure = f[13] == "-" ? "" : f[13];
    return r;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::shared_ptr<const Specimen> SpecimenCache::get(const Scene& scene) {
  const std::string key = specimen_key(scene);
  std::shared_ptr<std::once_flag> flag;
  {
    std::lock_guard<std::mutex> g(lock_);
    auto& f = once_[key];
    if (!f) f = std::make_shared<std::once_flag>();
    flag = f;
  }
  std::call_once(*flag, [&] {
    auto spec = generate_specimen(scene);
    std::lock_guard<std::mutex> g(lock_);
    made_[key] = spec;
  });
  std::lock_guard<std::mutex> g(lock_);
  return made_[key];
}

RunRecord run_point(const Study& st, const RunPoint& p, SpecimenCache& cache) {
  const auto t0 = std::chrono::steady_clock::now();
  RunRecord r;
  r.key = p.key;
  r.seed = p.seed;
  Scene scene = load_scene(st.scene_file, p.overrides);
  scene.specimen.fidelity_name = st.fidelity;
  scene.specimen.fidelity = fidelity_level(st.fidelity);
  scene.numerics.seed = p.seed;
  scene.numerics.threads = 1;  // parallel across runs, serial inside one
  TriaxialRequest req;
  req.sigma_3 = p.sigma_3 > 0 ? p.sigma_3 : st.sigma_3;
  req.cycles = st.cycles;
  req.stop_after_peak = st.stop_after_peak;
  try {
    const TriaxialResult res = run_triaxial(scene, req, cache.get(scene));
    r.ok = res.ok;
    r.failure = res.failure;
    r.porosity = res.summary.porosity;
    r.balls = res.summary.balls;
    if (res.ok) {
      const analysis::TestAnalysis a = analysis::analyze_test(res.series);
      r.q_f = a.failure.q_f;
      r.eps_1_f = a.failure.eps_1_f;
      r.G = a.G_flow;
      r.eta = a.flow.eta_f_grid;
      r.beta_deg = a.flow.beta_deg;
      r.xi = a.flow.xi;
    }
  } catch (const dem::DemError& e) {  // generation failures are data as well
    r.ok = false;
    r.failure = e.what();
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace demcal::exp::sensitivity
