# sensitivity_cli: the two-run study configs/studies/table4_mini.yaml end to end: both runs
# finish and are logged, a rerun resumes from the log without running anything, the log with
# a torn last line (an interrupted write) is still read, the report files exist, and a study
# with a bad value fails with exit 2 naming its YAML path.
#   cmake -DSENSITIVITY=... -DSOURCE_DIR=... -DWORK_DIR=... -P sensitivity_cli.cmake
foreach(var SENSITIVITY SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "sensitivity_cli.cmake: -D${var}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(study "${SOURCE_DIR}/configs/studies/table4_mini.yaml")

execute_process(COMMAND "${SENSITIVITY}" --study "${study}" --out "${WORK_DIR}/out" --no-report
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sensitivity exited with ${rc}\n${err}")
endif()
file(STRINGS "${WORK_DIR}/out/runs.log" lines)
list(LENGTH lines n)
if(NOT n EQUAL 2)
  message(FATAL_ERROR "runs.log has ${n} lines, expected 2")
endif()
foreach(f table4.md runs.csv fig17_friction.csv)
  if(NOT EXISTS "${WORK_DIR}/out/${f}")
    message(FATAL_ERROR "sensitivity wrote no ${f}")
  endif()
endforeach()
if(NOT out MATCHES "\\[2/2\\]")
  message(FATAL_ERROR "no progress line for the second run")
endif()

# A torn line at the end of the log is skipped; the two records are reused.
file(APPEND "${WORK_DIR}/out/runs.log" "run\tfidelity=ci|torn")
execute_process(COMMAND "${SENSITIVITY}" --study "${study}" --out "${WORK_DIR}/out" --no-report
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "2 already in .* 0 to run")
  message(FATAL_ERROR "resume: exit ${rc}\n${out}\n${err}")
endif()

# Bad input: exit 2 and the YAML path of the problem.
file(READ "${study}" text)
string(REPLACE "\"0.3\"" "\"fast\"" text "${text}")
string(REPLACE "scene: ../scenes/" "scene: ${SOURCE_DIR}/configs/scenes/" text "${text}")
file(WRITE "${WORK_DIR}/bad.yaml" "${text}")
execute_process(COMMAND "${SENSITIVITY}" --study "${WORK_DIR}/bad.yaml" --out "${WORK_DIR}/bad"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "sweeps\\[0\\]\\.values\\[1\\]")
  message(FATAL_ERROR "bad study: exit ${rc}, message \"${err}\"")
endif()
