# Parameter spaces, targets, the objective, Ceres and NLopt drivers, the calibrate program.
add_library(demcal_calibrate
  src/placeholder.cpp
)
target_include_directories(demcal_calibrate PUBLIC include)
target_link_libraries(demcal_calibrate PUBLIC demcal_experiments Ceres::ceres NLopt::nlopt PRIVATE demcal_warnings)
