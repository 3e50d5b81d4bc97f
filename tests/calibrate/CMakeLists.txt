# tests for calibrate: unit tests of each file and fake-model calibrations (label unit); the
# DEM calibration check is label `calibration`.
demcal_add_test(NAME test_calibrate
  SOURCES
    test_parameter_space.cpp
    test_target.cpp
    test_calibration_config.cpp
    test_objective.cpp
    test_twin_experiment.cpp
  LIBS demcal_calibrate)
