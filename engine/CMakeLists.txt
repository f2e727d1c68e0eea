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
)
target_include_directories(sph_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sph_engine PUBLIC sph_kernels Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE fmt::fmt)
