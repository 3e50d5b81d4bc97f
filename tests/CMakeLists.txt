# One helper adds a GoogleTest executable and registers its tests with CTest.
# demcal_add_test(NAME name SOURCES a.cpp b.cpp LIBS lib... [LABELS l...])
function(demcal_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main demcal_warnings)
  target_compile_definitions(${T_NAME} PRIVATE DEMCAL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  # Passive OpenMP waits: ctest -j2 runs two tests at once, and two multi-thread tests side by
  # side on 2 cores with libgomp's spinning waits each took 90-96 s instead of under 2 s
  # (Assembly.BitwiseIdentical*, session 25's clean-clone CI).
  gtest_discover_tests(${T_NAME} PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT OMP_WAIT_POLICY=passive
                       DISCOVERY_TIMEOUT 60)
endfunction()

# The MPI tests run 2 ranks on whatever cores there are (--oversubscribe), also as root in
# CI containers (OpenMPI refuses root unless these two variables say it is meant).
if(DEMCAL_MPI)
  set(DEMCAL_MPIRUN ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2)
  set(DEMCAL_MPIRUN_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
endif()

add_subdirectory(core_dem)
add_subdirectory(io)
add_subdirectory(ensemble)
add_subdirectory(experiments)
if(DEMCAL_BUILD_CALIBRATE)
  add_subdirectory(calibrate)
  add_subdirectory(reports)  # the browser test runs calibrate too
endif()
