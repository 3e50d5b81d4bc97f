# Golden summary of the regression run in tests/experiments/test_triaxial_golden.cpp:
# weng2013_groupB, fidelity ci, seed 1, sigma_3 0.8 MPa, unload-reload cycles.
# SI units. Regenerate with DEMCAL_REGENERATE_GOLDEN=1 (see the test file header).
build: "gcc 12.2.0, NDEBUG, FMA, AVX2, AVX512F, glibc 2.36, AMD EPYC"
balls: 567
bonds_installed: 1960
steps: 14944
loops: 2
q_f: 2927730.9352779496          # Pa
eps_v_end: -0.10797974099613705
sigma_3_final: 800905.06458783348  # Pa, last shearing sample
G_mean: 103168616.92542899       # Pa, mean over the loops
