# analyze_cli: runs `triaxial` at ci fidelity on two pressures with loops, then `analyze` on its
# results file, and checks both exit 0 and that analysis.h5 and the CSV tables exist.
#   cmake -DTRIAXIAL=... -DANALYZE=... -DSOURCE_DIR=... -DWORK_DIR=... -P analyze_cli.cmake
foreach(var TRIAXIAL ANALYZE SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "analyze_cli.cmake: -D${var}=... is required")
  endif()
endforeach()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

execute_process(
  COMMAND "${TRIAXIAL}" --scene "${SOURCE_DIR}/configs/scenes/weng2013_groupB.yaml"
          --fidelity ci --confining 0.4MPa --confining 1.3MPa --cycles --quiet --no-report
          --out "${WORK_DIR}/tx"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "triaxial exited with ${rc}\n${out}\n${err}")
endif()

execute_process(COMMAND "${ANALYZE}" "${WORK_DIR}/tx/results.h5" --out "${WORK_DIR}/an"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "analyze exited with ${rc}\n${err}")
endif()
foreach(f analysis.h5 failure.csv envelope.csv moduli.csv gp_fit.csv plastic_flow.csv)
  if(NOT EXISTS "${WORK_DIR}/an/${f}")
    message(FATAL_ERROR "analyze wrote no ${WORK_DIR}/an/${f}")
  endif()
endforeach()

# Bad input must give exit code 2 and name the file.
execute_process(COMMAND "${ANALYZE}" "${WORK_DIR}/no_such_file.h5"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "no_such_file.h5")
  message(FATAL_ERROR "analyze on a missing file: exit ${rc}, message \"${err}\"")
endif()
execute_process(COMMAND "${ANALYZE}" "${WORK_DIR}/an/analysis.h5"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "not a demcal triaxial results file")
  message(FATAL_ERROR "analyze on a non-results file: exit ${rc}, message \"${err}\"")
endif()
