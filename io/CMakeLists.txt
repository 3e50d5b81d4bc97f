# The io layer: YAML with units and validation, HDF5 series/tables/attributes, provenance.
# Used by experiments and calibrate; never by core_dem.
configure_file(src/build_info.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/demcal/io/build_info.hpp @ONLY)
add_library(demcal_io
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
target_include_directories(demcal_io PUBLIC include ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(demcal_io PUBLIC yaml-cpp hdf5::hdf5 PRIVATE demcal_warnings)
target_compile_features(demcal_io PUBLIC cxx_std_20)
target_compile_definitions(demcal_io PRIVATE DEMCAL_YAML_CPP_VERSION="${yaml-cpp_VERSION}"
                                             DEMCAL_SCRIPTS_DIR="${CMAKE_SOURCE_DIR}/scripts")
