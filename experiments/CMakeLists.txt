# Laboratory protocols on the engine (triaxial CTC), the macro analysis, studies.
add_library(demcal_experiments
  src/placeholder.cpp
)
target_include_directories(demcal_experiments PUBLIC include)
target_link_libraries(demcal_experiments PUBLIC demcal_core_dem demcal_io PRIVATE demcal_warnings)
