"""The report of a run directory: which kind it is, which figures and tables it gets.

Kinds, told apart by the files the programs write:
  calibration  log.h5 + summary.yaml (calibrate); best/ is the best point rerun with cycles
               to the final strain when calibrate wrote it
  triaxial     results.h5 (triaxial); analysis/ when the analysis was run on it
  analysis     analysis.h5 (analyze)
  fidelity     fidelity.csv (the fidelity study; format in figures.fidelity_chart)
  sensitivity  table4.md or morris.md + runs.csv (sensitivity): its tables, and beta and xi
               against eta_f of every sweep from the curve CSVs (the paper's Figs. 15-19)
  table        anything else with CSV files (e.g. a sensitivity study until it has its own
               page): each CSV as a table, each PNG found as a figure
The page goes to OUT (default RUN_DIR/report): index.html, report.md and the PNG/SVG files.
"""
import glob
import math
import os
import re

import numpy as np

from . import figures, readers
from .page import Page

MPA = 1e-6
CONFIG_ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..", "configs"))


def kind_of(run_dir):
    has = lambda name: os.path.exists(os.path.join(run_dir, name))  # noqa: E731
    if has("log.h5") and has("summary.yaml"):
        return "calibration"
    if has("results.h5"):
        return "triaxial"
    if has("analysis.h5"):
        return "analysis"
    if has("fidelity.csv"):
        return "fidelity"
    if (has("table4.md") or has("morris.md")) and has("runs.csv"):
        return "sensitivity"
    if glob.glob(os.path.join(run_dir, "*.csv")):
        return "table"
    raise ValueError(f"{run_dir}: no demcal output found (results.h5, analysis.h5, log.h5 + "
                     "summary.yaml, fidelity.csv or CSV files)")


def fmt(v, spec=".3f", scale=1.0):
    try:
        v = float(v)
    except (TypeError, ValueError):
        return "-"
    return format(v * scale, spec) if math.isfinite(v) else "-"


def pm(v, se, spec=".4f", scale=1.0):
    """'v ± se', or just v when the standard error is not finite (e.g. two points)."""
    text = fmt(v, spec, scale)
    return text + (f" ± {fmt(se, spec, scale)}" if fmt(se, spec, scale) != "-" else "")


def _target_for_scene(scene):
    path = os.path.join(CONFIG_ROOT, "targets", f"{scene}.yaml")
    return readers.read_target_file(path) if scene and os.path.exists(path) else None


def _target_curves(target):
    """The CSV curves a (synthetic) target names, keyed by rounded sigma_3."""
    out = {}
    if not target:
        return out
    base = os.path.dirname(target.get("file") or
                           os.path.join(CONFIG_ROOT, "targets", f"{target['name']}.yaml"))
    for t in target["tests"]:
        if t.get("curve") and os.path.exists(os.path.join(base, t["curve"])):
            out[round(t["sigma_3"])] = readers.read_csv(os.path.join(base, t["curve"]))
    return out


def _provenance_block(page, prov):
    if not prov:
        return
    page.heading("Provenance", 3)
    rows = [[k, prov[k]] for k in ("version_line", "git_revision", "seed", "started_utc",
                                   "library_versions") if k in prov]
    page.table(["item", "value"], rows)
    if prov.get("command_line"):
        page.code(prov["command_line"])


def _tests_of_run(run):
    return [{"sigma_3": float(t["attrs"]["sigma_3"]), "eps_1": t["series"]["eps_1"],
             "q": t["series"]["q"], "eps_v": t["series"]["eps_v"]}
            for t in run["tests"] if t["ok"] and "q" in t["series"]]


def _triaxial_sections(page, run, out_dir, cap, target, stem):
    rows = []
    for t in run["tests"]:
        a = t["attrs"]
        status = "ok" if t["ok"] else "FAILED: " + str(a.get("failure", ""))
        rows.append([fmt(a.get("sigma_3"), ".3f", MPA), fmt(a.get("q_f"), ".3f", MPA),
                     fmt(a.get("eps_1_f"), ".2f", 100), fmt(a.get("eps_v_end"), ".2f", 100),
                     fmt(a.get("porosity"), ".4f"), a.get("balls", "-"), a.get("steps", "-"),
                     a.get("bonds_broken", "-"), fmt(a.get("max_inertial_number"), ".2e"),
                     fmt(a.get("wall_seconds"), ".1f"), status])
    page.table(["sigma_3 (MPa)", "q_f (MPa)", "eps_1 at q_f (%)", "eps_v end (%)", "porosity",
                "balls", "steps", "bonds broken", "max inertial number", "wall (s)", "status"],
               rows, "Compression positive; engineering strains from the consolidated state.")
    tests = _tests_of_run(run)
    if tests:
        fig = figures.stress_strain(tests, cap, target, _target_curves(target))
        page.figure(figures.save(fig, os.path.join(out_dir, stem)),
                    "q and eps_v against eps_1 at each confining pressure"
                    + (f", target {target['name']}" if target else ""))


def _analysis_sections(page, an, out_dir, cap, target, prefix=""):
    tb = an["tables"]
    f = tb.get("failure", {})
    if f:
        rows = [[fmt(s, ".3f", MPA), fmt(q, ".3f", MPA), fmt(e, ".2f", 100), fmt(p, ".3f", MPA),
                 fmt(ev, ".2f", 100), "peak" if pk else "end"]
                for s, q, e, p, ev, pk in zip(f["sigma_3_target_Pa"], f["q_f_Pa"], f["eps_1_f"],
                                              f["p_f_Pa"], f["eps_v_final"], f["peak_found"])]
        page.heading("Failure points", 3)
        page.table(["sigma_3 (MPa)", "q_f (MPa)", "eps_1 at q_f (%)", "p_f (MPa)",
                    "eps_v final (%)", "q_f from"], rows,
                   "'end': no peak, q at the final strain (analyze's smoothed peak).")
    env = tb.get("envelope", {})
    if env and len(env.get("alpha", [])):
        g = {k: float(v[0]) for k, v in env.items()}
        page.heading("Failure envelope", 3)
        rows = [["DP fit (MC by the cone match)", pm(g["alpha"], g["alpha_se"]),
                 pm(g["k_Pa"], g["k_se_Pa"], ".4f", MPA), fmt(g["phi_dp_deg"], ".2f"),
                 fmt(g["c_dp_Pa"], ".4f", MPA), fmt(g["r2"], ".4f")],
                ["MC direct fit", "", "", pm(g["phi_mc_deg"], g["phi_mc_se_deg"], ".2f"),
                 pm(g["c_mc_Pa"], g["c_mc_se_Pa"], ".4f", MPA), ""]]
        if target and target["phi"] and target["c"]:
            ta, tk = figures.dp_from_mc(target["phi"][0], target["c"][0])
            rows.append([f"target {target['name']}", f"{ta:.4f}", fmt(tk, ".4f", MPA),
                         fmt(target["phi"][0], ".2f", figures.DEG),
                         fmt(target["c"][0], ".4f", MPA), ""])
        page.table(["", "alpha", "k (MPa)", "phi (deg)", "c (MPa)", "r2"], rows)
        if f:
            pts = [(3 * s + q, q / math.sqrt(3)) for s, q in zip(f["sigma_3_f_Pa"], f["q_f_Pa"])]
            fit = {"alpha": g["alpha"], "k": g["k_Pa"], "phi": math.radians(g["phi_dp_deg"]),
                   "c": g["c_dp_Pa"]}
            tgt = ({"phi": target["phi"][0], "c": target["c"][0], "tests": target["tests"]}
                   if target and target["phi"] and target["c"] else None)
            fig = figures.envelope(pts, cap, fit, tgt)
            page.figure(figures.save(fig, os.path.join(out_dir, prefix + "envelope")),
                        "failure envelope in sqrt(J2)-I1 space, Drucker-Prager fit and target")
    mod = tb.get("moduli", {})
    gp = tb.get("gp_fit", {})
    page.heading("Elastic shear modulus G(p)", 3)
    if mod and len(mod.get("G_Pa", [])):
        rows = [[fmt(s, ".3f", MPA), int(l), fmt(p, ".3f", MPA), fmt(g, ".1f", MPA),
                 fmt(gs, ".1f", MPA), fmt(k, ".1f", MPA), fmt(r, ".4f")]
                for s, l, p, g, gs, k, r in zip(mod["sigma_3_target_Pa"], mod["loop"],
                                                mod["p_mean_Pa"], mod["G_Pa"], mod["G_se_Pa"],
                                                mod["K_Pa"], mod["r2_G"])]
        page.table(["sigma_3 (MPa)", "loop", "p mean (MPa)", "G (MPa)", "G se (MPa)", "K (MPa)",
                    "r2 of G"], rows)
        fits = []
        for i in range(len(gp.get("G_ref_Pa", []))):
            fixed = bool(gp["m_fixed"][i])
            fits.append({"G_ref": gp["G_ref_Pa"][i], "p_ref": gp["p_ref_Pa"][i], "m": gp["m"][i],
                         "label": (f"G = {gp['G_ref_Pa'][i] * MPA:.0f} MPa (p / "
                                   f"{gp['p_ref_Pa'][i] * MPA:g} MPa)^{gp['m'][i]:.3f}"
                                   + (" (m fixed)" if fixed else " (m fitted)"))})
        fig = figures.shear_modulus(mod, fits, cap, target)
        page.figure(figures.save(fig, os.path.join(out_dir, prefix + "shear_modulus")),
                    "G against p from the unload-reload loops, with the G(p) fits")
    else:
        page.para("No unload-reload loops in these tests (run triaxial with --cycles for G).")
    fl = tb.get("plastic_flow", {})
    finite = fl and len(fl.get("eta_f", [])) and (np.isfinite(fl["beta_deg"]).any()
                                                    or np.isfinite(fl["xi"]).any())
    if fl and not finite:
        page.heading("Plastic flow", 3)
        page.para("beta and xi need the elastic moduli of the unload-reload loops (Eq. 5); "
                  "these tests have none (run triaxial with --cycles).")
    if finite:
        curves = []
        for t in sorted(set(fl["test"].tolist())):
            m = fl["test"] == t
            curves.append({"sigma_3": float(fl["sigma_3_target_Pa"][m][0]),
                           "eta_f": fl["eta_f"][m], "beta_deg": fl["beta_deg"][m],
                           "xi": fl["xi"][m]})
        curves.sort(key=lambda c: c["sigma_3"])
        page.heading("Plastic flow", 3)
        fig = figures.plastic_flow(curves, cap)
        page.figure(figures.save(fig, os.path.join(out_dir, prefix + "plastic_flow")),
                    "plastic flow angle beta (Eq. 7) and trajectory xi (Eq. 8) against eta_f")


def _seeds(prov):
    seeds = readers.seeds_of_yaml(prov.get("input_yaml", ""))
    if "seed" in prov and int(prov["seed"]) > 0:
        seeds = sorted(set(seeds) | {int(prov["seed"])})
    return seeds


def triaxial_page(run_dir, out_dir, target=None):
    run = readers.read_triaxial(run_dir)
    target = target or _target_for_scene(run["scene"])
    prov = run["provenance"]
    name = os.path.basename(os.path.normpath(run_dir))
    cap = figures.caption(name, run["fidelity"], _seeds(prov), prov.get("git_revision", "?"))
    page = Page(f"Triaxial run {name}: scene {run['scene']}, fidelity {run['fidelity']}")
    page.para(f"{len(run['tests'])} drained CTC test(s). Target drawn beside the simulation: "
              + (f"{target['name']} ({target['source']})." if target else "none."))
    page.heading("Tests", 2)
    _triaxial_sections(page, run, out_dir, cap, target, "stress_strain")
    an_dir = os.path.join(run_dir, "analysis")
    if os.path.exists(os.path.join(an_dir, "analysis.h5")):
        page.heading("Macro analysis (analyze)", 2)
        _analysis_sections(page, readers.read_analysis(an_dir), out_dir, cap, target)
    else:
        page.para("No analysis/ beside results.h5: run `analyze results.h5 --out analysis` (the "
                  "report program does) for the envelope, G(p) and plastic flow.")
    _provenance_block(page, prov)
    return page


def analysis_page(an_dir, out_dir, target=None):
    an = readers.read_analysis(an_dir)
    prov = an["provenance"]
    text = prov.get("input_yaml", "")
    fid = sorted(set(l.split(":", 1)[1].strip() for l in text.splitlines()
                     if l.strip().startswith("fidelity:")))
    scenes = sorted(set(l.split(":", 1)[1].strip() for l in text.splitlines()
                        if l.startswith("name:")))
    target = target or (_target_for_scene(scenes[0]) if len(scenes) == 1 else None)
    name = os.path.basename(os.path.normpath(an_dir))
    cap = figures.caption(name, ", ".join(fid), _seeds(prov), prov.get("git_revision", "?"))
    page = Page(f"Analysis {name}")
    page.para(f"{len(an['inputs'])} test(s): " + ", ".join(i["file"] + ":" + i["group"]
                                                          for i in an["inputs"]))
    _analysis_sections(page, an, out_dir, cap, target)
    _provenance_block(page, prov)
    return page


def _parameter_axes(cal):
    params = []
    for p in cal["summary"].get("parameters", []):
        kind = cal["units"].get(p["path"], "")
        cfg = next((c for c in cal["config"].get("parameters", []) if c["path"] == p["path"]), {})
        scale, unit = (1e-6, "MPa") if kind == "pressure" else (1.0, "")
        params.append({"name": p["name"], "scale": scale, "unit": unit, "best": p["value"],
                       "std_error": p.get("std_error"), "log": cfg.get("scale") == "log",
                       "identifiable": p.get("identifiable"), "at_bound": p.get("at_bound")})
    return params


def calibration_page(run_dir, out_dir, target=None):
    cal = readers.read_calibration(run_dir)
    s = cal["summary"]
    target = target or cal["target"]
    git = readers.git_of_version_line(cal["log"].get("version_line", ""))
    seeds = (s.get("seed_spread", {}) or {}).get("seeds") or cal["config"].get("seeds", [])
    name = os.path.basename(os.path.normpath(run_dir))
    cap = figures.caption(name, s.get("fidelity"), seeds, git)
    page = Page(f"Calibration {s.get('calibration')} against {s.get('target')}")
    logged = float(np.nansum(cal["evaluations"].get("wall_seconds", [])))
    page.para(f"Model {s.get('model')}, fidelity {s.get('fidelity')}, seeds "
              f"{', '.join(map(str, seeds))}; {s.get('evaluations')} evaluations, "
              f"{s.get('dem_runs')} DEM runs; wall time {fmt(logged, '.0f')} s summed over the "
              f"logged evaluations ({fmt(s.get('wall_seconds'), '.0f')} s in the last process, "
              f"which reuses the logged ones when it resumes). chi2 {fmt(s.get('chi2'), '.4g')} "
              f"over {s.get('dof')} degrees of freedom.")
    if target:
        page.para(f"Target {target['name']}: {target['source']}")
    page.code(cal["log"].get("command_line", ""))
    params = _parameter_axes(cal)
    page.heading("Fitted parameters", 2)
    page.table(["parameter", "value", "std. error", "identifiable"],
               [[p["name"] + (f" ({p['unit']})" if p["unit"] else ""),
                 fmt(p["best"], ".4g", p["scale"]), fmt(p["std_error"], ".3g", p["scale"]),
                 ("yes" if p["identifiable"] else "no")
                 + (" (at its bound)" if p["at_bound"] else "")] for p in params])
    env = s.get("envelope", {})
    page.heading("Macro result beside the target", 2)
    page.table(["", "fitted", "target"],
               [["phi (deg)", fmt(env.get("phi", {}).get("fitted"), ".2f", figures.DEG),
                 fmt(env.get("phi", {}).get("target"), ".2f", figures.DEG)],
                ["c (MPa)", fmt(env.get("c", {}).get("fitted"), ".4f", MPA),
                 fmt(env.get("c", {}).get("target"), ".4f", MPA)]]
               + ([["phi sd over seeds (deg)", fmt(s["seed_spread"].get("phi_sd"), ".3f",
                                                   figures.DEG), ""],
                   ["c sd over seeds (MPa)", fmt(s["seed_spread"].get("c_sd"), ".4f", MPA), ""]]
                  if len(seeds) > 1 else []))
    if s.get("fidelity_warning"):
        page.para("Fidelity warning: " + s["fidelity_warning"])
    rows, pts = [], []
    for t in s.get("tests", []):
        def pair(key, spec, scale):
            v = t.get(key, {}) or {}
            return [fmt(v.get("fitted"), spec, scale), fmt(v.get("target"), spec, scale)]
        rows.append([fmt(t["sigma_3"], ".2f", MPA), *pair("q_f", ".3f", MPA),
                     *pair("eps_1_f", ".2f", 100), *pair("eps_v_end", ".2f", 100),
                     *pair("G", ".0f", MPA)])
        q = (t.get("q_f") or {}).get("fitted")
        if q is not None and math.isfinite(float(q)):
            pts.append((3 * t["sigma_3"] + q, q / math.sqrt(3)))
    page.table(["sigma_3 (MPa)", "q_f (MPa)", "target", "eps_1 at q_f (%)", "target",
                "eps_v end (%)", "target", "G (MPa)", "target"], rows,
               "The best evaluation as logged: eps_v end is at the end of that test, which "
               "stops after the peak when the target needs no more; '-': not computed there "
               "(G needs cycles) or not in the target.")
    phi, c = env.get("phi", {}).get("fitted"), env.get("c", {}).get("fitted")
    if pts and phi is not None and math.isfinite(phi):
        a, k = figures.dp_from_mc(phi, c)
        tgt = ({"phi": target["phi"][0], "c": target["c"][0], "tests": target["tests"]}
               if target and target["phi"] and target["c"] else None)
        fig = figures.envelope(pts, cap, {"alpha": a, "k": k, "phi": phi, "c": c}, tgt)
        page.figure(figures.save(fig, os.path.join(out_dir, "envelope")),
                    "failure envelope of the best point (its fitted phi, c as a DP line) and the "
                    "target's")
    rf = s.get("refine") or {}
    if rf.get("fidelity"):
        page.heading(f"Refined at {rf['fidelity']}", 2)
        page.para(f"The fit above, corrected on the residuals at {rf['fidelity']} by "
                  f"Gauss-Newton steps with its own Jacobian: {rf.get('evaluations')} "
                  f"evaluations there; {rf.get('message', '')}.")
        if rf.get("ok"):
            scale = {p["name"]: (p["scale"], p["unit"]) for p in params}
            page.table(["parameter", "refined", "std. error (the fit's Jacobian)"],
                       [[p["name"] + (f" ({scale[p['name']][1]})" if scale.get(p["name"], (1, ""))[1]
                                      else ""),
                         fmt(p["value"], ".4g", scale.get(p["name"], (1.0, ""))[0]),
                         fmt(p.get("std_error"), ".3g", scale.get(p["name"], (1.0, ""))[0])]
                        for p in rf.get("parameters", [])])
            e = rf.get("envelope", {})
            rows = [["phi (deg)", fmt(e.get("phi_start"), ".2f", figures.DEG),
                     fmt(e.get("phi"), ".2f", figures.DEG),
                     fmt(env.get("phi", {}).get("target"), ".2f", figures.DEG)],
                    ["c (MPa)", fmt(e.get("c_start"), ".4f", MPA), fmt(e.get("c"), ".4f", MPA),
                     fmt(env.get("c", {}).get("target"), ".4f", MPA)],
                    ["objective", fmt(rf.get("start_objective"), ".4g"),
                     fmt(rf.get("objective"), ".4g"), ""]]
            for t, q in zip(s.get("tests", []), rf.get("q_f", [])):
                rows.append([f"q_f at {fmt(t['sigma_3'], '.2f', MPA)} MPa (MPa)", "",
                             fmt(q, ".3f", MPA), fmt((t.get("q_f") or {}).get("target"), ".3f",
                                                     MPA)])
            page.table(["", f"the fit, at {rf['fidelity']}", "refined", "target"], rows)
    page.heading("Objective and parameters against evaluation", 2)
    fig = figures.calibration_history(cal["evaluations"], params, cap)
    page.figure(figures.save(fig, os.path.join(out_dir, "history")),
                "objective and free parameters against the evaluation index")
    stages = s.get("stages", []) or []
    if stages:
        page.table(["stage (this process)", "points", "objective at its end", "how it ended"],
                   [[st["method"], st["points"], fmt(st["objective"], ".5g"),
                     st.get("message", "")] for st in stages])
    best = os.path.join(run_dir, "best")
    if os.path.exists(os.path.join(best, "results.h5")):
        page.heading("The best point, rerun with unload-reload cycles to the final strain", 2)
        page.para("calibrate reran the fitted parameters at the same fidelity and seed as a full "
                  "triaxial set (the cycles and the longer shearing can move q_f a little from "
                  "the logged evaluation, which stops after the peak when the target does not "
                  "need more).")
        run = readers.read_triaxial(best)
        bcap = figures.caption(name + "/best", run["fidelity"], _seeds(run["provenance"]),
                               run["provenance"].get("git_revision", "?"))
        _triaxial_sections(page, run, out_dir, bcap, target, "best_stress_strain")
        if os.path.exists(os.path.join(best, "analysis", "analysis.h5")):
            _analysis_sections(page, readers.read_analysis(os.path.join(best, "analysis")),
                               out_dir, bcap, target, prefix="best_")
    page.heading("Configuration", 3)
    page.code(cal["config_text"].strip())
    return page


def fidelity_page(run_dir, out_dir, csv_path=None):
    csv_path = csv_path or os.path.join(run_dir, "fidelity.csv")
    rows = readers.read_csv(csv_path)
    with open(csv_path) as f:
        comments = [l[1:].strip() for l in f if l.startswith("#")]
    name = os.path.basename(os.path.normpath(run_dir))
    tagged = dict(c.split(":", 1) for c in comments if c.split(":", 1)[0] in ("git", "seeds"))
    cap = figures.caption(name, "all levels", tagged.get("seeds", "").split(),
                          tagged.get("git", "not given").strip())
    page = Page(f"Fidelity levels: run time against error ({name})")
    for c in comments:
        page.para(c)
    header = list(rows.keys())
    n = len(rows["level"])
    page.table(header, [[rows[h][i] if isinstance(rows[h], list) else f"{rows[h][i]:.4g}"
                         for h in header] for i in range(n)])
    fig = figures.fidelity_chart(rows, cap)
    page.figure(figures.save(fig, os.path.join(out_dir, "fidelity")),
                "wall time against error of the fidelity levels, Pareto front joined")
    return page


def _markdown_into(page, text):
    """The paragraphs and pipe tables of a simple Markdown text (as sensitivity writes it)."""
    para, table = [], []

    def flush():
        if para:
            page.para(" ".join(para))
            para.clear()
        if table:
            rows = [[c.strip() for c in l.strip().strip("|").split("|")] for l in table]
            body = [r for r in rows[1:] if not all(set(c) <= set("-: ") for c in r)]
            page.table(rows[0], body)
            table.clear()

    titles = 0
    for line in text.splitlines():
        if line.startswith("#"):
            flush()
            level = len(line) - len(line.lstrip("#"))
            titles += level == 1
            if level > 1 or titles > 1:  # the first title is the page's
                page.heading(line.lstrip("#").strip(), min(level + 1, 4))
            continue
        if line.startswith("|"):
            if para:
                flush()
            table.append(line)
        elif not line.strip():
            flush()
        else:
            if table:
                flush()
            para.append(line.strip())
    flush()


def sensitivity_page(run_dir, out_dir):
    texts = []
    for md in ("table4.md", "morris.md"):
        if os.path.exists(os.path.join(run_dir, md)):
            with open(os.path.join(run_dir, md)) as f:
                texts.append(f.read())
    text = "\n\n".join(texts)
    title = next((l[2:] for l in text.splitlines() if l.startswith("# ")), "Sensitivity study")
    m_fid = re.search(r"Fidelity (\S+),", text)
    m_seeds = re.search(r"seeds ([0-9 ]+);", text)
    seeds = [int(x) for x in m_seeds.group(1).split()] if m_seeds else []
    name = os.path.basename(os.path.normpath(run_dir))
    cap = figures.caption(name, m_fid.group(1) if m_fid else "?", seeds,
                          readers.git_of_version_line(text))
    page = Page(title)
    _markdown_into(page, text)
    page.heading("beta and xi against eta_f per sweep (seed means)", 2)
    for path in sorted(glob.glob(os.path.join(run_dir, "*.csv"))):
        rows = readers.read_csv(path)
        tags = [k[len("beta_deg_mean_"):] for k in rows if k.startswith("beta_deg_mean_")]
        if "eta_f" not in rows or not tags:
            continue
        sweep = os.path.basename(path)[:-4]
        curves = [{"sigma_3": float("nan"),
                   "label": f"{sweep.split('_', 1)[-1]} = {t.replace('_', ' ')}",
                   "eta_f": rows["eta_f"], "beta_deg": rows[f"beta_deg_mean_{t}"],
                   "xi": rows[f"xi_mean_{t}"]} for t in tags]
        fig = figures.plastic_flow(curves, cap, title=sweep)
        page.figure(figures.save(fig, os.path.join(out_dir, sweep)),
                    f"{sweep}: beta (Eq. 7) and xi (Eq. 8) against eta_f, mean over the seeds")
    return page


def table_page(run_dir, out_dir):
    name = os.path.basename(os.path.normpath(run_dir))
    page = Page(f"Results {name}")
    for path in sorted(glob.glob(os.path.join(run_dir, "*.csv"))):
        rows = readers.read_csv(path)
        header = list(rows.keys())
        n = len(rows[header[0]]) if header else 0
        page.heading(os.path.basename(path), 3)
        page.table(header, [[rows[h][i] if isinstance(rows[h], list) else f"{rows[h][i]:.5g}"
                             for h in header] for i in range(min(n, 200))],
                   "first 200 rows" if n > 200 else "")
    return page


def build(run_dir, out_dir=None, target_file=None):
    """Writes the report of run_dir into out_dir (default run_dir/report); returns the paths of
    index.html and report.md."""
    out_dir = out_dir or os.path.join(run_dir, "report")
    os.makedirs(out_dir, exist_ok=True)
    target = readers.read_target_file(target_file) if target_file else None
    kind = kind_of(run_dir)
    if kind == "calibration":
        page = calibration_page(run_dir, out_dir, target)
    elif kind == "triaxial":
        page = triaxial_page(run_dir, out_dir, target)
    elif kind == "analysis":
        page = analysis_page(run_dir, out_dir, target)
    elif kind == "fidelity":
        page = fidelity_page(run_dir, out_dir)
    elif kind == "sensitivity":
        page = sensitivity_page(run_dir, out_dir)
    else:
        page = table_page(run_dir, out_dir)
    if kind == "table":
        for png in sorted(glob.glob(os.path.join(run_dir, "*.png"))):
            svg = png[:-4] + ".svg"
            rel = os.path.relpath(png, out_dir)
            page.figure((rel, os.path.relpath(svg, out_dir) if os.path.exists(svg) else rel),
                        os.path.basename(png))
    return page.write(out_dir)

