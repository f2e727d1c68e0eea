# Header-only pure math: smoothing kernels and the equation of state.
add_library(sph_kernels INTERFACE)
target_include_directories(sph_kernels INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(sph_kernels INTERFACE Eigen3::Eigen)
