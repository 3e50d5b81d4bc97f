# Golden summary of the regression run in tests/experiments/test_triaxial_golden.cpp:
# weng2013_groupB, fidelity ci, seed 1, sigma_3 0.8 MPa, unload-reload cycles.
# SI units. Regenerate with DEMCAL_REGENERATE_GOLDEN=1 (see the test file header).
build: "gcc 12.2.0, NDEBUG, FMA, AVX2, AVX512F, glibc 2.36, AMD EPYC"
balls: 567
bonds_installed: 1800
steps: 12110
loops: 2
q_f: 1839397.2723731019          # Pa
eps_v_end: -0.048312760467267651
sigma_3_final: 800543.22051802371  # Pa, last shearing sample
G_mean: 181905470.83892563       # Pa, mean over the loops
