# dem_run_examples: runs every verification scene shipped for `dem run` and checks that each
# exits 0 and writes dem.h5 and the CSV series it asks for.
#   cmake -DDEM=... -DSOURCE_DIR=... -DWORK_DIR=... -P dem_run_examples.cmake
foreach(var DEM SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "dem_run_examples.cmake: -D${var}=... is required")
  endif()
endforeach()

file(REMOVE_RECURSE "${WORK_DIR}")
set(scenes two_sphere_impact sphere_sliding_on_plane)
foreach(scene ${scenes})
  set(out "${WORK_DIR}/${scene}")
  execute_process(
    COMMAND "${DEM}" run "${SOURCE_DIR}/configs/scenes/verification/${scene}.yaml" --out "${out}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  message("${stdout}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "dem run ${scene} exited with ${rc}\n${stderr}")
  endif()
  foreach(f dem.h5 bodies.csv energies.csv)
    if(NOT EXISTS "${out}/${f}")
      message(FATAL_ERROR "dem run ${scene} wrote no ${out}/${f}")
    endif()
  endforeach()
endforeach()

# A scene with a mistake must exit 2 and name the key.
file(WRITE "${WORK_DIR}/bad.yaml" "name: bad\ncontacts:\n  ball_ball: {model: linear, effective_modulus: 100, friction: 0}\nbodies: []\nstages: [{steps: 1}]\n")
execute_process(COMMAND "${DEM}" run "${WORK_DIR}/bad.yaml" RESULT_VARIABLE rc OUTPUT_QUIET
                ERROR_VARIABLE stderr)
if(NOT rc EQUAL 2 OR NOT stderr MATCHES "contacts.ball_ball.effective_modulus")
  message(FATAL_ERROR "dem run on a bad scene: exit ${rc}, message \"${stderr}\"")
endif()
