// The fidelity study without DEM: the study-file parser (bad fields named by their YAML
// path), the runs.csv round trip, the per-setting means, spreads and errors against values
// computed by hand, and the Pareto front against an independent sort-and-sweep oracle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <tuple>

#include "demcal/exp/fidelity/study.hpp"
#include "demcal/exp/fidelity/tally.hpp"
#include "demcal/io/diagnostics.hpp"

using namespace demcal;
using namespace demcal::exp::fidelity;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string write_study(const std::string& name, const std::string& body) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "demcal_fidelity";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / name).string();
  std::ofstream(file) << "name: t\nscene: " << DEMCAL_SOURCE_DIR
                      << "/configs/scenes/weng2013_groupB.yaml\nseeds: [1, 2]\n"
                      << body;
  return file;
}

// The message of the ConfigError load_study throws ("" if it does not throw).
std::string load_error(const std::string& file) {
  try {
    load_study(file);
  } catch (const io::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(FidelityStudy, ParsesSettingsDefaultsAndAddedScenePaths) {
  const Study st = load_study(write_study("good.yaml", R"(settings:
  - label: reference
    reference: true
    seeds: [1]
  - level: ci
  - label: I 5e-3
    level: ci
    set: {protocol.inertial_number: "5e-3", numerics.local_damping: "0.5"}
)"));
  ASSERT_EQ(st.settings.size(), 3u);
  EXPECT_EQ(st.reference, 0u);
  EXPECT_EQ(st.settings[0].level, "standard");  // the reference's default level
  EXPECT_EQ(st.settings[0].seeds, std::vector<long>{1});
  EXPECT_EQ(st.settings[1].label, "default");
  EXPECT_EQ(st.settings[1].seeds, (std::vector<long>{1, 2}));  // the study's
  EXPECT_EQ(st.pressures, (std::vector<double>{0.2e6, 0.8e6, 1.6e6}));
  EXPECT_TRUE(st.cycles);
  // protocol.inertial_number is not in the scene file: the override adds it.
  const exp::Scene sc = setting_scene(st, st.settings[2], 7, 1);
  EXPECT_EQ(sc.protocol.inertial_number, 5e-3);
  EXPECT_EQ(sc.numerics.local_damping, 0.5);
  EXPECT_EQ(sc.numerics.seed, 7);
  EXPECT_EQ(sc.numerics.threads, 1);
  EXPECT_EQ(sc.specimen.fidelity.name, "ci");
}

TEST(FidelityStudy, BadFieldsAreNamedByTheirPath) {
  // A value the scene rejects, a key the scene does not have, a key the study owns, an
  // unknown level and an unknown study key: every one reported, each with its path.
  const std::string m = load_error(write_study("bad.yaml", R"(settings:
  - label: reference
    reference: true
  - level: ci
    set: {numerics.timestep_safety: "1.6"}
  - label: typo
    level: ci
    set: {protocol.inertial_numbr: "5e-3"}
  - label: owned
    level: ci
    set: {numerics.seed: "3"}
  - label: lvl
    level: medium
    colour: red
)"));
  EXPECT_NE(m.find("settings[1].set.numerics.timestep_safety: must be in (0, 1.5], got 1.6"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("settings[2].set.protocol.inertial_numbr: unknown key"), std::string::npos) << m;
  EXPECT_NE(m.find("settings[3].set.numerics.seed: is set by the study"), std::string::npos) << m;
  EXPECT_NE(m.find("settings[4].level: must be one of"), std::string::npos) << m;
  EXPECT_NE(m.find("settings[4].colour: unknown key"), std::string::npos) << m;
}

TEST(FidelityStudy, ExactlyOneReferenceAndTwoPressures) {
  const std::string none = load_error(write_study("noref.yaml", "settings:\n  - level: ci\n"));
  EXPECT_NE(none.find("settings: exactly one setting must have reference: true, got 0"),
            std::string::npos)
      << none;
  const std::string one = load_error(write_study(
      "onep.yaml",
      "confining_pressures: [0.8 MPa]\nsettings:\n  - reference: true\n  - level: ci\n"));
  EXPECT_NE(one.find("confining_pressures: phi and c need at least two pressures, got 1"),
            std::string::npos)
      << one;
  const std::string twice = load_error(
      write_study("twice.yaml", "settings:\n  - reference: true\n  - level: ci\n  - level: ci\n"));
  EXPECT_NE(twice.find("settings[2].label: \"default\" is used twice at level ci"),
            std::string::npos)
      << twice;
}

TEST(FidelityTally, MeanAndSampleSdSkipNonFinite) {
  // By hand: {1, 2, 4}: mean 7/3, sum of squares 42/9, sd = sqrt(42/9 / 2) = sqrt(7/3).
  const MeanSd m = mean_sd({1.0, kNaN, 2.0, 4.0});
  EXPECT_EQ(m.n, 3);
  EXPECT_DOUBLE_EQ(m.mean, 7.0 / 3.0);
  EXPECT_DOUBLE_EQ(m.sd, std::sqrt(7.0 / 3.0));
  const MeanSd one = mean_sd({5.0});
  EXPECT_EQ(one.mean, 5.0);
  EXPECT_TRUE(std::isnan(one.sd));
  EXPECT_TRUE(std::isnan(mean_sd({kNaN}).mean));
}

namespace {

// A run whose failure point lies exactly on tau = c + sigma_n tan(30 deg): K_p = 3, so
// sigma_1f = 3 sigma_3 + 2 c sqrt(3) (the Mohr-Coulomb line of envelope.hpp).
RunRecord exact_run(const std::string& setting, long seed, double sigma_3, double c, double G,
                    double gen, double wall) {
  RunRecord r;
  r.setting = setting;
  r.level = "ci";
  r.seed = seed;
  r.sigma_3 = sigma_3;
  r.ok = true;
  r.sigma_3_f = sigma_3;
  r.sigma_1_f = 3 * sigma_3 + 2 * c * std::sqrt(3.0);
  r.q_f = r.sigma_1_f - r.sigma_3_f;
  r.G = G;
  r.loops = 2;
  r.generation_s = gen;
  r.wall_s = wall;
  r.end_s = wall;
  return r;
}

}  // namespace

TEST(FidelityTally, SummaryAndErrorsAgainstHandValues) {
  const std::vector<double> p{0.2e6, 0.8e6};
  std::vector<RunRecord> runs{
      // the setting: seed 1 c = 100 kPa, seed 2 c = 110 kPa; G 100 and 120 MPa; time
      // (generation + runs) 1 + 2 + 3 = 6 s and 2 + 2 + 4 = 8 s.
      exact_run("s", 1, 0.2e6, 100e3, 100e6, 1.0, 2.0),
      exact_run("s", 1, 0.8e6, 100e3, 100e6, 1.0, 3.0),
      exact_run("s", 2, 0.2e6, 110e3, 120e6, 2.0, 2.0),
      exact_run("s", 2, 0.8e6, 110e3, 120e6, 2.0, 4.0),
      // the reference: c = 100 kPa and G = 100 MPa at both seeds, 7 s per set.
      exact_run("ref", 1, 0.2e6, 100e3, 100e6, 3.0, 2.0),
      exact_run("ref", 1, 0.8e6, 100e3, 100e6, 3.0, 2.0),
      exact_run("ref", 2, 0.2e6, 100e3, 100e6, 3.0, 2.0),
      exact_run("ref", 2, 0.8e6, 100e3, 100e6, 3.0, 2.0),
  };
  const SettingSummary s = summarize(runs, "s", "ci", {1, 2}, p);
  EXPECT_NEAR(s.phi_deg.mean, 30.0, 1e-9);
  EXPECT_NEAR(s.phi_deg.sd, 0.0, 1e-9);
  EXPECT_NEAR(s.c_kPa.mean, 105.0, 1e-7);
  EXPECT_NEAR(s.c_kPa.sd, std::sqrt(50.0), 1e-7);  // (100, 110): sd = 10 / sqrt(2)
  EXPECT_DOUBLE_EQ(s.wall_s.mean, 7.0);
  EXPECT_DOUBLE_EQ(s.wall_s.sd, std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(s.generation_s.mean, 1.5);  // 1 s and 2 s
  EXPECT_DOUBLE_EQ(s.G[0].mean, 110e6);
  EXPECT_EQ(s.runs, 4);
  EXPECT_EQ(s.failed, 0);
  const SettingSummary ref = summarize(runs, "ref", "ci", {1, 2}, p);
  const Errors e = compare(s, ref);
  // q_f = 2 sigma_3 + 2 c sqrt(3); the seeds differ by 2 (10 kPa) sqrt(3) = 34,641 Pa. By hand
  // (python): mean over the two pressures of |q - q_ref| / q_ref = 1.60518872885058 %, and of
  // sd / q_ref = 2.2700796705089235 %.
  EXPECT_NEAR(e.q_f_pct, 1.60518872885058, 1e-9);
  EXPECT_NEAR(e.sd_q_f_pct, 2.2700796705089235, 1e-9);
  EXPECT_NEAR(e.ref_sd_q_f_pct, 0.0, 1e-9);
  EXPECT_NEAR(e.phi_deg, 0.0, 1e-9);
  EXPECT_NEAR(e.c_kPa, 5.0, 1e-7);
  EXPECT_NEAR(e.sd_c_kPa, std::sqrt(50.0), 1e-7);
  EXPECT_NEAR(e.G_pct, 10.0, 1e-12);                      // 110 against 100 MPa
  EXPECT_NEAR(e.sd_G_pct, 10.0 * std::sqrt(2.0), 1e-12);  // sd(100, 120) / 100 MPa
  EXPECT_DOUBLE_EQ(e.speedup, 1.0);                       // 7 s against 7 s
  // Signed differences and their standard errors: c is (100, 110) against (100, 100), so
  // +5 kPa with SE sqrt(50 / 2 + 0 / 2) = 5 kPa; phi is 30 deg on both sides (SE 0).
  EXPECT_NEAR(e.c_diff_kPa, 5.0, 1e-7);
  EXPECT_NEAR(e.se_c_kPa, 5.0, 1e-7);
  EXPECT_NEAR(e.phi_diff_deg, 0.0, 1e-9);
  EXPECT_NEAR(e.se_phi_deg, 0.0, 1e-7);
  // One seed on a side leaves the SE undefined, on either side.
  const Errors one = compare(summarize(runs, "s", "ci", {1}, p), ref);
  EXPECT_TRUE(std::isnan(one.se_c_kPa));
  EXPECT_NEAR(one.c_diff_kPa, 0.0, 1e-7);
  EXPECT_TRUE(std::isnan(compare(s, summarize(runs, "ref", "ci", {1}, p)).se_c_kPa));
  // Unequal counts and a spread on both sides: setting c (100, 110, 130) kPa, reference
  // (100, 100) and (120, 120) over two seeds. By hand: means 113.33 and 110, sd^2 233.33 and
  // 200, SE sqrt(233.33 / 3 + 200 / 2) = sqrt(177.78) = 13.333; a swapped n would give
  // sqrt(233.33 / 2 + 200 / 3) = 13.54, and leaving out the reference 8.819.
  std::vector<RunRecord> more;
  for (const auto& [setting, seed, c] : {std::tuple{"s", 1L, 100e3}, {"s", 2L, 110e3},
                                         {"s", 3L, 130e3}, {"ref", 1L, 100e3}, {"ref", 2L, 120e3}})
    for (double sigma_3 : p) more.push_back(exact_run(setting, seed, sigma_3, c, 100e6, 1.0, 2.0));
  const Errors u = compare(summarize(more, "s", "ci", {1, 2, 3}, p),
                           summarize(more, "ref", "ci", {1, 2}, p));
  EXPECT_NEAR(u.c_diff_kPa, 10.0 / 3.0, 1e-6);
  EXPECT_NEAR(u.se_c_kPa, std::sqrt(700.0 / 9.0 + 100.0), 1e-6);

  // A failed run: its q_f and G are not values; its seed's phi and c need two failure points.
  runs[2].ok = false;
  runs[2].failure = "servo: did not converge";
  const SettingSummary f = summarize(runs, "s", "ci", {1, 2}, p);
  EXPECT_EQ(f.failed, 1);
  EXPECT_EQ(f.q_f[0].n, 1);
  EXPECT_EQ(f.phi_deg.n, 1);
  EXPECT_NEAR(f.c_kPa.mean, 100.0, 1e-7);
  // G at 0.2 MPa missing on one side: that pressure is left out of the G error.
  runs[4].G = kNaN;
  runs[6].G = kNaN;
  const Errors g =
      compare(summarize(runs, "s", "ci", {1, 2}, p), summarize(runs, "ref", "ci", {1, 2}, p));
  EXPECT_NEAR(g.G_pct, 10.0, 1e-12);  // 0.8 MPa alone: 110 against 100 MPa
}

TEST(FidelityTally, RunsCsvRoundTripsBitForBit) {
  RunRecord a = exact_run("I 5e-3", 3, 0.8e6, 123.456e3, 654.321e6, 1.0 / 3.0, std::sqrt(2.0));
  RunRecord b = a;
  b.ok = false;
  b.G = kNaN;
  b.failure = "overlap guard: ball 12, \"deep\" overlap";
  const std::vector<RunRecord> back = parse_runs_csv(runs_csv({a, b}), "t.csv");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].setting, "I 5e-3");
  EXPECT_EQ(back[0].q_f, a.q_f);
  EXPECT_EQ(back[0].sigma_1_f, a.sigma_1_f);
  EXPECT_EQ(back[0].G, a.G);
  EXPECT_EQ(back[0].generation_s, a.generation_s);
  EXPECT_EQ(back[0].wall_s, a.wall_s);
  EXPECT_TRUE(back[0].ok);
  EXPECT_FALSE(back[1].ok);
  EXPECT_TRUE(std::isnan(back[1].G));
  EXPECT_EQ(back[1].failure, b.failure);
  EXPECT_THROW(parse_runs_csv("setting,level\nx,y\n", "bad.csv"), std::runtime_error);
}

namespace {

// The oracle: sort by time; within a group of equal times only the smallest error can be on
// the front, and it is on the front if it is below the smallest error of every faster group.
std::vector<bool> sweep_front(const std::vector<double>& t, const std::vector<double>& e) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (std::isfinite(t[i]) && std::isfinite(e[i])) idx.push_back(i);
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return t[a] < t[b]; });
  std::vector<bool> front(t.size(), false);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t g = 0; g < idx.size();) {
    std::size_t h = g;
    double group_min = std::numeric_limits<double>::infinity();
    while (h < idx.size() && t[idx[h]] == t[idx[g]]) group_min = std::min(group_min, e[idx[h++]]);
    for (std::size_t k = g; k < h; ++k) front[idx[k]] = e[idx[k]] == group_min && group_min < best;
    best = std::min(best, group_min);
    g = h;
  }
  return front;
}

}  // namespace

TEST(FidelityTally, ParetoFrontByHandAndAgainstTheSweep) {
  // By hand: (1, 5) fastest; (2, 3) and its twin; (2, 4) dominated by (2, 3); (3, 3) dominated
  // (as slow or slower, not better); (4, 1); (5, 1) dominated by (4, 1); a NaN error is out.
  const std::vector<double> t{1, 2, 2, 2, 3, 4, 5, 0.5};
  const std::vector<double> e{5, 3, 3, 4, 3, 1, 1, kNaN};
  const std::vector<bool> want{true, true, true, false, false, true, false, false};
  EXPECT_EQ(pareto_front(t, e), want);
  EXPECT_EQ(sweep_front(t, e), want);
  // Random tables with many ties (integer grid): the definition against the sweep.
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> grid(0, 6);
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<double> tt, ee;
    const int n = 1 + trial % 12;
    for (int i = 0; i < n; ++i) {
      tt.push_back(grid(rng));
      ee.push_back(grid(rng) == 6 ? kNaN : grid(rng));
    }
    ASSERT_EQ(pareto_front(tt, ee), sweep_front(tt, ee)) << "trial " << trial;
  }
}

TEST(FidelityStudy, TheShippedStudyParses) {
  // configs/studies/fidelity.yaml: the standard reference over seeds 1 2 3, fast over 1 2 3,
  // the ci settings over 1..6, every setting's scene built (load_study builds them).
  const Study st = load_study(std::string(DEMCAL_SOURCE_DIR) + "/configs/studies/fidelity.yaml");
  const Setting& ref = st.settings[st.reference];
  EXPECT_EQ(ref.level, "standard");
  EXPECT_EQ(ref.seeds, (std::vector<long>{1, 2, 3}));
  for (const Setting& s : st.settings)
    if (!s.reference) {
      const std::vector<long> want =
          s.level == "fast" ? std::vector<long>{1, 2, 3} : std::vector<long>{1, 2, 3, 4, 5, 6};
      EXPECT_EQ(s.seeds, want) << s.label;
    }
  EXPECT_EQ(st.pressures, (std::vector<double>{0.2e6, 0.8e6, 1.6e6}));
}
