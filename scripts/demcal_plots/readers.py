"""Readers of the files the demcal programs write; everything comes back in SI units.

- triaxial: DIR/results.h5 (experiments/src/triaxial_output.cpp): /provenance attributes, root
  attributes scene and fidelity, /tests/<s3_XXXXkPa>/ with series and summary attributes;
- analyze: DIR/analysis.h5 (experiments/apps/analyze.cpp): tables as groups of column datasets
  (failure, envelope, moduli, gp_fit, plastic_flow) and /inputs/<i> naming each test's file;
- calibrate: DIR/log.h5 (calibrate/src/evaluation_log.cpp: the table /evaluations, the text
  lines of /text, the config and target YAML in input_yaml) and DIR/summary.yaml;
- the fidelity-study CSV (its format is in figures.fidelity_chart's docstring).
"""
import csv
import math
import os
import re

import h5py
import numpy as np
import yaml

_PRESSURE = {"Pa": 1.0, "kPa": 1e3, "MPa": 1e6, "GPa": 1e9}
_ANGLE = {"deg": math.pi / 180.0, "rad": 1.0}
_LENGTH = {"m": 1.0, "mm": 1e-3, "cm": 1e-2}


def text(value):
    """An HDF5 string attribute or dataset as str."""
    if isinstance(value, bytes):
        return value.decode("utf-8", "replace")
    if isinstance(value, np.ndarray) and value.shape == ():
        return text(value[()])
    return str(value)


def quantity(value):
    """(SI value, unit kind) of a YAML quantity such as "0.114 MPa"; kind is "pressure",
    "angle", "length" or "" for a plain number. Raises ValueError on an unknown unit."""
    if isinstance(value, (int, float)):
        return float(value), ""
    m = re.fullmatch(r"\s*([-+0-9.eE]+)\s*([A-Za-z/0-9]*)\s*", str(value))
    if not m:
        raise ValueError(f"not a quantity: {value!r}")
    number, unit = float(m.group(1)), m.group(2)
    if not unit:
        return number, ""
    for kind, table in (("pressure", _PRESSURE), ("angle", _ANGLE), ("length", _LENGTH)):
        if unit in table:
            return number * table[unit], kind
    raise ValueError(f"unknown unit {unit!r} in {value!r}")


def read_csv(path):
    """A demcal CSV (comment lines start with '#') as {column: numpy array}."""
    with open(path, newline="") as f:
        rows = list(csv.reader(line for line in f if not line.startswith("#")))
    header, data = rows[0], rows[1:]
    out = {}
    for i, name in enumerate(header):
        values = [r[i] for r in data]
        try:
            out[name] = np.array([float(v) for v in values])
        except ValueError:
            out[name] = values
    return out


def _provenance(h5, group="/provenance"):
    if group not in h5:
        return {}
    p = {k: (text(v) if not isinstance(v, (np.integer, int)) else int(v))
         for k, v in h5[group].attrs.items()}
    if "input_yaml" in h5[group]:
        p["input_yaml"] = text(h5[group]["input_yaml"][()])
    return p


def read_triaxial(run_dir):
    """A triaxial results directory: scene, fidelity, provenance and the tests (sorted by
    sigma_3), each with its summary attributes and series as numpy arrays."""
    path = os.path.join(run_dir, "results.h5")
    with h5py.File(path, "r") as h5:
        run = {"dir": run_dir, "scene": text(h5.attrs.get("scene", "")),
               "fidelity": text(h5.attrs.get("fidelity", "")), "provenance": _provenance(h5),
               "tests": []}
        for name in h5.get("tests", {}):
            g = h5["tests"][name]
            attrs = {k: (text(v) if isinstance(v, bytes) else v) for k, v in g.attrs.items()}
            series = {k: np.array(g[k]) for k in g if isinstance(g[k], h5py.Dataset)}
            run["tests"].append({"name": name, "attrs": attrs, "series": series,
                                 "ok": bool(attrs.get("ok", 1))})
    run["tests"].sort(key=lambda t: float(t["attrs"].get("sigma_3", 0)))
    return run


def _tables(h5, names):
    out = {}
    for name in names:
        if name in h5:
            out[name] = {k: np.array(h5[name][k]) for k in h5[name]}
    return out


def read_analysis(analysis_dir):
    """analyze's output: {tables: {failure, envelope, moduli, gp_fit, plastic_flow},
    provenance, inputs: [{file, group, sigma_3_target}]}."""
    with h5py.File(os.path.join(analysis_dir, "analysis.h5"), "r") as h5:
        tables = _tables(h5, ["failure", "envelope", "moduli", "gp_fit", "plastic_flow"])
        inputs = []
        for key in sorted(h5.get("inputs", {}), key=int):
            a = h5["inputs"][key].attrs
            inputs.append({"file": text(a["file"]), "group": text(a["group"]),
                           "sigma_3_target": float(a["sigma_3_target"])})
        return {"dir": analysis_dir, "tables": tables, "provenance": _provenance(h5),
                "inputs": inputs}


def seeds_of_yaml(source):
    """The numerics.seed values named in (possibly several concatenated) scene YAML texts."""
    return sorted({int(s) for s in re.findall(r"^\s*seed:\s*(\d+)", source or "", re.M)})


def read_target_yaml(source):
    """A target file's text as {name, source, phi (rad), c (Pa), tests: [{sigma_3, q_f, eps_1_f,
    eps_v_end, G: (value SI, uncertainty SI, kind) or None, curve}]}."""
    doc = yaml.safe_load(source) or {}

    def value(entry):
        if not isinstance(entry, dict) or "value" not in entry:
            return None
        v, _ = quantity(entry["value"])
        u = quantity(entry.get("uncertainty", 0))[0]
        return (v, u, str(entry.get("kind", "")))

    env = doc.get("envelope", {}) or {}
    target = {"name": doc.get("name", ""), "source": doc.get("source", ""),
              "phi": value(env.get("phi")), "c": value(env.get("c")), "tests": []}
    for t in doc.get("tests", []) or []:
        target["tests"].append({
            "sigma_3": quantity(t["sigma_3"])[0],
            **{k: value(t.get(k)) for k in ("q_f", "eps_1_f", "eps_v_end", "G")},
            "curve": (t.get("curve") or {}).get("file")})
    return target


def read_target_file(path):
    with open(path) as f:
        target = read_target_yaml(f.read())
    target["file"] = path
    return target


def read_calibration(run_dir):
    """A calibration run directory: the summary, the evaluation table, the per-evaluation text
    (stage, failure, fidelity), the parameter names/paths/units, the config and the target."""
    with open(os.path.join(run_dir, "summary.yaml")) as f:
        summary = yaml.safe_load(f)
    with h5py.File(os.path.join(run_dir, "log.h5"), "r") as h5:
        evaluations = {k: np.array(h5["evaluations"][k]) for k in h5["evaluations"]}
        lines = {k: text(h5["text"][k][()]).split("\n") for k in h5["text"]}
        input_yaml = text(h5["input_yaml"][()])
        log = {k: text(v) for k, v in h5.attrs.items()}
    config_text, _, target_text = input_yaml.partition("\n---\n")
    config = yaml.safe_load(config_text) or {}
    units = {}
    for p in config.get("parameters", []) or []:
        try:
            units[p["path"]] = quantity(p.get("lower", 0))[1]
        except ValueError:
            units[p["path"]] = ""
    return {"dir": run_dir, "summary": summary, "evaluations": evaluations, "lines": lines,
            "log": log, "config": config, "config_text": config_text,
            "target": read_target_yaml(target_text) if target_text.strip() else None,
            "units": units}


def git_of_version_line(line):
    """The git revision inside a version line 'demcal X 0.1.0 (git abc123, ...)'."""
    m = re.search(r"\(git ([^,)]+)", line or "")
    return m.group(1) if m else "unknown"
