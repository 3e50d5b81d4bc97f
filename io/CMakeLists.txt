# The io layer: YAML with units and validation, HDF5 series/tables/attributes, provenance.
# Used by experiments and calibrate; never by core_dem.
configure_file(src/build_info.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/demcal/io/build_info.hpp @ONLY)
# The git revision is read at build time, not when CMake configures (a build after a commit
# used to report the configure-time revision).
set(DEMCAL_GIT_REV_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/git_revision.cpp)
add_custom_target(demcal_git_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${DEMCAL_GIT_REV_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_revision.cmake
  BYPRODUCTS ${DEMCAL_GIT_REV_CPP}
  VERBATIM)
add_library(demcal_io
  ${DEMCAL_GIT_REV_CPP}
  src/atomic_file.cpp
  src/config_node.cpp
  src/csv.cpp
  src/diagnostics.cpp
  src/hdf5_file.cpp
  src/provenance.cpp
  src/range.cpp
  src/report_runner.cpp
  src/table.cpp
  src/units.cpp
  src/yaml_path.cpp
)
add_dependencies(demcal_io demcal_git_revision)
target_include_directories(demcal_io PUBLIC include ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(demcal_io PUBLIC yaml-cpp hdf5::hdf5 PRIVATE demcal_warnings)
target_compile_features(demcal_io PUBLIC cxx_std_20)
target_compile_definitions(demcal_io PRIVATE DEMCAL_YAML_CPP_VERSION="${yaml-cpp_VERSION}"
                                             DEMCAL_SCRIPTS_DIR="${CMAKE_SOURCE_DIR}/scripts")
