# Benchmark programs: dem_bench (the engine on the peers' scene) and its smoke test.
# bench/peers/run_peers.sh drives dem_bench side by side with LAMMPS and LIGGGHTS.
add_executable(dem_bench dem_bench.cpp bench_scene.cpp)
target_link_libraries(dem_bench PRIVATE demcal_core_dem demcal_io demcal_warnings)
target_compile_features(dem_bench PRIVATE cxx_std_20)
target_compile_definitions(dem_bench PRIVATE
  DEMCAL_BENCH_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The root enables testing after this directory is added; enable it here so the smoke test
# is registered (ctest -L bench). It checks only that a --quick run exits 0.
if(DEMCAL_BUILD_TESTS)
  enable_testing()
  add_test(NAME bench_smoke COMMAND dem_bench --quick)
  set_tests_properties(bench_smoke PROPERTIES LABELS bench TIMEOUT 120)
endif()
