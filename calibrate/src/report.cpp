// summary.yaml and report.md of a calibration (report.hpp).
#include "demcal/cal/report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "demcal/io/atomic_file.hpp"

namespace demcal::cal {
namespace {

constexpr double kDeg = 180.0 / 3.141592653589793;

std::string num(double v, const char* fmt = "%.6g") {
  if (!std::isfinite(v)) return ".nan";
  char buf[48];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// A YAML double-quoted scalar of free text (a warning, a failure message).
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char ch : text) {
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (ch == '\n') {
      out += "\\n";
    } else if (ch == '\t') {
      out += "\\t";
    } else if (static_cast<unsigned char>(ch) < 0x20) {
      out += ' ';
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string quantity(double v, io::Dim dim) {
  return std::isfinite(v) ? io::format_quantity(v, dim) : "n/a";
}

}  // namespace

std::string summary_yaml(const CalibrationResult& r, const Objective& obj,
                         const CalibrationConfig& cfg) {
  std::ostringstream o;
  const Target& t = obj.target();
  o << "# Calibration summary (SI units: Pa, rad; strains are fractions)\n";
  o << "calibration: " << cfg.name << "\ntarget: " << t.name << "\nfidelity: " << cfg.fidelity
    << "\nmodel: " << cfg.model << "\nok: " << (r.ok ? "true" : "false") << "\n";
  o << "evaluations: " << obj.points_asked() << "\nnew_evaluations: " << obj.model_evaluations()
    << "\ndem_runs: " << obj.dem_runs() << "\nwall_seconds: " << num(r.wall_seconds) << "\n";
  o << "chi2: " << num(r.chi2) << "\ndof: " << r.dof << "\njacobian_rank: " << r.jacobian_rank
    << "\n";
  o << "parameters:\n";
  for (const auto& p : r.parameters)
    o << "  - {name: " << p.name << ", path: " << p.path << ", value: " << num(p.value, "%.10g")
      << ", std_error: " << num(p.std_error)
      << ", identifiable: " << (p.identifiable ? "true" : "false")
      << ", at_bound: " << (p.at_bound ? "true" : "false") << "}\n";
  o << "non_identifiable: [";
  for (std::size_t i = 0; i < r.non_identifiable.size(); ++i)
    o << (i ? ", " : "") << r.non_identifiable[i];
  o << "]\n";
  o << "envelope:\n  phi: {fitted: " << num(r.best.macro.phi)
    << ", target: " << num(t.phi ? t.phi->value : kNaN)
    << "}\n  c: {fitted: " << num(r.best.macro.c) << ", target: " << num(t.c ? t.c->value : kNaN)
    << "}\n";
  o << "tests:\n";
  for (std::size_t j = 0; j < t.tests.size(); ++j) {
    const TargetTest& tt = t.tests[j];
    const TestOutcome* s = j < r.best.macro.tests.size() ? &r.best.macro.tests[j] : nullptr;
    o << "  - sigma_3: " << num(tt.sigma_3) << "\n";
    const auto row = [&](const char* name, const std::optional<TargetValue>& v, double sim) {
      o << "    " << name << ": {fitted: " << num(sim) << ", target: " << num(v ? v->value : kNaN)
        << ", uncertainty: " << num(v ? v->uncertainty : kNaN) << "}\n";
    };
    row("q_f", tt.q_f, s ? s->q_f : kNaN);
    row("eps_1_f", tt.eps_1_f, s ? s->eps_1_f : kNaN);
    row("eps_v_end", tt.eps_v_end, s ? s->eps_v_end : kNaN);
    row("G", tt.G, s ? s->G : kNaN);
  }
  o << "residuals:\n";
  for (std::size_t k = 0; k < r.best.residuals.size(); ++k)
    o << "  " << obj.residual_names()[k] << ": " << num(r.best.residuals[k]) << "\n";
  o << "seed_spread:\n  seeds: [";
  for (std::size_t k = 0; k < r.spread.seeds.size(); ++k) o << (k ? ", " : "") << r.spread.seeds[k];
  o << "]\n  phi_sd: " << num(r.spread.phi_sd) << "\n  c_sd: " << num(r.spread.c_sd) << "\n";
  o << "fidelity_warning: " << quoted(r.fidelity_warning) << "\n";
  const RefineResult& rf = r.refine;
  if (!rf.fidelity.empty()) {
    o << "refine:\n  fidelity: " << rf.fidelity << "\n  ok: " << (rf.ok ? "true" : "false")
      << "\n  evaluations: " << rf.evaluations << "\n  message: " << quoted(rf.message) << "\n";
    if (rf.ok) {
      o << "  start_objective: " << num(rf.start.objective)
        << "\n  objective: " << num(rf.best.objective) << "\n  parameters:\n";
      for (const auto& p : rf.parameters)
        o << "    - {name: " << p.name << ", value: " << num(p.value, "%.10g")
          << ", std_error: " << num(p.std_error) << "}\n";
      o << "  envelope: {phi_start: " << num(rf.start.macro.phi) << ", c_start: "
        << num(rf.start.macro.c) << ", phi: " << num(rf.best.macro.phi)
        << ", c: " << num(rf.best.macro.c) << "}\n  q_f: [";
      for (std::size_t j = 0; j < rf.best.macro.tests.size(); ++j)
        o << (j ? ", " : "") << num(rf.best.macro.tests[j].q_f);
      o << "]\n";
    }
  }
  o << "stages:\n";
  for (const auto& s : r.stages)
    o << "  - {method: " << s.method << ", points: " << s.points
      << ", objective: " << num(s.objective) << ", message: " << quoted(s.message) << "}\n";
  return o.str();
}

std::string report_markdown(const CalibrationResult& r, const Objective& obj,
                            const CalibrationConfig& cfg, const std::string& version_line,
                            const std::string& command_line) {
  std::ostringstream o;
  const Target& t = obj.target();
  o << "# Calibration " << cfg.name << " against " << t.name << "\n\n";
  o << "- " << version_line << "\n- command: `" << command_line << "`\n";
  o << "- model " << cfg.model << ", fidelity " << cfg.fidelity << ", seed " << cfg.seeds.front()
    << ", optimizer " << cfg.optimizer.method
    << (cfg.optimizer.global_stage != "none" ? " after " + cfg.optimizer.global_stage : "")
    << "\n- evaluations " << obj.points_asked() << " (" << obj.model_evaluations()
    << " new in this process), DEM runs " << obj.dem_runs() << ", wall time "
    << num(r.wall_seconds, "%.1f") << " s\n";
  o << "- target source: " << t.source << "\n\n";
  if (!r.ok) {
    o << "**No evaluation succeeded.** Last failure: " << r.best.failure << "\n";
    return o.str();
  }
  o << "## Fitted parameters\n\n| parameter | path | value | std. error | identifiable |\n"
       "|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < r.parameters.size(); ++i) {
    const auto& p = r.parameters[i];
    const io::Dim dim = obj.space()[i].dim;
    o << "| " << p.name << " | `" << p.path << "` | " << quantity(p.value, dim) << " | "
      << quantity(p.std_error, dim) << " | " << (p.identifiable ? "yes" : "**no**")
      << (p.at_bound ? " (at bound)" : "") << " |\n";
  }
  o << "\nNon-identifiable parameters: " << (r.non_identifiable.empty() ? std::string("none") : "");
  for (std::size_t i = 0; i < r.non_identifiable.size(); ++i)
    o << (i ? ", " : "") << r.non_identifiable[i];
  o << " (Jacobian rank " << r.jacobian_rank << " of " << r.parameters.size() << ").\n\n";
  o << "## Macro result beside the target\n\n";
  o << "| | fitted | target |\n|---|---|---|\n";
  o << "| phi | " << num(r.best.macro.phi * kDeg, "%.2f") << " deg | "
    << (t.phi ? num(t.phi->value * kDeg, "%.2f") + " deg (" + to_string(t.phi->kind) + ")" : "-")
    << " |\n";
  o << "| c | " << quantity(r.best.macro.c, io::Dim::Pressure) << " | "
    << (t.c ? quantity(t.c->value, io::Dim::Pressure) + " (" + to_string(t.c->kind) + ")" : "-")
    << " |\n\n";
  o << "| sigma_3 | q_f | q_f target | eps_1_f | target | eps_v_end | target | G | G target |\n"
       "|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t j = 0; j < t.tests.size(); ++j) {
    const TargetTest& tt = t.tests[j];
    const TestOutcome& s = r.best.macro.tests.at(j);
    const auto tv = [](const std::optional<TargetValue>& v, io::Dim dim) {
      return v ? (dim == io::Dim::Dimensionless ? num(v->value, "%.4f") : quantity(v->value, dim))
               : std::string("-");
    };
    o << "| " << quantity(tt.sigma_3, io::Dim::Pressure) << " | "
      << quantity(s.q_f, io::Dim::Pressure) << " | " << tv(tt.q_f, io::Dim::Pressure) << " | "
      << num(s.eps_1_f, "%.4f") << " | " << tv(tt.eps_1_f, io::Dim::Dimensionless) << " | "
      << num(s.eps_v_end, "%.4f") << " | " << tv(tt.eps_v_end, io::Dim::Dimensionless) << " | "
      << quantity(s.G, io::Dim::Pressure) << " | " << tv(tt.G, io::Dim::Pressure) << " |\n";
  }
  o << "\nSum of squared normalised residuals " << num(r.chi2) << " over " << r.dof
    << " degrees of freedom.\n";
  if (!r.fidelity_warning.empty()) o << "\n**Fidelity warning:** " << r.fidelity_warning << "\n";
  const RefineResult& rf = r.refine;
  if (!rf.fidelity.empty()) {
    o << "\n## Refined at " << rf.fidelity << "\n\n";
    o << "The fit above, corrected on the residuals at `" << rf.fidelity
      << "` by Gauss-Newton steps with its own Jacobian (" << rf.evaluations
      << " evaluations there; " << rf.message << ").\n\n";
    if (rf.ok) {
      o << "| parameter | value | std. error (the fit's Jacobian) |\n|---|---|---|\n";
      for (std::size_t i = 0; i < rf.parameters.size(); ++i) {
        const io::Dim dim = obj.space()[i].dim;
        o << "| " << rf.parameters[i].name << " | " << quantity(rf.parameters[i].value, dim)
          << " | " << quantity(rf.parameters[i].std_error, dim) << " |\n";
      }
      o << "\n| | the fit, at " << rf.fidelity << " | refined | target |\n|---|---|---|---|\n";
      o << "| phi | " << num(rf.start.macro.phi * kDeg, "%.2f") << " deg | "
        << num(rf.best.macro.phi * kDeg, "%.2f") << " deg | "
        << (t.phi ? num(t.phi->value * kDeg, "%.2f") + " deg" : "-") << " |\n";
      o << "| c | " << quantity(rf.start.macro.c, io::Dim::Pressure) << " | "
        << quantity(rf.best.macro.c, io::Dim::Pressure) << " | "
        << (t.c ? quantity(t.c->value, io::Dim::Pressure) : "-") << " |\n";
      o << "| objective | " << num(rf.start.objective) << " | " << num(rf.best.objective)
        << " | |\n";
      for (std::size_t j = 0; j < t.tests.size() && j < rf.best.macro.tests.size(); ++j)
        o << "| q_f at " << quantity(t.tests[j].sigma_3, io::Dim::Pressure) << " | "
          << quantity(j < rf.start.macro.tests.size() ? rf.start.macro.tests[j].q_f : kNaN,
                      io::Dim::Pressure)
          << " | " << quantity(rf.best.macro.tests[j].q_f, io::Dim::Pressure) << " | "
          << (t.tests[j].q_f ? quantity(t.tests[j].q_f->value, io::Dim::Pressure) : "-")
          << " |\n";
    }
  }
  if (r.spread.seeds.size() > 1)
    o << "\nSeed-to-seed spread of the fitted point over " << r.spread.seeds.size()
      << " seeds: phi sd " << num(r.spread.phi_sd * kDeg, "%.3f") << " deg, c sd "
      << quantity(r.spread.c_sd, io::Dim::Pressure) << ".\n";
  o << "\n## Stages\n\n";
  for (const auto& s : r.stages)
    o << "- " << s.method << ": " << s.points << " points, ended at objective " << num(s.objective)
      << " — " << s.message << "\n";
  return o.str();
}

void write_calibration_outputs(const std::string& dir, const CalibrationResult& result,
                               const Objective& objective, const CalibrationConfig& config,
                               const std::string& version_line, const std::string& command_line) {
  io::write_text_atomic(dir + "/summary.yaml", summary_yaml(result, objective, config));
  io::write_text_atomic(dir + "/report.md",
                        report_markdown(result, objective, config, version_line, command_line));
}

}  // namespace demcal::cal
