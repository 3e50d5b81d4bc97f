# The executor behind the ensembles (serial, threads, MPI ranks). Depends on no other demcal
# library, so the experiments' studies and the calibrator both run their job lists through it.
add_library(demcal_ensemble src/executor.cpp)
target_include_directories(demcal_ensemble PUBLIC include)
find_package(Threads REQUIRED)
target_link_libraries(demcal_ensemble PUBLIC Threads::Threads PRIVATE demcal_warnings)
if(DEMCAL_MPI)
  target_sources(demcal_ensemble PRIVATE src/mpi_executor.cpp)
  # PRIVATE: no other target sees mpi.h, so the rest of the build is the same with or without MPI.
  target_link_libraries(demcal_ensemble PRIVATE MPI::MPI_C)
  # The C API only: mpi.h would otherwise pull in the deprecated C++ bindings (libmpi_cxx).
  target_compile_definitions(demcal_ensemble PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
else()
  target_sources(demcal_ensemble PRIVATE src/no_mpi.cpp)
endif()
