# The DEM engine: Eigen + OpenMP only; knows nothing of YAML, HDF5 or triaxial tests.
add_library(demcal_core_dem
  src/ball_contacts.cpp
  src/bodies.cpp
  src/neighbor_search.cpp
  src/world.cpp
  src/world_clumps.cpp
  src/clumps.cpp
)
target_include_directories(demcal_core_dem PUBLIC include)
target_link_libraries(demcal_core_dem PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE demcal_warnings)
