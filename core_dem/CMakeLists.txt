# The DEM engine: Eigen + OpenMP only; knows nothing of YAML, HDF5 or triaxial tests.
add_library(demcal_core_dem
  src/ball_contacts.cpp
  src/bodies.cpp
  src/guards.cpp
  src/neighbor_search.cpp
  src/world.cpp
  src/world_clumps.cpp
  src/world_reorder.cpp
  src/clumps.cpp
)
target_include_directories(demcal_core_dem PUBLIC include)
target_link_libraries(demcal_core_dem PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE demcal_warnings)
# No fused multiply-adds in the time stepping: the one-thread path adds each contact's moment
# straight onto its bodies, where the compiler could fuse a product into the sum, while the
# threaded path rounds it into the slot first. Without contraction both round the same, so
# results are bitwise equal at any thread count, and equal between -march=native and
# portable builds.
set_source_files_properties(src/world.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
