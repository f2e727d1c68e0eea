# Google Benchmarks: build/sph_bench. Run with OMP_WAIT_POLICY=passive.
add_executable(sph_bench bm_step.cpp)
target_link_libraries(sph_bench PRIVATE sph_engine benchmark::benchmark)
set_target_properties(sph_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
