// Writing and reading the HDF5 evaluation log (evaluation_log.hpp).
#include "demcal/cal/evaluation_log.hpp"

#include <algorithm>
#include <cstring>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "demcal/io/diagnostics.hpp"
#include "demcal/io/hdf5_file.hpp"

namespace demcal::cal {
namespace {

std::string join(const std::vector<std::string>& v, char sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? std::string(1, sep) : "") + v[i];
  return s;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  if (s.empty()) return out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep)) out.push_back(item);
  if (s.back() == sep) out.push_back("");
  return out;
}

std::string one_line(std::string s) {
  for (char& ch : s)
    if (ch == '\n' || ch == '\r') ch = ' ';
  return s;
}

}  // namespace

std::string evaluation_key(const Point& x, const std::string& fidelity, long seed) {
  std::string key = fidelity + "|" + std::to_string(seed) + "|";
  for (double v : x) {
    unsigned long long bits;
    std::memcpy(&bits, &v, sizeof bits);
    char buf[20];
    std::snprintf(buf, sizeof buf, "%016llx", bits);
    key += buf;
  }
  return key;
}

EvaluationLog::EvaluationLog(std::string path, LogHeader header)
    : path_(std::move(path)), header_(std::move(header)) {}

void EvaluationLog::append(const std::vector<Evaluation>& evaluations) {
  evaluations_.insert(evaluations_.end(), evaluations.begin(), evaluations.end());
  // Rows in index order: points of a batch arrive in the order they finish, which depends on
  // threads and ranks; the file must not.
  std::stable_sort(evaluations_.begin(), evaluations_.end(),
                   [](const Evaluation& a, const Evaluation& b) { return a.index < b.index; });
  write();
}

void EvaluationLog::write() const {
  const std::size_t n = evaluations_.size();
  const std::size_t np = header_.parameter_paths.size();
  const std::size_t nt = header_.n_tests;
  const std::size_t nr = header_.residual_names.size();
  std::vector<std::string> names;
  std::vector<std::vector<double>> cols;
  const auto column = [&](std::string name, auto get) {
    names.push_back(std::move(name));
    std::vector<double> c(n);
    for (std::size_t k = 0; k < n; ++k) c[k] = get(evaluations_[k]);
    cols.push_back(std::move(c));
  };
  column("index", [](const Evaluation& e) { return double(e.index); });
  column("seed", [](const Evaluation& e) { return double(e.seed); });
  column("ok", [](const Evaluation& e) { return e.ok ? 1.0 : 0.0; });
  column("counted", [](const Evaluation& e) { return e.counted ? 1.0 : 0.0; });
  column("objective", [](const Evaluation& e) { return e.objective; });
  column("wall_seconds", [](const Evaluation& e) { return e.wall_seconds; });
  column("dem_runs", [](const Evaluation& e) { return double(e.macro.dem_runs); });
  column("phi_rad", [](const Evaluation& e) { return e.macro.phi; });
  column("c_Pa", [](const Evaluation& e) { return e.macro.c; });
  for (std::size_t i = 0; i < np; ++i)
    column("x_" + std::to_string(i), [i](const Evaluation& e) { return e.x.at(i); });
  for (std::size_t j = 0; j < nt; ++j) {
    const auto test = [j](const Evaluation& e) -> const TestOutcome* {
      return j < e.macro.tests.size() ? &e.macro.tests[j] : nullptr;
    };
    const auto field = [&](const char* name, double TestOutcome::*m) {
      column(name + std::to_string(j), [&](const Evaluation& e) {
        const TestOutcome* t = test(e);
        return t ? t->*m : kNaN;
      });
    };
    column("ok_" + std::to_string(j), [&](const Evaluation& e) {
      const TestOutcome* t = test(e);
      return t && t->ok ? 1.0 : 0.0;
    });
    field("sigma_3_", &TestOutcome::sigma_3);
    field("q_f_", &TestOutcome::q_f);
    field("eps_1_f_", &TestOutcome::eps_1_f);
    field("eps_v_end_", &TestOutcome::eps_v_end);
    field("G_", &TestOutcome::G);
    field("test_wall_seconds_", &TestOutcome::wall_seconds);
  }
  for (std::size_t k = 0; k < nr; ++k)
    column("r_" + std::to_string(k), [k](const Evaluation& e) { return e.residuals.at(k); });

  io::H5Writer w(path_);
  w.write_attr("", "version_line", header_.version_line);
  w.write_attr("", "target", header_.target);
  w.write_attr("", "n_parameters", static_cast<long long>(np));
  w.write_attr("", "n_tests", static_cast<long long>(nt));
  w.write_attr("", "n_residuals", static_cast<long long>(nr));
  w.write_attr("", "parameter_paths", join(header_.parameter_paths, ';'));
  w.write_string("", "residual_names", join(header_.residual_names, '\n'));
  w.write_string("", "input_yaml", header_.input_yaml);
  w.write_string("", "scene_yaml", header_.scene_yaml);
  w.write_attr("", "command_line", header_.command_line);
  w.write_table("", "evaluations", names, cols);
  std::string fid, fail, stage;
  std::vector<std::string> test_fail(nt);
  for (const auto& e : evaluations_) {
    fid += e.fidelity + "\n";
    fail += one_line(e.failure) + "\n";
    stage += e.stage + "\n";
    for (std::size_t j = 0; j < nt; ++j)
      test_fail[j] += (j < e.macro.tests.size() ? one_line(e.macro.tests[j].failure) : "") + "\n";
  }
  w.write_string("text", "fidelity", fid);
  w.write_string("text", "failure", fail);
  w.write_string("text", "stage", stage);
  for (std::size_t j = 0; j < nt; ++j)
    w.write_string("text", "test_failure_" + std::to_string(j), test_fail[j]);
  w.commit();
}

std::string log_resume_mismatch(const std::string& path, const LogHeader& expected) {
  io::H5Reader r(path);
  const std::string version =
      r.has_attr("", "version_line") ? r.read_attr_string("", "version_line") : "";
  if (version != expected.version_line)
    return "written by " + (version.empty() ? std::string("an unnamed build") : version) +
           ", not by this build (" + expected.version_line + ")";
  const auto dataset = [&](const char* name) {
    return r.exists(name) ? std::optional<std::string>(r.read_string("", name)) : std::nullopt;
  };
  if (dataset("input_yaml") != expected.input_yaml)
    return "written from another calibration config or target";
  if (dataset("scene_yaml") != expected.scene_yaml)
    return "written from another scene (or by a build that did not record it)";
  return "";
}

std::vector<Evaluation> read_evaluation_log(const std::string& path, const LogHeader& expected) {
  io::H5Reader r(path);
  const std::string paths = r.read_attr_string("", "parameter_paths");
  const std::string residuals = r.read_string("", "residual_names");
  if (paths != join(expected.parameter_paths, ';') ||
      residuals != join(expected.residual_names, '\n') ||
      static_cast<std::size_t>(r.read_attr_int("", "n_tests")) != expected.n_tests)
    throw io::ConfigError(path +
                          ": log of a different calibration (free parameters or residual "
                          "layout differ); use another --out directory");
  const io::Table t = r.read_table("", "evaluations");
  const auto lines = [&](const std::string& name) {
    const std::string text = r.read_string("text", name);
    return split(text, '\n');
  };
  const auto fid = lines("fidelity");
  const auto fail = lines("failure");
  const auto stage = lines("stage");
  std::vector<std::vector<std::string>> test_fail;
  for (std::size_t j = 0; j < expected.n_tests; ++j)
    test_fail.push_back(lines("test_failure_" + std::to_string(j)));
  const std::size_t n = t.rows();
  const bool has_counted = t.has_column("counted");
  std::vector<Evaluation> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    Evaluation& e = out[k];
    const auto col = [&](const std::string& name) { return t.column(name)[k]; };
    e.index = static_cast<long>(col("index"));
    e.seed = static_cast<long>(col("seed"));
    e.ok = col("ok") != 0;
    e.counted = !has_counted || col("counted") != 0;  // logs before the column: all counted
    e.objective = col("objective");
    e.wall_seconds = col("wall_seconds");
    e.macro.dem_runs = static_cast<int>(col("dem_runs"));
    e.macro.phi = col("phi_rad");
    e.macro.c = col("c_Pa");
    e.macro.ok = e.ok;
    for (std::size_t i = 0; i < expected.parameter_paths.size(); ++i)
      e.x.push_back(col("x_" + std::to_string(i)));
    for (std::size_t j = 0; j < expected.n_tests; ++j) {
      const std::string s = std::to_string(j);
      TestOutcome o;
      o.ok = col("ok_" + s) != 0;
      o.sigma_3 = col("sigma_3_" + s);
      o.q_f = col("q_f_" + s);
      o.eps_1_f = col("eps_1_f_" + s);
      o.eps_v_end = col("eps_v_end_" + s);
      o.G = col("G_" + s);
      o.wall_seconds = col("test_wall_seconds_" + s);
      if (k < test_fail[j].size()) o.failure = test_fail[j][k];
      e.macro.tests.push_back(std::move(o));
    }
    for (std::size_t i = 0; i < expected.residual_names.size(); ++i)
      e.residuals.push_back(col("r_" + std::to_string(i)));
    if (k < fid.size()) e.fidelity = fid[k];
    if (k < fail.size()) e.failure = fail[k];
    if (k < stage.size()) e.stage = stage[k];
    e.macro.failure = e.failure;
  }
  return out;
}

}  // namespace demcal::cal
