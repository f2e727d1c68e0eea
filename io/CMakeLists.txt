# Case files, output writers and the command-line application.
add_library(sph_io STATIC
  case_file.cpp
  case_override.cpp
  case_schema.cpp
  toml_table_reader.cpp
  value_text.cpp
  atomic_file.cpp
  vtu_writer.cpp
  pvd_series.cpp
  timeseries.cpp
  checkpoint.cpp
)
target_link_libraries(sph_io PUBLIC sph_engine tomlplusplus::tomlplusplus fmt::fmt
                      PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
vtk_module_autoinit(TARGETS sph_io MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)

add_executable(sph cli/main.cpp cli/mpi_launch.cpp cli/omp_waiting.cpp cli/run_case.cpp cli/stop_signal.cpp)
target_link_libraries(sph PRIVATE sph_io CLI11::CLI11)
set_target_properties(sph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
