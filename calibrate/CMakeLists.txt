# Parameter spaces, targets, the objective, Ceres and NLopt drivers, the calibrate program.
# The DEM model needs the triaxial protocol of demcal_experiments; until that library carries
# it, a stub that says so is built instead (the fake model and all tests work either way).
get_target_property(_demcal_exp_sources demcal_experiments SOURCES)
if("src/triaxial.cpp" IN_LIST _demcal_exp_sources)
  set(_demcal_dem_model src/dem_model.cpp)
else()
  set(_demcal_dem_model src/dem_model_unavailable.cpp)
endif()

add_library(demcal_calibrate
  src/calibration.cpp
  src/calibration_config.cpp
  src/ceres_stage.cpp
  ${_demcal_dem_model}
  src/evaluation_log.cpp
  src/fake_model.cpp
  src/jacobian.cpp
  src/macro_model.cpp
  src/nlopt_stage.cpp
  src/objective.cpp
  src/parameter_space.cpp
  src/report.cpp
  src/residuals.cpp
  src/target.cpp
)
target_include_directories(demcal_calibrate PUBLIC include)
target_link_libraries(demcal_calibrate PUBLIC demcal_experiments Ceres::ceres NLopt::nlopt
                      PRIVATE Eigen3::Eigen demcal_warnings)
target_compile_definitions(demcal_calibrate PRIVATE
                           DEMCAL_CAL_CONFIG_DIR="${CMAKE_SOURCE_DIR}/configs")

add_executable(calibrate apps/calibrate.cpp)
target_link_libraries(calibrate PRIVATE demcal_calibrate demcal_warnings)
