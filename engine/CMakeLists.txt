# Particle store, neighbour search, passes, integrator. The only layer with OpenMP pragmas.
add_library(sph_engine STATIC
  particle_store.cpp
  cell_list.cpp
  neighbour_list.cpp
  scene_builder.cpp
  scheme.cpp
  time_step.cpp
  simulation.cpp
  diagnostics.cpp
  halo_exchange.cpp
)
target_include_directories(sph_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sph_engine PUBLIC sph_kernels Eigen3::Eigen OpenMP::OpenMP_CXX sph_domain PRIVATE fmt::fmt)

# The communicator and the cell decomposition (issue 20), a library of their own so that MPI's
# compile flags reach communicator.cpp, the one file that includes mpi.h, and nothing else.
add_library(sph_domain STATIC communicator.cpp decomposition.cpp)
target_include_directories(sph_domain PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sph_domain PUBLIC sph_kernels Eigen3::Eigen)
if(SPH_MPI)
  target_link_libraries(sph_domain PRIVATE MPI::MPI_CXX)
  set_source_files_properties(communicator.cpp PROPERTIES COMPILE_DEFINITIONS SPH_WITH_MPI)
endif()
