#!/usr/bin/python3
"""Unit tests of scripts/demcal_plots: the cone match against DESIGN.md's worked check, unit
parsing, the fidelity chart from a small synthetic CSV, and the page checker on a good page
and on broken ones (it must catch a missing image, a broken link and an undecodable PNG).
usage: test_demcal_plots.py SCRIPTS_DIR WORK_DIR   (exit 77: python modules missing, skipped)
"""
import math
import os
import shutil
import sys
import unittest

SCRIPTS, WORK = sys.argv[1], sys.argv[2]
sys.path.insert(0, SCRIPTS)
try:
    import matplotlib

    matplotlib.use("Agg")
    import h5py  # noqa: F401
    import yaml  # noqa: F401
except ImportError as e:
    print(f"SKIP: {e} (install python3-matplotlib python3-h5py python3-yaml)")
    sys.exit(77)

from demcal_plots import check_page, figures, readers, report  # noqa: E402

FIDELITY_CSV = """# synthetic fidelity study for the test: reference level high, invented numbers
# git: 0123456789ab
# seeds: 1 2
level,setting,wall_s,err_q_f_pct,err_phi_deg,pareto
ci,default,2.0,8.0,1.5,1
fast,default,9.0,4.0,0.8,1
fast,I 1e-3,20.0,4.5,0.9,0
standard,default,80.0,1.0,0.2,1
"""


class ConeMatch(unittest.TestCase):
    # Reference: DESIGN.md section 6, "Check: phi 40.2 deg, c 0.009 MPa gives alpha 0.316,
    # k 0.010 MPa (group A); 38.4 deg, 0.088 MPa gives 0.302, 0.100 MPa (group B)".
    def test_design_check_values(self):
        for phi, c, alpha, k in ((40.2, 9e3, 0.316, 10e3), (38.4, 88e3, 0.302, 100e3)):
            a, kk = figures.dp_from_mc(math.radians(phi), c)
            # One unit of the last printed digit: DESIGN.md prints 0.3165 as 0.316 (truncated).
            self.assertAlmostEqual(a, alpha, delta=0.001)
            self.assertAlmostEqual(kk, k, delta=1000)

    def test_inverse(self):
        phi, c = figures.mc_from_dp(*figures.dp_from_mc(math.radians(39.1), 114e3))
        self.assertAlmostEqual(math.degrees(phi), 39.1, places=9)
        self.assertAlmostEqual(c, 114e3, places=6)


class Units(unittest.TestCase):
    def test_quantities(self):
        self.assertEqual(readers.quantity("0.114 MPa"), (114e3, "pressure"))
        self.assertAlmostEqual(readers.quantity("39.1 deg")[0], math.radians(39.1))
        self.assertEqual(readers.quantity(0.5), (0.5, ""))
        with self.assertRaises(ValueError):
            readers.quantity("3 furlongs")


class FidelityChart(unittest.TestCase):
    def setUp(self):
        self.dir = os.path.join(WORK, "fidelity")
        shutil.rmtree(self.dir, ignore_errors=True)
        os.makedirs(self.dir)
        with open(os.path.join(self.dir, "fidelity.csv"), "w") as f:
            f.write(FIDELITY_CSV)

    def test_page_and_chart(self):
        index, md = report.build(self.dir)
        self.assertEqual(check_page.check(index), [])
        out = os.path.dirname(index)
        for ext in ("png", "svg"):
            self.assertTrue(os.path.getsize(os.path.join(out, f"fidelity.{ext}")) > 1000)
        with open(md) as f:
            text = f.read()
        self.assertIn("fidelity.png", text)
        self.assertIn("| standard | default | 80 | 1 | 0.2 | 1 |", text)
        with open(os.path.join(out, "fidelity.svg")) as f:
            self.assertIn("0123456789ab", f.read())  # the caption line names the revision

    def test_missing_column_is_an_error(self):
        rows = readers.read_csv(os.path.join(self.dir, "fidelity.csv"))
        del rows["pareto"]
        with self.assertRaises(ValueError):
            figures.fidelity_chart(rows, "caption")


SENSITIVITY_MD = """# mini: influence of micro-parameters on beta and xi (paper Table 4)

Command: `sensitivity --study mini.yaml --out x` (demcal sensitivity 0.1.0 (git abc123def456, Release))

Fidelity ci, sigma_3 = 0.8 MPa, unload-reload cycles on, seeds 1 2; 4 distinct runs (0 failed).

| quantity | parameter | values | ours | R | paper | |
|---|---|---|---|---|---|---|
| beta (deg) | Friction coefficient (mu) | 0.5, 0.3 | High | 6.1 | Medium | DIFFER |
"""
SENSITIVITY_CSV = """eta_f,beta_deg_mean_0.5,beta_deg_sd_0.5,xi_mean_0.5,xi_sd_0.5,beta_deg_mean_0.3,beta_deg_sd_0.3,xi_mean_0.3,xi_sd_0.3
0.3,60,1,0.001,0.0001,55,1,0.002,0.0001
0.6,80,1,0.004,0.0002,70,1,0.006,0.0002
0.9,110,2,0.02,0.001,95,2,0.03,0.001
"""


class SensitivityPage(unittest.TestCase):
    """The page of a sensitivity output directory (format of experiments/apps/sensitivity.cpp)."""

    def test_page(self):
        d = os.path.join(WORK, "sensitivity")
        shutil.rmtree(d, ignore_errors=True)
        os.makedirs(d)
        for name, body in (("table4.md", SENSITIVITY_MD), ("fig17_friction.csv", SENSITIVITY_CSV),
                           ("runs.csv", "sweep,value_si,seed,ok\n0,0.5,1,1\n")):
            with open(os.path.join(d, name), "w") as f:
                f.write(body)
        self.assertEqual(report.kind_of(d), "sensitivity")
        index, md = report.build(d)
        self.assertEqual(check_page.check(index), [])
        with open(md) as f:
            text = f.read()
        self.assertIn("| beta (deg) | Friction coefficient (mu) | 0.5, 0.3 | High | 6.1 |", text)
        self.assertIn("fig17_friction.png", text)


class Checker(unittest.TestCase):
    """The checker must find each kind of breakage, else the browser test could not fail."""

    def setUp(self):
        self.dir = os.path.join(WORK, "checker")
        shutil.rmtree(self.dir, ignore_errors=True)
        os.makedirs(self.dir)
        with open(os.path.join(self.dir, "fidelity.csv"), "w") as f:
            f.write(FIDELITY_CSV)
        self.index, _ = report.build(self.dir)
        self.out = os.path.dirname(self.index)

    def test_good_page(self):
        self.assertEqual(check_page.check(self.index), [])

    def test_missing_image(self):
        os.remove(os.path.join(self.out, "fidelity.png"))
        self.assertTrue(any("broken reference" in p for p in check_page.check(self.index)))

    def test_missing_link_target(self):
        os.remove(os.path.join(self.out, "fidelity.svg"))
        self.assertTrue(any("fidelity.svg" in p for p in check_page.check(self.index)))

    def test_undecodable_png(self):
        with open(os.path.join(self.out, "fidelity.png"), "wb") as f:
            f.write(b"not a png")
        self.assertTrue(any("does not decode" in p for p in check_page.check(self.index)))

    def test_dom_with_fewer_images(self):
        dom = os.path.join(self.out, "dom.html")
        with open(dom, "w") as f:
            f.write("<html><body><p>nothing</p></body></html>")
        self.assertTrue(any("browser" in p for p in check_page.check(self.index, dom)))


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
