# calibrate_bad_input: bad input to `calibrate` ends with the documented exit code
# (docs/exit_codes.md) and a message naming the field, the value and what is allowed. No case
# reaches an optimizer, so the script takes about a second.
#   cmake -DCALIBRATE=... -DSOURCE_DIR=... -DWORK_DIR=... -P bad_input.cmake
foreach(var CALIBRATE SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "bad_input.cmake: -D${var}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
file(WRITE "${WORK_DIR}/a_file" "x")
set(ci "${SOURCE_DIR}/configs/calibrations/ci.yaml")
set(failures "")

include("${CMAKE_CURRENT_LIST_DIR}/../../cli_expect.cmake")

expect(unknown_target 2
       MATCHES "unknown target \"weng2013_groupC\" \\(known targets: weng2013_groupA, weng2013_groupB\\)"
       COMMAND "${CALIBRATE}" --target weng2013_groupC)
expect(missing_config 2 MATCHES "cannot open config file \"${WORK_DIR}/none.yaml\""
       COMMAND "${CALIBRATE}" --config "${WORK_DIR}/none.yaml" --target weng2013_groupB)
expect(unknown_fidelity 2
       MATCHES "--fidelity: \"ultra\" is not allowed \\(allowed: ci, calib, fast, standard, high, full\\)"
       COMMAND "${CALIBRATE}" --config "${ci}" --target weng2013_groupB --fidelity ultra)
expect(bad_budget 2 MATCHES "--budget: expected an integer >= 1, got \"0\""
       COMMAND "${CALIBRATE}" --config "${ci}" --target weng2013_groupB --budget 0)

file(WRITE "${WORK_DIR}/bad.yaml" "name: bad
scene: scenes/weng2013_groupB.yaml
target: weng2013_groupB
fidelity: ci
seeds: [1]
parameters:
  - {path: materials.ball_ball.friction, lower: -0.2, upper: 1.0, start: 0.5}
  - {path: materials.ball_ball.bond.effective_modulus, lower: 5 MPa, upper: 0.05 MPa, start: 1 MPa}
optimizer: {method: ceres, fd_step: 0.5}
")
expect(bad_config 2
       MATCHES "2 problems in ${WORK_DIR}/bad.yaml"
               "parameters\\[1\\]\\.upper: must be above lower \\(5 MPa\\), got 50 kPa"
               "optimizer\\.fd_step: must be in \\[1e-06, 0\\.25\\], got 0\\.5"
       COMMAND "${CALIBRATE}" --config "${WORK_DIR}/bad.yaml" --target weng2013_groupB)
file(WRITE "${WORK_DIR}/bad_bound.yaml" "name: bad
scene: scenes/weng2013_groupB.yaml
target: weng2013_groupB
seeds: [1]
parameters:
  - {path: materials.ball_ball.friction, lower: -0.2, upper: 1.0, start: 0.5}
")
expect(bound_refused_by_scene 2
       MATCHES "parameters\\[0\\]\\.lower: the scene refuses this value: materials\\.ball_ball\\.friction: must be >= 0, got -0\\.2"
       COMMAND "${CALIBRATE}" --config "${WORK_DIR}/bad_bound.yaml" --target weng2013_groupB)
expect(unwritable_out 3 MATCHES "cannot create directory \"${WORK_DIR}/a_file/run\": Not a directory"
       COMMAND "${CALIBRATE}" --config "${ci}" --target weng2013_groupB --model fake
               --out "${WORK_DIR}/a_file/run")

if(failures)
  message(FATAL_ERROR "bad input cases that failed:${failures}")
endif()
