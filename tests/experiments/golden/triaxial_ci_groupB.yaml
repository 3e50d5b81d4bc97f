# Golden summary of the regression run in tests/experiments/test_triaxial_golden.cpp:
# weng2013_groupB, fidelity ci, seed 1, sigma_3 0.8 MPa, unload-reload cycles.
# SI units. Regenerate with DEMCAL_REGENERATE_GOLDEN=1 (see the test file header).
build: "gcc 12.2.0, NDEBUG, FMA, AVX2, AVX512F, glibc 2.36, AMD EPYC"
balls: 567
bonds_installed: 1945
steps: 11865
loops: 2
q_f: 3015293.1325280992          # Pa
eps_v_end: -0.11641583308422793
sigma_3_final: 799607.9341989978  # Pa, last shearing sample
G_mean: 697564307.06544375       # Pa, mean over the loops
