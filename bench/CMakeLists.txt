# Benchmark programs: dem_bench (the engine on the peers' scene) and its smoke test;
# ensemble_bench (the executor on a mini-ensemble of triaxial tests); stability_map and
# fidelity_study (reports/stability, the fidelity study of issue 7).
# bench/peers/run_peers.sh drives dem_bench side by side with LAMMPS and LIGGGHTS.
add_executable(dem_bench dem_bench.cpp bench_scene.cpp)
target_link_libraries(dem_bench PRIVATE demcal_core_dem demcal_io demcal_warnings)
target_compile_features(dem_bench PRIVATE cxx_std_20)
target_compile_definitions(dem_bench PRIVATE
  DEMCAL_BENCH_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# ensemble_bench: a mini-ensemble of ci triaxial tests through the executor (serial, threads,
# or under mpirun); prints wall time, work per rank and a checksum of the results.
add_executable(ensemble_bench ensemble_bench.cpp)
target_link_libraries(ensemble_bench PRIVATE demcal_experiments demcal_warnings)
target_compile_definitions(ensemble_bench PRIVATE DEMCAL_BENCH_CONFIG_DIR="${CMAKE_SOURCE_DIR}/configs")

# specimen_bench: the step on a specimen kept by `triaxial --save-specimen` (the full level's
# 197k balls), with the cell's walls, laws and bonds.
add_executable(specimen_bench specimen_bench.cpp)
target_link_libraries(specimen_bench PRIVATE demcal_experiments demcal_warnings)

# The root enables testing after this directory is added; enable it here so the smoke test
# is registered (ctest -L bench). It checks only that a --quick run exits 0.
if(DEMCAL_BUILD_TESTS)
  enable_testing()
  add_test(NAME bench_smoke COMMAND dem_bench --quick)
  set_tests_properties(bench_smoke PROPERTIES LABELS bench TIMEOUT 120)
endif()

# stability_map: the stability map of reports/stability (see its --help).
add_executable(stability_map stability_map.cpp)
target_link_libraries(stability_map PRIVATE demcal_experiments demcal_core_dem demcal_io demcal_warnings)
target_compile_features(stability_map PRIVATE cxx_std_20)
if(DEMCAL_BUILD_TESTS)
  # Reruns a slice of the committed map and fails if a point it calls stable is not.
  add_test(NAME stability_map_slice
    COMMAND stability_map --check ${CMAKE_CURRENT_SOURCE_DIR}/../reports/stability/stability_map.csv)
  set_tests_properties(stability_map_slice PROPERTIES LABELS unit TIMEOUT 120
    ENVIRONMENT OMP_NUM_THREADS=1)
endif()

# fidelity_study: run time against error of the fidelity levels and numerical settings
# (configs/studies/fidelity.yaml; issue 7). Its study file and arithmetic are in
# experiments/ (demcal/exp/fidelity/), unit-tested by tests/experiments/test_fidelity.cpp.
add_executable(fidelity_study fidelity_study.cpp)
target_link_libraries(fidelity_study PRIVATE demcal_experiments demcal_core_dem demcal_io demcal_warnings)
target_compile_features(fidelity_study PRIVATE cxx_std_20)

# core_handoff: one cache line's trip between two cores (what the 2-thread step pays per line
# it hands over; reports/bench/profile.md, session 17).
add_executable(core_handoff core_handoff.cpp)
find_package(Threads REQUIRED)
target_link_libraries(core_handoff PRIVATE Threads::Threads demcal_warnings)
target_compile_features(core_handoff PRIVATE cxx_std_20)

# log_bench: the cost of the calibration log's per-evaluation atomic rewrite (issue 9).
if(TARGET demcal_calibrate)
  add_executable(log_bench log_bench.cpp)
  target_link_libraries(log_bench PRIVATE demcal_calibrate demcal_warnings)
endif()

