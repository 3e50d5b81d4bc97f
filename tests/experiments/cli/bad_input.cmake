# cli_bad_input: bad input to triaxial, dem and analyze (and dem_bench when given) ends with the
# documented exit code (docs/exit_codes.md) and a message naming the field, the value and what
# is allowed. Each case stops before any DEM run, so the script takes about a second.
#   cmake -DTRIAXIAL=... -DDEM=... -DANALYZE=... [-DDEM_BENCH=...] -DSOURCE_DIR=... -DWORK_DIR=...
#         -P bad_input.cmake
foreach(var TRIAXIAL DEM ANALYZE SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "bad_input.cmake: -D${var}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
# A regular file as the parent of an output directory: unwritable for every user, root included.
file(WRITE "${WORK_DIR}/a_file" "x")
set(scene "${SOURCE_DIR}/configs/scenes/weng2013_groupB.yaml")
set(failures "")

include("${CMAKE_CURRENT_LIST_DIR}/../../cli_expect.cmake")

expect(triaxial_missing_scene 2 MATCHES "scene file not found: ${WORK_DIR}/none.yaml"
       COMMAND "${TRIAXIAL}" --scene "${WORK_DIR}/none.yaml")
expect(triaxial_bad_values 2
       MATCHES "2 problems in" "materials\\.ball_ball\\.friction: must be >= 0, got -1"
               "numerics\\.local_damping: must be in \\[0, 0\\.99\\], got 1\\.5"
       COMMAND "${TRIAXIAL}" --scene "${scene}" --set materials.ball_ball.friction=-1
               --set numerics.local_damping=1.5)
expect(triaxial_unknown_fidelity 2
       MATCHES "specimen\\.fidelity: must be one of \"ci\", \"calib\", \"fast\", \"standard\", \"high\", \"full\", got \"ultra\""
       COMMAND "${TRIAXIAL}" --scene "${scene}" --fidelity ultra)
expect(triaxial_usage 2 MATCHES "--confining: must be > 0, got -1 MPa" "usage: triaxial"
       COMMAND "${TRIAXIAL}" --scene "${scene}" --confining "-1 MPa")
expect(triaxial_unwritable_out 3
       MATCHES "cannot create directory \"${WORK_DIR}/a_file/tx\": Not a directory"
       COMMAND "${TRIAXIAL}" --scene "${scene}" --out "${WORK_DIR}/a_file/tx")

file(WRITE "${WORK_DIR}/bad_dem.yaml" "name: bad
contacts:
  ball_ball: {model: linear, effective_modulus: 100 MPa, friction: -0.5}
bodies:
  - {position: [\"0 m\", \"0 m\", \"0 m\"], radius: 1 cm, density: 2500 kg/m3}
stages:
  - {steps: 0}
")
expect(dem_bad_scene 2
       MATCHES "2 problems in ${WORK_DIR}/bad_dem.yaml"
               "contacts\\.ball_ball\\.friction: must be >= 0, got -0\\.5"
               "stages\\[0\\]\\.steps: must be in \\[1, 1e\\+12\\], got 0"
       COMMAND "${DEM}" run "${WORK_DIR}/bad_dem.yaml")
expect(dem_missing_scene 2 MATCHES "cannot open config file \"${WORK_DIR}/none.yaml\""
       COMMAND "${DEM}" run "${WORK_DIR}/none.yaml")
expect(dem_unwritable_out 3 MATCHES "cannot create directory \"${WORK_DIR}/a_file/d\""
       COMMAND "${DEM}" run "${SOURCE_DIR}/configs/scenes/verification/two_sphere_impact.yaml"
               --out "${WORK_DIR}/a_file/d")

expect(analyze_unwritable_out 3 MATCHES "cannot create directory \"${WORK_DIR}/a_file/an\""
       COMMAND "${ANALYZE}" "${WORK_DIR}/none.h5" --out "${WORK_DIR}/a_file/an")
expect(analyze_missing_input 2 MATCHES "none\\.h5"
       COMMAND "${ANALYZE}" "${WORK_DIR}/none.h5")

if(DEFINED DEM_BENCH)
  expect(dem_bench_not_a_number 2 MATCHES "--reps: expected a number, got \"many\""
         COMMAND "${DEM_BENCH}" --reps many)
  expect(dem_bench_missing_pack 2 MATCHES "cannot open packing file ${WORK_DIR}/none.txt"
         COMMAND "${DEM_BENCH}" --pack "${WORK_DIR}/none.txt" --threads 1 --reps 1)
  expect(dem_bench_unwritable_csv 3 MATCHES "cannot create directory \"${WORK_DIR}/a_file/x\": Not a directory"
         COMMAND "${DEM_BENCH}" --quick --csv "${WORK_DIR}/a_file/x/b.csv")
endif()

if(failures)
  message(FATAL_ERROR "bad input cases that failed:${failures}")
endif()
