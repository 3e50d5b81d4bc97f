// Fidelity-study records, summaries, errors and the Pareto front.
#include "demcal/exp/fidelity/tally.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "demcal/exp/analysis/angles.hpp"
#include "demcal/exp/analysis/envelope.hpp"
#include "demcal/io/csv.hpp"

namespace demcal::exp::fidelity {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const char* kHeader =
    "setting,level,seed,sigma_3_Pa,ok,q_f_Pa,eps_1f,sigma_3f_Pa,sigma_1f_Pa,G_Pa,loops,steps,"
    "balls,generation_s,wall_s,start_s,end_s,failure";
constexpr std::size_t kFields = 18;

double number(const std::string& s) {
  if (s == "nan" || s == "-nan") return kNaN;
  std::size_t used = 0;
  const double v = std::stod(s, &used);
  if (used != s.size()) throw std::invalid_argument("not a number: \"" + s + "\"");
  return v;
}

bool same_pressure(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::abs(b);
}

}  // namespace

std::string runs_csv(const std::vector<RunRecord>& runs) {
  std::ostringstream o;
  o.precision(17);
  o << kHeader << "\n";
  for (const RunRecord& r : runs)
    o << r.setting << ',' << r.level << ',' << r.seed << ',' << r.sigma_3 << ',' << (r.ok ? 1 : 0)
      << ',' << r.q_f << ',' << r.eps_1_f << ',' << r.sigma_3_f << ',' << r.sigma_1_f << ',' << r.G
      << ',' << r.loops << ',' << r.steps << ',' << r.balls << ',' << r.generation_s << ','
      << r.wall_s << ',' << r.start_s << ',' << r.end_s << ',' << io::csv_field(r.failure) << "\n";
  return o.str();
}

std::vector<RunRecord> parse_runs_csv(const std::string& text, const std::string& name) {
  std::vector<RunRecord> out;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    const std::string at = name + ":" + std::to_string(n) + ": ";
    if (!header) {
      if (line != kHeader) throw std::runtime_error(at + "not a fidelity runs.csv header");
      header = true;
      continue;
    }
    const std::vector<std::string> f = io::split_csv_fields(line);
    if (f.size() != kFields)
      throw std::runtime_error(at + "expected " + std::to_string(kFields) + " fields, got " +
                               std::to_string(f.size()));
    try {
      RunRecord r;
      r.setting = f[0];
      r.level = f[1];
      r.seed = std::lround(number(f[2]));
      r.sigma_3 = number(f[3]);
      r.ok = f[4] == "1";
      r.q_f = number(f[5]);
      r.eps_1_f = number(f[6]);
      r.sigma_3_f = number(f[7]);
      r.sigma_1_f = number(f[8]);
      r.G = number(f[9]);
      r.loops = static_cast<int>(number(f[10]));
      r.steps = std::lround(number(f[11]));
      r.balls = std::lround(number(f[12]));
      r.generation_s = number(f[13]);
      r.wall_s = number(f[14]);
      r.start_s = number(f[15]);
      r.end_s = number(f[16]);
      r.failure = f[17];
      out.push_back(r);
    } catch (const std::exception& e) {
      throw std::runtime_error(at + e.what());
    }
  }
  if (!header) throw std::runtime_error(name + ": no header line (empty file?)");
  return out;
}

MeanSd mean_sd(const std::vector<double>& values) {
  MeanSd m;
  double sum = 0;
  for (double v : values)
    if (std::isfinite(v)) {
      sum += v;
      ++m.n;
    }
  m.mean = m.n > 0 ? sum / m.n : kNaN;
  if (m.n < 2) {
    m.sd = kNaN;
    return m;
  }
  double ss = 0;
  for (double v : values)
    if (std::isfinite(v)) ss += (v - m.mean) * (v - m.mean);
  m.sd = std::sqrt(ss / (m.n - 1));
  return m;
}

SettingSummary summarize(const std::vector<RunRecord>& runs, const std::string& setting,
                         const std::string& level, const std::vector<long>& seeds,
                         const std::vector<double>& pressures) {
  SettingSummary s;
  s.setting = setting;
  s.level = level;
  s.seeds = seeds;
  s.pressures = pressures;
  const std::size_t np = pressures.size();
  std::vector<std::vector<double>> q(np), g(np);
  std::vector<double> phi, c, wall, gen;
  double last_end = 0, balls = 0;
  for (long seed : seeds) {
    std::vector<double> s3, s1;
    double seed_wall = 0;
    bool any = false;
    for (std::size_t i = 0; i < np; ++i) {
      const RunRecord* r = nullptr;
      for (const RunRecord& x : runs)
        if (x.setting == setting && x.level == level && x.seed == seed &&
            same_pressure(x.sigma_3, pressures[i]))
          r = &x;
      if (!r) {
        q[i].push_back(kNaN);
        g[i].push_back(kNaN);
        continue;
      }
      if (!any) {  // one specimen per seed
        seed_wall += r->generation_s;
        gen.push_back(r->generation_s);
      }
      any = true;
      seed_wall += r->wall_s;
      last_end = std::max(last_end, r->end_s);
      ++s.runs;
      balls += static_cast<double>(r->balls);
      if (!r->ok) ++s.failed;
      q[i].push_back(r->ok ? r->q_f : kNaN);
      g[i].push_back(r->ok ? r->G : kNaN);
      if (r->ok) {
        s3.push_back(r->sigma_3_f);
        s1.push_back(r->sigma_1_f);
      }
    }
    if (any) wall.push_back(seed_wall);
    if (s3.size() >= 2) {
      const analysis::Envelope e = analysis::fit_envelope(s3, s1);
      phi.push_back(analysis::deg_from_rad(e.phi_mc));
      c.push_back(e.c_mc / 1e3);
    } else {
      phi.push_back(kNaN);
      c.push_back(kNaN);
    }
  }
  for (std::size_t i = 0; i < np; ++i) {
    s.q_f.push_back(mean_sd(q[i]));
    s.G.push_back(mean_sd(g[i]));
  }
  s.phi_deg = mean_sd(phi);
  s.c_kPa = mean_sd(c);
  s.wall_s = mean_sd(wall);
  s.generation_s = mean_sd(gen);
  s.span_s = seeds.empty() ? kNaN : last_end / static_cast<double>(seeds.size());
  s.balls = s.runs > 0 ? balls / s.runs : kNaN;
  return s;
}

Errors compare(const SettingSummary& s, const SettingSummary& ref) {
  // Mean over the pressures where both sides have a mean of |x - x_ref| / x_ref, and the two
  // spreads on the same scale (a spread needs two seeds; NaN where one side has only one).
  auto relative = [](const std::vector<MeanSd>& x, const std::vector<MeanSd>& r, double* err,
                     double* sd, double* ref_sd) {
    double e = 0, a = 0, b = 0;
    int n = 0;
    for (std::size_t i = 0; i < std::min(x.size(), r.size()); ++i) {
      if (!std::isfinite(x[i].mean) || !std::isfinite(r[i].mean) || r[i].mean == 0) continue;
      e += std::abs(x[i].mean - r[i].mean) / r[i].mean * 100.0;
      a += x[i].sd / r[i].mean * 100.0;
      b += r[i].sd / r[i].mean * 100.0;
      ++n;
    }
    *err = n ? e / n : kNaN;
    *sd = n ? a / n : kNaN;
    *ref_sd = n ? b / n : kNaN;
  };
  Errors e{};
  relative(s.q_f, ref.q_f, &e.q_f_pct, &e.sd_q_f_pct, &e.ref_sd_q_f_pct);
  relative(s.G, ref.G, &e.G_pct, &e.sd_G_pct, &e.ref_sd_G_pct);
  e.phi_deg = std::abs(s.phi_deg.mean - ref.phi_deg.mean);
  e.sd_phi_deg = s.phi_deg.sd;
  e.ref_sd_phi_deg = ref.phi_deg.sd;
  e.c_kPa = std::abs(s.c_kPa.mean - ref.c_kPa.mean);
  e.sd_c_kPa = s.c_kPa.sd;
  e.ref_sd_c_kPa = ref.c_kPa.sd;
  e.speedup = ref.wall_s.mean / s.wall_s.mean;
  const auto se = [](const MeanSd& x, const MeanSd& r) {
    if (x.n < 2 || r.n < 2) return kNaN;
    return std::sqrt(x.sd * x.sd / x.n + r.sd * r.sd / r.n);
  };
  e.phi_diff_deg = s.phi_deg.mean - ref.phi_deg.mean;
  e.se_phi_deg = se(s.phi_deg, ref.phi_deg);
  e.c_diff_kPa = s.c_kPa.mean - ref.c_kPa.mean;
  e.se_c_kPa = se(s.c_kPa, ref.c_kPa);
  return e;
}

std::vector<bool> pareto_front(const std::vector<double>& time, const std::vector<double>& error) {
  const std::size_t n = time.size();
  std::vector<bool> front(n, false);
  auto finite = [&](std::size_t i) { return std::isfinite(time[i]) && std::isfinite(error[i]); };
  for (std::size_t i = 0; i < n; ++i) {
    if (!finite(i)) continue;
    bool dominated = false;
    for (std::size_t j = 0; j < n && !dominated; ++j)
      dominated = j != i && finite(j) && time[j] <= time[i] && error[j] <= error[i] &&
                  (time[j] < time[i] || error[j] < error[i]);
    front[i] = !dominated;
  }
  return front;
}

}  // namespace demcal::exp::fidelity
