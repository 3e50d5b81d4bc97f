# The DEM engine: Eigen + OpenMP only; knows nothing of YAML, HDF5 or triaxial tests.
add_library(demcal_core_dem
  src/balance.cpp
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
# No fused multiply-adds in the time stepping: the vectorised kernel and the scalar reference
# kernel (slot_force) must round alike, and a fused product in one place and not another
# (inlining decides) would break that. Without contraction results are bitwise equal between
# the kernels, at any thread count, and between -march=native and portable builds.
set_source_files_properties(src/world.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# Under the sanitizers world.cpp is built without AddressSanitizer's use-after-scope check
# (every other check stays on, and every other file keeps it). With it, GCC 12 at -O1 spends
# most of the compile in bitmap work over the contact kernel's many stack temporaries: 192 s
# for this file with the kernel kept out of line, minutes unfinished with it inlined. Without
# it: 79 s inlined, and the sanitizer tests run 3-6x faster (the kernel inlined, as in
# release; session 15, clean clone, 2 cores: the three longest 176, 138 and 96 s before, 31,
# 36 and 21 s after). The kernel's stack temporaries are SIMD values of one call, never
# referenced outside their scope.
if(DEMCAL_SANITIZE)
  set_property(SOURCE src/world.cpp APPEND PROPERTY COMPILE_OPTIONS
               -fno-sanitize-address-use-after-scope)
endif()
