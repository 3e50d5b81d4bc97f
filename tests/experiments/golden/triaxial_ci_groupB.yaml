# Golden summary of the regression run in tests/experiments/test_triaxial_golden.cpp:
# weng2013_groupB, fidelity ci, seed 1, sigma_3 0.8 MPa, unload-reload cycles.
# SI units. Regenerate with DEMCAL_REGENERATE_GOLDEN=1 (see the test file header).
build: "gcc 12.2.0, NDEBUG, FMA, AVX2, AVX512F, glibc 2.36, AMD EPYC"
balls: 567
bonds_installed: 1958
steps: 11960
loops: 2
q_f: 3208901.5139946938          # Pa
eps_v_end: -0.12655127254932291
sigma_3_final: 799698.27690227982  # Pa, last shearing sample
G_mean: 730453122.38633418       # Pa, mean over the loops
