"""demcal_plots: the figures and the HTML/Markdown reports of demcal run directories.

Reads what the C++ programs write (triaxial results.h5, analyze's analysis.h5, calibrate's
log.h5 + summary.yaml, the fidelity-study CSV) and draws with matplotlib; it computes no
physics of its own beyond unit conversion and the Mohr-Coulomb <-> Drucker-Prager cone match
(DESIGN.md section 6) needed to draw a target's envelope.

Entry point: ``python3 -m demcal_plots report RUN_DIR`` (see __main__.py); the C++ ``report``
program and the automatic report of ``triaxial`` and ``calibrate`` call exactly that.
Run with the system python (Debian python3-matplotlib, python3-h5py, python3-yaml).
"""
