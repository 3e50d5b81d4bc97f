# Parameter spaces, targets, the objective, Ceres and NLopt drivers, the calibrate program.
add_library(demcal_calibrate
  src/best_point_run.cpp
  src/calibration.cpp
  src/calibration_config.cpp
  src/ceres_stage.cpp
  src/dem_model.cpp
  src/evaluation_log.cpp
  src/fake_model.cpp
  src/jacobian.cpp
  src/macro_model.cpp
  src/model_codec.cpp
  src/nlopt_stage.cpp
  src/objective.cpp
  src/parameter_space.cpp
  src/report.cpp
  src/residuals.cpp
  src/target.cpp
)
target_include_directories(demcal_calibrate PUBLIC include)
# GCC 12 reports -Wmaybe-uninitialized inside its own AVX-512 intrinsics (avx512fintrin.h)
# when Eigen's eigen-solver is compiled with -march=native: a known false positive, not ours.
set_source_files_properties(src/calibration.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
target_link_libraries(demcal_calibrate PUBLIC demcal_experiments demcal_ensemble Ceres::ceres NLopt::nlopt
                      PRIVATE Eigen3::Eigen demcal_warnings)
target_compile_definitions(demcal_calibrate PRIVATE
                           DEMCAL_CAL_CONFIG_DIR="${CMAKE_SOURCE_DIR}/configs")

add_executable(calibrate apps/calibrate.cpp)
target_link_libraries(calibrate PRIVATE demcal_calibrate demcal_warnings)
