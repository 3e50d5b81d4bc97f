"""The figures, one function each, in the paper's units (MPa, %, deg) and drawn with matplotlib.

Every function takes data already read (readers.py) and a caption line, returns a matplotlib
Figure, and draws the simulation and, where given, the target in the same frame. save() writes
a figure as PNG and SVG next to each other, each through a temporary name.
"""
import math
import os

import numpy as np
from matplotlib.figure import Figure

from .atomic import temp_name

MPA = 1e-6
PCT = 100.0
DEG = 180.0 / math.pi


def dp_from_mc(phi, c):
    """Drucker-Prager (alpha, k) of the compression-cone match to Mohr-Coulomb (phi, c)
    (DESIGN.md section 6; the check there: 40.2 deg, 9 kPa -> 0.316, 10 kPa)."""
    s = math.sin(phi)
    d = math.sqrt(3.0) * (3.0 - s)
    return 2.0 * s / d, 6.0 * c * math.cos(phi) / d


def mc_from_dp(alpha, k):
    """The inverse match: (phi, c) from (alpha, k)."""
    s = 3.0 * math.sqrt(3.0) * alpha / (2.0 + math.sqrt(3.0) * alpha)
    phi = math.asin(s)
    return phi, math.sqrt(3.0) * k * (3.0 - s) / (6.0 * math.cos(phi))


def caption(run, fidelity, seeds, git, extra=""):
    """The line under every figure: which run, fidelity, seeds and source revision."""
    seeds_text = ", ".join(str(s) for s in seeds) if seeds else "?"
    line = f"run {run} | fidelity {fidelity or '?'} | seed(s) {seeds_text} | git {git}"
    return line + (f" | {extra}" if extra else "")


def _figure(ncols, caption_line, width=5.0, height=4.0):
    fig = Figure(figsize=(width * ncols, height + 0.4))
    axes = fig.subplots(1, ncols, squeeze=False)[0]
    fig.text(0.01, 0.01, caption_line, fontsize=7, color="0.3", ha="left", va="bottom")
    for ax in axes:
        ax.grid(alpha=0.3)
    return fig, axes


def _finish(fig):
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    return fig


def save(fig, stem):
    """Writes stem.png and stem.svg; returns their file names (without the directory)."""
    names = []
    for ext in ("png", "svg"):
        out = f"{stem}.{ext}"
        tmp = temp_name(out)
        # No date and fixed element ids in the SVG, so that regenerating a report from the same
        # data gives the same files (committed reports stay diff-free).
        import matplotlib

        matplotlib.rcParams["svg.hashsalt"] = "demcal"
        fig.savefig(tmp, dpi=110 if ext == "png" else None, format=ext,
                    metadata={"Date": None} if ext == "svg" else None)
        os.replace(tmp, out)
        names.append(os.path.basename(out))
    return names


def _colours(n):
    import matplotlib

    cmap = matplotlib.colormaps["viridis"]
    return [cmap(0.9 * i / max(1, n - 1)) for i in range(n)]


def stress_strain(tests, caption_line, target=None, target_curves=None, title=""):
    """q-eps_1 and eps_v-eps_1, one colour per confining pressure (the paper's Figs. 6-8).

    tests: [{sigma_3, eps_1, q, eps_v}] (SI, strains as fractions). target: readers'
    target dict; its q_f are drawn as markers at eps_1_f where the target gives that strain and
    as dotted lines where it does not, eps_v_end as markers at the simulation's last strain.
    target_curves: {sigma_3: {eps_1, q_Pa, eps_v}} drawn dashed."""
    fig, (ax_q, ax_v) = _figure(2, caption_line)
    colours = _colours(len(tests))
    targets = {round(t["sigma_3"]): t for t in (target or {}).get("tests", [])}
    for colour, t in zip(colours, tests):
        e1 = PCT * np.asarray(t["eps_1"])
        label = f"sigma_3 = {t['sigma_3'] * MPA:.1f} MPa"
        ax_q.plot(e1, MPA * np.asarray(t["q"]), color=colour, lw=1.1, label=label)
        ax_v.plot(e1, PCT * np.asarray(t["eps_v"]), color=colour, lw=1.1)
        tt = targets.get(round(t["sigma_3"]))
        curve = (target_curves or {}).get(round(t["sigma_3"]))
        if curve is not None:
            ax_q.plot(PCT * curve["eps_1"], MPA * curve["q_Pa"], "--", color=colour, lw=1)
            ax_v.plot(PCT * curve["eps_1"], PCT * curve["eps_v"], "--", color=colour, lw=1)
        if tt is None:
            continue
        if tt["q_f"] and tt["eps_1_f"]:
            ax_q.errorbar(PCT * tt["eps_1_f"][0], MPA * tt["q_f"][0], xerr=PCT * tt["eps_1_f"][1],
                          yerr=MPA * tt["q_f"][1], fmt="s", color=colour, ms=6, mfc="none",
                          capsize=2)
        elif tt["q_f"]:
            ax_q.axhline(MPA * tt["q_f"][0], ls=":", color=colour, lw=1)
        if tt["eps_v_end"] and len(e1):
            ax_v.errorbar(e1[-1], PCT * tt["eps_v_end"][0], yerr=PCT * tt["eps_v_end"][1], fmt="s",
                          color=colour, ms=6, mfc="none", capsize=2)
    if target:
        ax_q.plot([], [], "s", color="0.4", mfc="none", label="target q_f at eps_1_f")
        ax_q.plot([], [], ":", color="0.4", label="target q_f (strain not given)")
        if target_curves:
            ax_q.plot([], [], "--", color="0.4", label="target curve")
        ax_v.plot([], [], "s", color="0.4", mfc="none", label="target eps_v at the end")
        ax_v.legend(fontsize=7, loc="best")
    ax_q.set_xlabel("axial strain eps_1 (%)")
    ax_q.set_ylabel("deviator stress q (MPa)")
    ax_q.legend(fontsize=7, loc="best")
    ax_v.set_xlabel("axial strain eps_1 (%)")
    ax_v.set_ylabel("volumetric strain eps_v (%, contraction +)")
    if title:
        fig.suptitle(title, fontsize=9)
    return _finish(fig)


def envelope(points, caption_line, fit=None, target=None, title=""):
    """Failure points in sqrt(J2)-I1 space with the fitted Drucker-Prager line and the target's
    (the paper's Fig. 5). points: [(I1_f, sqrtJ2_f)] in Pa. fit: {alpha, k, phi, c} of the
    simulation (phi rad, c and k Pa), target: {phi, c} of the target; MC phi and c in the
    legend of both lines."""
    fig, (ax,) = _figure(1, caption_line, width=6.0, height=4.5)
    i1 = np.array([p[0] for p in points]) * MPA
    sj = np.array([p[1] for p in points]) * MPA
    top = max(np.nanmax(i1) if np.isfinite(i1).any() else 1.0, 1.0) * 1.1
    x = np.linspace(0.0, top, 50)
    ax.plot(i1, sj, "o", color="C0", label="simulation failure points")
    if fit and all(np.isfinite([fit["alpha"], fit["k"]])):
        ax.plot(x, fit["alpha"] * x + fit["k"] * MPA, "-", color="C0",
                label=(f"DP fit: alpha {fit['alpha']:.3f}, k {fit['k'] * MPA:.3f} MPa\n"
                       f"  MC phi {fit['phi'] * DEG:.1f} deg, c {fit['c'] * MPA:.3f} MPa"))
    if target and target.get("phi") and target.get("c"):
        a, k = dp_from_mc(target["phi"], target["c"])
        ax.plot(x, a * x + k * MPA, "--", color="C3",
                label=(f"target: alpha {a:.3f}, k {k * MPA:.3f} MPa\n"
                       f"  MC phi {target['phi'] * DEG:.1f} deg, c {target['c'] * MPA:.3f} MPa"))
        for tt in target.get("tests", []):
            if tt["q_f"]:
                q = tt["q_f"][0]
                ax.plot((3 * tt["sigma_3"] + q) * MPA, q / math.sqrt(3) * MPA, "x", color="C3")
        ax.plot([], [], "x", color="C3", label="target failure points")
    ax.set_xlim(0, top)
    ax.set_ylim(bottom=0)
    ax.set_xlabel("I1 = sigma_1 + 2 sigma_3 at failure (MPa)")
    ax.set_ylabel("sqrt(J2) = q / sqrt(3) at failure (MPa)")
    ax.legend(fontsize=7, loc="upper left")
    if title:
        ax.set_title(title, fontsize=9)
    return _finish(fig)


def shear_modulus(loops, fits, caption_line, target=None, title=""):
    """G against p from the unload-reload loops with the G(p) fits (the paper's Fig. 11).
    loops: {p_mean_Pa, G_Pa, G_se_Pa} arrays; fits: [{G_ref, p_ref, m, label}] (SI);
    target G values are drawn at p = sigma_3, which is how the targets state them."""
    fig, (ax,) = _figure(1, caption_line, width=6.0, height=4.5)
    p = np.asarray(loops["p_mean_Pa"]) * MPA
    g = np.asarray(loops["G_Pa"]) * MPA
    se = np.asarray(loops["G_se_Pa"]) * MPA
    keep = np.isfinite(p) & np.isfinite(g)  # a loop too short to fit has NaN G
    ax.errorbar(p[keep], g[keep], yerr=np.nan_to_num(se[keep]), fmt="o", color="C0", capsize=2,
                label="simulation, one point per loop"
                + (f" ({(~keep).sum()} loop(s) too short to fit)" if (~keep).any() else ""))
    top = max(p[keep].max() if keep.any() else 1.0, 1.0) * 1.15
    x = np.linspace(top / 200, top, 100)
    for fit, style in zip(fits, ("-", "-.")):
        if np.isfinite(fit["G_ref"]) and np.isfinite(fit["m"]):
            ax.plot(x, fit["G_ref"] * MPA * (x / (fit["p_ref"] * MPA)) ** fit["m"], style,
                    color="C0", label=fit["label"])
    if target:
        pts = [(t["sigma_3"], t["G"]) for t in target.get("tests", []) if t["G"]]
        if pts:
            ax.errorbar([s * MPA for s, _ in pts], [v[0] * MPA for _, v in pts],
                        yerr=[v[1] * MPA for _, v in pts], fmt="s", mfc="none", color="C3",
                        capsize=2, label="target G (at p = sigma_3)")
    ax.set_xlim(0, top)
    ax.set_ylim(bottom=0)
    ax.set_xlabel("mean stress p of the loop (MPa)")
    ax.set_ylabel("elastic shear modulus G (MPa)")
    ax.legend(fontsize=7, loc="best")
    if title:
        ax.set_title(title, fontsize=9)
    return _finish(fig)


def plastic_flow(curves, caption_line, title=""):
    """beta and xi against eta_f, one line per test (the paper's Figs. 13-19).
    curves: [{sigma_3, eta_f, beta_deg, xi}] with xi as a fraction, optionally with a "label"
    (a sensitivity study labels its curves by the swept parameter instead)."""
    fig, (ax_b, ax_x) = _figure(2, caption_line)
    for colour, c in zip(_colours(len(curves)), curves):
        label = c.get("label") or f"sigma_3 = {c['sigma_3'] * MPA:.1f} MPa"
        ax_b.plot(c["eta_f"], c["beta_deg"], color=colour, lw=1.1, label=label)
        ax_x.plot(c["eta_f"], PCT * np.asarray(c["xi"]), color=colour, lw=1.1)
    ax_b.axhline(90.0, color="0.5", lw=0.8, ls=":")
    ax_b.set_xlabel("shear stress ratio eta_f = sqrt(J2) / sqrt(J2_f)")
    ax_b.set_ylabel("plastic flow angle beta (deg; > 90 dilative)")
    ax_b.legend(fontsize=7, loc="best")
    ax_x.set_xlabel("shear stress ratio eta_f = sqrt(J2) / sqrt(J2_f)")
    ax_x.set_ylabel("plastic strain trajectory xi (%)")
    if title:
        fig.suptitle(title, fontsize=9)
    return _finish(fig)


def calibration_history(evals, parameters, caption_line, title=""):
    """The objective and each free parameter against the evaluation index.
    evals: {index, ok, objective, seed, x_<i>} arrays; parameters: [{name, scale, unit}] where
    scale converts SI to the axis unit."""
    n = len(parameters)
    fig = Figure(figsize=(6.5, 2.6 * (n + 1) + 0.4))
    axes = fig.subplots(n + 1, 1, sharex=True, squeeze=False)[:, 0]
    fig.text(0.01, 0.005, caption_line, fontsize=7, color="0.3", ha="left", va="bottom")
    idx = np.asarray(evals["index"])
    ok = np.asarray(evals["ok"]) != 0
    obj = np.asarray(evals["objective"], dtype=float)
    seeds = np.asarray(evals["seed"]).astype(int)
    main_seed = seeds[0] if len(seeds) else 0
    main = ok & (seeds == main_seed)
    ax = axes[0]
    ax.semilogy(idx[main], obj[main], "o", ms=3, color="C0", label=f"evaluation (seed {main_seed})")
    other = ok & (seeds != main_seed)
    if other.any():
        ax.semilogy(idx[other], obj[other], "^", ms=4, color="C2", label="other seeds (spread)")
    if main.any():
        best = np.minimum.accumulate(np.where(main, obj, np.inf))
        ax.semilogy(idx, np.where(np.isfinite(best), best, np.nan), "-", color="C1", lw=1.2,
                    label="best so far")
    if (~ok).any():
        y = np.nanmax(obj[ok]) if ok.any() else 1.0
        ax.semilogy(idx[~ok], np.full((~ok).sum(), y), "x", color="C3",
                    label="failed (penalised)")
    ax.set_ylabel("objective (sum of squared\nnormalised residuals)")
    ax.legend(fontsize=7, loc="best")
    ax.grid(alpha=0.3)
    for i, (ax, p) in enumerate(zip(axes[1:], parameters)):
        x = np.asarray(evals[f"x_{i}"]) * p["scale"]
        ax.plot(idx[ok], x[ok], "o", ms=3, color="C0")
        if (~ok).any():
            ax.plot(idx[~ok], x[~ok], "x", color="C3")
        if p.get("best") is not None:
            ax.axhline(p["best"] * p["scale"], color="C1", lw=1, ls="--", label="fitted")
            ax.legend(fontsize=7, loc="best")
        if p.get("log"):
            from matplotlib.ticker import FormatStrFormatter

            ax.set_yscale("log")
            ax.yaxis.set_major_formatter(FormatStrFormatter("%.3g"))
            ax.yaxis.set_minor_formatter(FormatStrFormatter("%.3g"))
        ax.set_ylabel(f"{p['name']}" + (f" ({p['unit']})" if p["unit"] else ""))
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("evaluation")
    if title:
        fig.suptitle(title, fontsize=9)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    return fig


def fidelity_chart(rows, caption_line, title=""):
    """Wall time against error of the fidelity levels, one panel per error column.

    The CSV it reads (readers.read_csv), one row per level and setting:
        level     name of the fidelity level (ci, calib, fast, standard, high, full)
        setting   free text telling settings of one level apart ("default", "I 1e-3", ...)
        wall_s    wall time of the run in seconds (one triaxial set or one evaluation)
        err_*     one or more error columns against the reference level, named with their
                  unit: err_q_f_pct, err_phi_deg, err_c_kPa, err_G_pct, ...
        pareto    1 if the row is on the time/error Pareto front, else 0
        sd_*      optional: the seed-to-seed sd of err_* in its unit, drawn as an error bar
    Lines starting with '#' are comments: name the reference level and the command there; the
    comments "# git: REV" and "# seeds: 1 2" fill the caption line (report.fidelity_page)."""
    errors = [k for k in rows if k.startswith("err_")]
    if not errors:
        raise ValueError("fidelity CSV: no err_* column")
    for need in ("level", "wall_s", "pareto"):
        if need not in rows:
            raise ValueError(f"fidelity CSV: missing column {need}")
    fig, axes = _figure(len(errors), caption_line, width=4.6)
    wall = np.asarray(rows["wall_s"], dtype=float)
    pareto = np.asarray(rows["pareto"], dtype=float) != 0
    levels = list(rows["level"])
    settings = list(rows.get("setting", [""] * len(levels)))
    for ax, col in zip(axes, errors):
        err = np.asarray(rows[col], dtype=float)
        sd_col = "sd_" + col[4:]
        if sd_col in rows and not isinstance(rows[sd_col], list):
            ax.errorbar(wall, err, yerr=np.asarray(rows[sd_col], dtype=float), fmt="none",
                        ecolor="0.75", elinewidth=0.8, capsize=2, label="seed sd")
        ax.plot(wall[~pareto], err[~pareto], "o", color="0.6", label="dominated")
        ax.plot(wall[pareto], err[pareto], "o", color="C0", label="Pareto front")
        order = np.argsort(wall[pareto])
        ax.plot(wall[pareto][order], err[pareto][order], "-", color="C0", lw=1)
        for w, e, lv, st in zip(wall, err, levels, settings):
            ax.annotate(f"{lv}" + (f" ({st})" if st and st != "default" else ""), (w, e),
                        fontsize=6, xytext=(3, 3), textcoords="offset points")
        from matplotlib.ticker import FormatStrFormatter

        ax.set_xscale("log")
        ax.xaxis.set_major_formatter(FormatStrFormatter("%g"))
        ax.xaxis.set_minor_formatter(FormatStrFormatter("%g"))
        ax.tick_params(axis="x", which="minor", labelsize=6)
        ax.set_xlabel("wall time (s)")
        unit = col.rsplit("_", 1)[-1]
        unit = {"pct": "%"}.get(unit, unit)
        ax.set_ylabel(f"{col[4:].rsplit('_', 1)[0]} error ({unit})")
        ax.legend(fontsize=7, loc="best")
    if title:
        fig.suptitle(title, fontsize=9)
    return _finish(fig)
