# The io layer: YAML with units and validation, HDF5 series/tables/attributes, provenance.
# Used by experiments and calibrate; never by core_dem.
configure_file(src/build_info.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/demcal/io/build_info.hpp @ONLY)
add_library(demcal_io
  src/placeholder.cpp
)
target_include_directories(demcal_io PUBLIC include ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(demcal_io PUBLIC yaml-cpp hdf5::hdf5 PRIVATE demcal_warnings)
