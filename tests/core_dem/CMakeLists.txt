# Engine tests: analytic contact answers, brute-force oracles, determinism.
demcal_add_test(NAME test_core_dem
  SOURCES test_linear_contact.cpp test_parallel_bond.cpp test_neighbor_search.cpp
          test_assembly.cpp test_overlap_guard.cpp test_guards.cpp test_shear_rotation.cpp
          test_density_scaling.cpp test_reorder.cpp test_ball_contacts.cpp test_balance.cpp
  LIBS demcal_core_dem)
# The lane-form test compares bits with the scalar form, as world.cpp is built: no fused
# multiply-adds.
set_source_files_properties(test_shear_rotation.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# Rigid clumps: union mass properties, free flight, resting contact, collisions.
demcal_add_test(NAME test_clumps SOURCES test_clumps.cpp LIBS demcal_core_dem)
