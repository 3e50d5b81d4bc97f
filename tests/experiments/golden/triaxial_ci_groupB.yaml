# Golden summary of the regression run in tests/experiments/test_triaxial_golden.cpp:
# weng2013_groupB, fidelity ci, seed 1, sigma_3 0.8 MPa, unload-reload cycles.
# SI units. Regenerate with DEMCAL_REGENERATE_GOLDEN=1 (see the test file header).
build: "gcc 12.2.0, NDEBUG, FMA, AVX2, AVX512F, glibc 2.36, AMD EPYC"
balls: 567
bonds_installed: 1931
steps: 11845
loops: 2
q_f: 3136801.7467001569          # Pa
eps_v_end: -0.125140142178087
sigma_3_final: 799685.19848703349  # Pa, last shearing sample
G_mean: 713666001.34635806       # Pa, mean over the loops
