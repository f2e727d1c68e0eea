# Google Benchmarks: build/sph_bench. Run with OMP_WAIT_POLICY=passive; filter by name, e.g.
#   ./build/sph_bench --benchmark_filter='BM_Momentum.*/2d/N:100000'
# (the full set, every size up to 1e6 in 2D and 3D, takes several minutes).
add_executable(sph_bench bm_neighbours.cpp bm_passes.cpp bm_step.cpp bm_sync.cpp bm_io.cpp)
target_link_libraries(sph_bench PRIVATE sph_io benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(sph_bench PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # BM_Step_Drop3D reads its case
set_target_properties(sph_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
