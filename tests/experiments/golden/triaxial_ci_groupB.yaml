# Golden summary of the regression run in tests/experiments/test_triaxial_golden.cpp:
# weng2013_groupB, fidelity ci, seed 1, sigma_3 0.8 MPa, unload-reload cycles.
# SI units. Regenerate with DEMCAL_REGENERATE_GOLDEN=1 (see the test file header).
build: "gcc 12.2.0, NDEBUG, FMA, AVX2, AVX512F, glibc 2.36, AMD EPYC"
balls: 567
bonds_installed: 1960
steps: 18446
loops: 2
q_f: 2926358.6480999319          # Pa
eps_v_end: -0.10854171839151067
sigma_3_final: 800058.63209708757  # Pa, last shearing sample
G_mean: 96710856.605874091       # Pa, mean over the loops
