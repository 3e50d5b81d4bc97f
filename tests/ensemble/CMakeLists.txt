# Tests of the executor: unit tests of the serial and thread backends, and (with DEMCAL_MPI)
# the MPI backend under mpirun against the serial loop.
demcal_add_test(NAME test_ensemble SOURCES test_executor.cpp LIBS demcal_ensemble)

if(DEMCAL_MPI)
  add_executable(ensemble_mpi_check mpi_check.cpp)
  target_link_libraries(ensemble_mpi_check PRIVATE demcal_ensemble demcal_warnings)
  add_test(NAME ensemble_mpi_np2
           COMMAND ${DEMCAL_MPIRUN} $<TARGET_FILE:ensemble_mpi_check>)
  set_tests_properties(ensemble_mpi_np2 PROPERTIES LABELS mpi TIMEOUT 120
                       ENVIRONMENT "${DEMCAL_MPIRUN_ENV}")
endif()
