# DEM twin experiment: a synthetic target from known parameters, then a calibration from 30 %
# away must recover them within 5 %. Run by CTest as
#   cmake -DTRIAXIAL=... -DCALIBRATE=... -DSOURCE=... -DWORK=... -P twin_dem.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(
  COMMAND "${TRIAXIAL}" --scene "${SOURCE}/configs/scenes/weng2013_groupB.yaml"
          --set specimen.generation_friction=0.01 --stop-after-peak --quiet
          --emit-target "${WORK}/twin_groupB.yaml"
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "triaxial --emit-target failed (${rc})")
endif()
execute_process(
  COMMAND "${CALIBRATE}" --config "${SOURCE}/configs/calibrations/twin_ci.yaml"
          --target "${WORK}/twin_groupB.yaml" --out "${WORK}/run" --quiet --no-report
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "calibrate failed (${rc})")
endif()
file(READ "${WORK}/run/summary.yaml" summary)
# Truth: the scene's values (Table 1, group B).
foreach(pair "mu;0.5" "bond_E_star;350000")
  list(GET pair 0 name)
  list(GET pair 1 truth)
  string(REGEX MATCH "name: ${name}, path: [^,]+, value: ([0-9.eE+-]+)" m "${summary}")
  if(NOT m)
    message(FATAL_ERROR "no fitted ${name} in summary.yaml")
  endif()
  set(value "${CMAKE_MATCH_1}")
  execute_process(COMMAND awk "BEGIN { r = ${value} / ${truth}; exit (r > 0.95 && r < 1.05) ? 0 : 1 }"
                  RESULT_VARIABLE bad)
  message(STATUS "${name}: fitted ${value}, truth ${truth}")
  if(NOT bad EQUAL 0)
    message(FATAL_ERROR "${name} not recovered within 5 %: fitted ${value}, truth ${truth}")
  endif()
endforeach()
