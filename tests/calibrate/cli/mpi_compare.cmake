# The same calibrate command run serially and under mpirun must give the same log and the
# same summary (issue 10). Run by CTest as
#   cmake -DCALIBRATE=... -DCOMPARE=... -DMPIRUN="mpirun|--oversubscribe|-np|2" -DWORK=...
#         -DARGS="--config|FILE|..." -P mpi_compare.cmake
# (lists with "|"). The serial run uses the thread executor with OMP_NUM_THREADS as the test
# sets it; the logs are compared by compare_logs (all but the wall-clock columns), the
# summaries line by line without the lines that carry times or the --out directory.
string(REPLACE "|" ";" mpirun "${MPIRUN}")
string(REPLACE "|" ";" args "${ARGS}")
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
foreach(run serial mpi)
  set(launcher "")
  if(run STREQUAL "mpi")
    set(launcher ${mpirun})
  endif()
  string(TIMESTAMP t0 "%s")
  execute_process(COMMAND ${launcher} "${CALIBRATE}" ${args} --out "${WORK}/${run}" --no-report
                  OUTPUT_FILE "${WORK}/${run}.out" ERROR_FILE "${WORK}/${run}.err"
                  RESULT_VARIABLE rc)
  string(TIMESTAMP t1 "%s")
  math(EXPR dt "${t1} - ${t0}")
  file(READ "${WORK}/${run}.out" out)
  string(REGEX MATCHALL "(executor|rank [0-9]+):[^\n]*" lines "${out}")
  message(STATUS "${run}: exit ${rc}, ${dt} s; ${lines}")
  if(NOT rc EQUAL 0)
    file(READ "${WORK}/${run}.err" err)
    message(FATAL_ERROR "${run} calibrate failed (${rc}):\n${out}\n${err}")
  endif()
endforeach()
string(FIND "${out}" "executor: mpi, 2 rank(s)" found)
if(found EQUAL -1)
  message(FATAL_ERROR "the mpirun run did not use the MPI executor with 2 ranks:\n${out}")
endif()
execute_process(COMMAND "${COMPARE}" "${WORK}/serial/log.h5" "${WORK}/mpi/log.h5"
                RESULT_VARIABLE rc OUTPUT_VARIABLE cmp)
message(STATUS "${cmp}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the MPI log differs from the serial log")
endif()
foreach(run serial mpi)
  file(STRINGS "${WORK}/${run}/summary.yaml" lines_${run})
  list(FILTER lines_${run} EXCLUDE REGEX "wall|seconds|command|${WORK}")
endforeach()
if(NOT lines_serial STREQUAL lines_mpi)
  message(FATAL_ERROR "summary.yaml differs between the serial and the MPI run")
endif()
