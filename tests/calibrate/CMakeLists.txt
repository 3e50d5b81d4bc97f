# tests for calibrate: unit tests of each file and fake-model calibrations (label unit); the
# DEM calibration check is label `calibration`.
demcal_add_test(NAME test_calibrate
  SOURCES
    test_parameter_space.cpp
    test_target.cpp
    test_calibration_config.cpp
    test_objective.cpp
    test_twin_experiment.cpp
  LIBS demcal_calibrate)

# calibrate_bad_input: exit codes and messages of `calibrate` on bad input (no optimizer runs).
add_test(NAME calibrate_bad_input
         COMMAND ${CMAKE_COMMAND} -DCALIBRATE=$<TARGET_FILE:calibrate> -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/calibrate_bad_input
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.cmake)
set_tests_properties(calibrate_bad_input PROPERTIES LABELS unit TIMEOUT 120)

# calibration_kill_resume: SIGKILL at seeded moments, restart, compare with an uninterrupted
# run (tests/calibrate/cli/kill_resume.sh; the fake model with a delay stands in for the DEM).
add_executable(calibration_log_check cli/log_check.cpp)
target_link_libraries(calibration_log_check PRIVATE demcal_calibrate demcal_warnings)
add_test(NAME calibration_kill_resume
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/kill_resume.sh $<TARGET_FILE:calibrate>
                 $<TARGET_FILE:calibration_log_check> ${CMAKE_CURRENT_SOURCE_DIR}/cli/kill_resume.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/kill_resume 20261213 8)
set_tests_properties(calibration_kill_resume PROPERTIES LABELS unit TIMEOUT 120)

# calibration_stale_log: a log.h5 is resumed only by the build and inputs that wrote it; any
# other is moved to log.old-K.h5 and the run starts afresh (tests/calibrate/cli/stale_log.sh).
add_test(NAME calibration_stale_log
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/stale_log.sh $<TARGET_FILE:calibrate>
                 ${CMAKE_CURRENT_SOURCE_DIR}/cli/kill_resume.yaml ${CMAKE_CURRENT_BINARY_DIR}/stale_log)
set_tests_properties(calibration_stale_log PROPERTIES LABELS unit TIMEOUT 120 SKIP_RETURN_CODE 77)

# The CI calibration check on the DEM (DESIGN.md §8, issue 6): ci fidelity, from 3 deg and
# 30 kPa away, must end within 1.0 deg and 0.02 MPa of the group-B envelope.
# It starts from an empty run directory each time: a leftover log would be resumed and the
# check would pass without running the DEM.
add_test(NAME calibration_ci_weng2013_groupB
         COMMAND sh -c "rm -rf '${CMAKE_BINARY_DIR}/runs/calibration_ci' && '$<TARGET_FILE:calibrate>' --config '${CMAKE_SOURCE_DIR}/configs/calibrations/ci.yaml' --target weng2013_groupB --out '${CMAKE_BINARY_DIR}/runs/calibration_ci' --check --no-report")
set_tests_properties(calibration_ci_weng2013_groupB PROPERTIES LABELS calibration TIMEOUT 900)

# The DEM twin experiment (issue 6): target by `triaxial --emit-target` from known parameters,
# calibration from 30 % away, both recovered within 5 %.
add_test(NAME calibration_twin_dem
         COMMAND ${CMAKE_COMMAND} -DTRIAXIAL=$<TARGET_FILE:triaxial> -DCALIBRATE=$<TARGET_FILE:calibrate>
                 -DSOURCE=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_BINARY_DIR}/runs/twin_dem
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/twin_dem.cmake)
set_tests_properties(calibration_twin_dem PROPERTIES LABELS calibration TIMEOUT 900)

# compare_logs: two calibration logs equal bit for bit but for wall-clock columns.
add_executable(compare_logs cli/compare_logs.cpp)
target_link_libraries(compare_logs PRIVATE demcal_io demcal_warnings)

# MPI (issue 10): the same calibration serially and under `mpirun -np 2` gives the same log
# and summary. The fake model runs a whole multi-stage calibration in milliseconds (many
# batches through the ranks); mpi_mini.yaml runs about 10 ci DEM tests on two specimens.
if(DEMCAL_MPI)
  string(REPLACE ";" "|" mpirun_bar "${DEMCAL_MPIRUN}")
  foreach(case "fake;--target|weng2013_groupB|--model|fake"
               "dem;--config|${CMAKE_CURRENT_SOURCE_DIR}/cli/mpi_mini.yaml|--target|${CMAKE_CURRENT_SOURCE_DIR}/cli/mpi_mini_target.yaml")
    list(GET case 0 name)
    list(GET case 1 args)
    add_test(NAME calibration_mpi_np2_${name}
             COMMAND ${CMAKE_COMMAND} -DCALIBRATE=$<TARGET_FILE:calibrate>
                     -DCOMPARE=$<TARGET_FILE:compare_logs> "-DMPIRUN=${mpirun_bar}"
                     -DWORK=${CMAKE_BINARY_DIR}/runs/mpi_${name} "-DARGS=${args}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/mpi_compare.cmake)
    set_tests_properties(calibration_mpi_np2_${name} PROPERTIES LABELS mpi TIMEOUT 300
                         ENVIRONMENT "${DEMCAL_MPIRUN_ENV}")
  endforeach()
endif()
