// The arithmetic of the fidelity study, apart from any DEM so it can be tested by hand: one
// record per triaxial run (and its line in runs.csv), the per-setting means and seed-to-seed
// spreads, the errors against the reference and the time/error Pareto front.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace demcal::exp::fidelity {

// One triaxial run of a setting, seed and confining pressure (a line of runs.csv).
struct RunRecord {
  std::string setting;  // the setting's label
  std::string level;
  long seed = 0;
  double sigma_3 = 0;  // Pa, target
  bool ok = false;
  double q_f = 0, eps_1_f = 0;          // Pa, -
  double sigma_3_f = 0, sigma_1_f = 0;  // Pa, at failure (the envelope's points)
  double G = 0;                         // Pa, mean of the run's loop moduli; NaN without loops
  int loops = 0;                        // loops with a finite positive G
  long steps = 0, balls = 0;
  double generation_s = 0;        // wall time of the generation of the specimen this run used
  double wall_s = 0;              // wall time of the run (TriaxialSummary::wall_seconds)
  double start_s = 0, end_s = 0;  // of the run, from the start of the setting's work
  std::string failure;            // why it stopped, when !ok
};

// runs.csv: a header and one line per record, doubles to 17 digits so a reread record is the
// same bit for bit (the reference can then be reused by --reference-csv).
std::string runs_csv(const std::vector<RunRecord>& runs);
// Parses runs_csv's text; throws std::runtime_error "name:line: ..." on a malformed line.
std::vector<RunRecord> parse_runs_csv(const std::string& text, const std::string& name);

// Mean and sample standard deviation (n - 1) of the finite values; NaN mean without any,
// NaN sd with fewer than two.
struct MeanSd {
  double mean = 0, sd = 0;
  int n = 0;
};
MeanSd mean_sd(const std::vector<double>& values);

// A setting over its seeds. Per seed: q_f and G at each pressure, phi and c of the
// Mohr-Coulomb envelope through the seed's failure points (analysis::fit_envelope, NaN with
// fewer than two finished runs), and the time of the set: its generation plus its runs.
struct SettingSummary {
  std::string setting, level;
  std::vector<long> seeds;
  std::vector<double> pressures;  // Pa
  std::vector<MeanSd> q_f, G;     // per pressure, Pa
  MeanSd phi_deg, c_kPa;
  MeanSd wall_s;        // per set: generation + the runs' wall times, serial cost
  MeanSd generation_s;  // of it, the specimen's generation (a calibration reuses specimens)
  double span_s = 0;    // elapsed wall time of all the setting's work / seeds (on --threads)
  double balls = 0;     // mean over runs
  int runs = 0, failed = 0;
};
SettingSummary summarize(const std::vector<RunRecord>& runs, const std::string& setting,
                         const std::string& level, const std::vector<long>& seeds,
                         const std::vector<double>& pressures);

// A setting against the reference's means. q_f and G errors are the mean of |x - x_ref| /
// x_ref in percent over the pressures where both have a mean (a low-pressure loop can give no
// finite G); beside them the setting's and the reference's seed-to-seed sd in the same unit
// (sd(p) / x_ref(p) in percent, averaged over the same pressures). phi and c errors are
// |mean - mean_ref|. NaN where a side has no value; a default Errors is all NaN (no reference).
struct Errors {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double q_f_pct = nan, sd_q_f_pct = nan, ref_sd_q_f_pct = nan;
  double phi_deg = nan, sd_phi_deg = nan, ref_sd_phi_deg = nan;
  double c_kPa = nan, sd_c_kPa = nan, ref_sd_c_kPa = nan;
  double G_pct = nan, sd_G_pct = nan, ref_sd_G_pct = nan;
  double speedup = nan;  // reference wall_s / setting wall_s
  // Signed mean - mean_ref for phi and c, with the standard error of that difference,
  // sqrt(sd^2 / n + sd_ref^2 / n_ref): an error is resolved when it is a few of these from a
  // bound. The SE is NaN where a side has fewer than two seeds.
  double phi_diff_deg = nan, se_phi_deg = nan;
  double c_diff_kPa = nan, se_c_kPa = nan;
};
Errors compare(const SettingSummary& s, const SettingSummary& ref);

// For each point (time, error), whether it is on the Pareto front of minimising both: no
// other point is at most as slow and at most as wrong and strictly better in one. Equal
// points are all on it; a point with a non-finite coordinate is neither on it nor dominates.
std::vector<bool> pareto_front(const std::vector<double>& time, const std::vector<double>& error);

}  // namespace demcal::exp::fidelity
