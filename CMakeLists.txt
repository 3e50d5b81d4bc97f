# demcal: DEM triaxial calibration toolkit. Targets: demcal_core_dem <- demcal_io <-
# demcal_experiments <- demcal_calibrate; the link graph enforces that direction. The
# executor demcal_ensemble depends on none of them; experiments and calibrate use it.
cmake_minimum_required(VERSION 3.25)
project(demcal VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DEMCAL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DEMCAL_BUILD_BENCH "Build the benchmark programs" ON)
option(DEMCAL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(DEMCAL_BUILD_CALIBRATE "Build the calibrate layer (off: engine and experiments only)" ON)
option(DEMCAL_NATIVE "Tune for the build machine (-march=native)" ON)
option(DEMCAL_BUILD_FUZZ "Build the libFuzzer target fuzz/ (needs clang; instruments everything)"
       OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Ceres REQUIRED)
find_package(NLopt REQUIRED)
# MPI (OpenMPI: Debian libopenmpi-dev) spreads ensembles over ranks; without it the ensembles
# run on threads and everything else is the same.
find_package(MPI COMPONENTS C QUIET)
option(DEMCAL_MPI "Build the MPI backend of the ensemble executor (default: on when MPI is found)"
       ${MPI_C_FOUND})
if(DEMCAL_MPI AND NOT MPI_C_FOUND)
  message(FATAL_ERROR "DEMCAL_MPI is ON but no MPI was found (Debian: libopenmpi-dev)")
endif()
message(STATUS "demcal: MPI backend ${DEMCAL_MPI}")

add_library(demcal_warnings INTERFACE)
target_compile_options(demcal_warnings INTERFACE -Wall -Wextra -Wno-unknown-pragmas)
# No code reads errno after a math call or traps on floating-point exceptions; without these
# the compiler keeps std::sqrt's branch to the errno-setting call and will not vectorise the
# contact kernel's square roots and divisions. Values are the same (IEEE, correctly rounded).
target_compile_options(demcal_warnings INTERFACE -fno-math-errno -fno-trapping-math)
if(DEMCAL_SANITIZE)
  target_compile_options(demcal_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(demcal_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(DEMCAL_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DEMCAL_BUILD_FUZZ needs clang (libFuzzer): use the `fuzz` preset")
  endif()
  target_compile_options(demcal_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                   -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(demcal_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(DEMCAL_NATIVE AND CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(demcal_warnings INTERFACE -march=native)
endif()

# Provenance: the build type and compiler are configured into io's build_info.hpp; the git
# revision is read at build time (io/git_revision.cmake).

add_subdirectory(core_dem)
add_subdirectory(io)
add_subdirectory(ensemble)
add_subdirectory(experiments)
if(DEMCAL_BUILD_CALIBRATE)
  add_subdirectory(calibrate)
endif()
if(DEMCAL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(DEMCAL_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
if(DEMCAL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
