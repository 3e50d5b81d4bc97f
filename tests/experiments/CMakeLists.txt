# tests for experiments
demcal_add_test(NAME test_analysis
  SOURCES
    test_analysis_elastic_moduli.cpp
    test_analysis_envelope.cpp
    test_analysis_failure_point.cpp
    test_analysis_linear_fit.cpp
    test_analysis_plastic_flow.cpp
    test_analysis_series_io.cpp
    test_analysis_stress_strain.cpp
  LIBS demcal_experiments)

# analyze_cli: the triaxial and analyze programs end to end (tests/experiments/cli/).
add_test(NAME analyze_cli
  COMMAND ${CMAKE_COMMAND} -DTRIAXIAL=$<TARGET_FILE:triaxial> -DANALYZE=$<TARGET_FILE:analyze>
          -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/analyze_cli
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/analyze_cli.cmake)
set_tests_properties(analyze_cli PROPERTIES LABELS unit TIMEOUT 300)
demcal_add_test(NAME test_triaxial
  SOURCES
    test_triaxial_golden.cpp
    test_triaxial_protocol.cpp
    test_triaxial_servo.cpp
    test_triaxial_snapshots.cpp
    test_triaxial_specimen.cpp
  LIBS demcal_experiments)

# dem_run_examples: the verification scenes of configs/scenes/verification/ through `dem run`.
add_test(NAME dem_run_examples
  COMMAND ${CMAKE_COMMAND} -DDEM=$<TARGET_FILE:dem> -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/dem_run_examples
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/dem_run_examples.cmake)
set_tests_properties(dem_run_examples PROPERTIES LABELS unit TIMEOUT 300)
# Gravel clumps of the aspect-ratio study (Table 3 shapes).
demcal_add_test(NAME test_gravel_clumps SOURCES test_gravel_clumps.cpp LIBS demcal_experiments)

# sensitivity_cli: a two-run study through `sensitivity`, resuming and bad input.
add_test(NAME sensitivity_cli
  COMMAND ${CMAKE_COMMAND} -DSENSITIVITY=$<TARGET_FILE:sensitivity> -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/sensitivity_cli
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/sensitivity_cli.cmake)
set_tests_properties(sensitivity_cli PROPERTIES LABELS unit TIMEOUT 300)
# The sensitivity study without DEM: executor, log records, influence rule, Morris effects.
demcal_add_test(NAME test_sensitivity SOURCES test_sensitivity.cpp LIBS demcal_experiments)

# Bad input in triaxial scenes, gradings and `dem run` scenes: paths, values, allowed ranges.
demcal_add_test(NAME test_scene_validation
  SOURCES test_scene_validation.cpp
  LIBS demcal_experiments)

# cli_bad_input: exit codes and messages of triaxial, dem, analyze and dem_bench on bad input.
set(_bench_arg "")
if(TARGET dem_bench)
  set(_bench_arg -DDEM_BENCH=$<TARGET_FILE:dem_bench>)
endif()
add_test(NAME cli_bad_input
  COMMAND ${CMAKE_COMMAND} -DTRIAXIAL=$<TARGET_FILE:triaxial> -DDEM=$<TARGET_FILE:dem>
          -DANALYZE=$<TARGET_FILE:analyze> ${_bench_arg} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_bad_input
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.cmake)
set_tests_properties(cli_bad_input PROPERTIES LABELS unit TIMEOUT 120)

# Triaxial tests as executor jobs (issue 10): bitwise the direct run. Two ci runs (~5 s).
demcal_add_test(NAME test_triaxial_jobs SOURCES test_triaxial_jobs.cpp LIBS demcal_experiments)

# sensitivity_mpi_np2 (issue 10): the two-run study serially and under mpirun, same results.
if(DEMCAL_MPI)
  string(REPLACE ";" "|" mpirun_bar "${DEMCAL_MPIRUN}")
  add_test(NAME sensitivity_mpi_np2
    COMMAND ${CMAKE_COMMAND} -DSENSITIVITY=$<TARGET_FILE:sensitivity> "-DMPIRUN=${mpirun_bar}"
            -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/sensitivity_mpi
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/sensitivity_mpi.cmake)
  set_tests_properties(sensitivity_mpi_np2 PROPERTIES LABELS mpi TIMEOUT 300
                       ENVIRONMENT "${DEMCAL_MPIRUN_ENV}")
endif()

# The fidelity study without DEM: study file, runs.csv, means, spreads, errors, Pareto front.
demcal_add_test(NAME test_fidelity SOURCES test_fidelity.cpp LIBS demcal_experiments)
