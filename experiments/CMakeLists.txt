# Laboratory protocols on the engine (triaxial CTC), the macro analysis, studies.
add_library(demcal_experiments
  src/contact_law_config.cpp
  src/gravel_clump.cpp
  src/fidelity/study.cpp
  src/fidelity/tally.cpp
  src/sensitivity/influence.cpp
  src/sensitivity/morris.cpp
  src/sensitivity/study.cpp
  src/scene.cpp
  src/specimen.cpp
  src/specimen_file.cpp
  src/triaxial.cpp
  src/triaxial_jobs.cpp
  src/triaxial_output.cpp
  src/analysis/analyze.cpp
  src/analysis/elastic_moduli.cpp
  src/analysis/envelope.cpp
  src/analysis/failure_point.cpp
  src/analysis/linear_fit.cpp
  src/analysis/loading_path.cpp
  src/analysis/plastic_flow.cpp
  src/analysis/strain_window_filter.cpp
  src/analysis/stress_strain.cpp
  src/analysis/triaxial_series_io.cpp
)
target_include_directories(demcal_experiments PUBLIC include)
target_link_libraries(demcal_experiments PUBLIC demcal_core_dem demcal_io demcal_ensemble PRIVATE demcal_warnings)
target_compile_definitions(demcal_experiments PRIVATE DEMCAL_SOURCE_CONFIG_DIR="${CMAKE_SOURCE_DIR}/configs")

add_executable(triaxial apps/triaxial.cpp)
target_link_libraries(triaxial PRIVATE demcal_experiments demcal_warnings)

add_executable(report apps/report.cpp)
target_link_libraries(report PRIVATE demcal_io demcal_warnings)

add_executable(analyze apps/analyze.cpp)
target_link_libraries(analyze PRIVATE demcal_experiments demcal_warnings)

target_sources(demcal_experiments PRIVATE src/dem_scene.cpp)
add_executable(dem apps/dem.cpp)
target_link_libraries(dem PRIVATE demcal_experiments demcal_warnings)

add_executable(sensitivity apps/sensitivity.cpp)
target_link_libraries(sensitivity PRIVATE demcal_experiments demcal_warnings)
