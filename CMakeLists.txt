# demcal: DEM triaxial calibration toolkit. Targets: demcal_core_dem <- demcal_io <-
# demcal_experiments <- demcal_calibrate; the link graph enforces that direction.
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
option(DEMCAL_NATIVE "Tune for the build machine (-march=native)" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Ceres REQUIRED)
find_package(NLopt REQUIRED)

add_library(demcal_warnings INTERFACE)
target_compile_options(demcal_warnings INTERFACE -Wall -Wextra -Wno-unknown-pragmas)
if(DEMCAL_SANITIZE)
  target_compile_options(demcal_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(demcal_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(DEMCAL_NATIVE AND CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(demcal_warnings INTERFACE -march=native)
endif()

# Provenance: git revision, build type and compiler, baked into demcal_provenance.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE DEMCAL_GIT_REV OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT DEMCAL_GIT_REV)
  set(DEMCAL_GIT_REV "unknown")
endif()

add_subdirectory(core_dem)
add_subdirectory(io)
add_subdirectory(experiments)
add_subdirectory(calibrate)
if(DEMCAL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(DEMCAL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
