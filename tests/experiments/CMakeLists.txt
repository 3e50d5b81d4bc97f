# tests for experiments
demcal_add_test(NAME test_analysis
  SOURCES
    test_analysis_elastic_moduli.cpp
    test_analysis_envelope.cpp
    test_analysis_failure_point.cpp
    test_analysis_linear_fit.cpp
    test_analysis_plastic_flow.cpp
    test_analysis_series_io.cpp
    test_analysis_stress_strain.cpp
  LIBS demcal_experiments)
