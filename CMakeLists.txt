cmake_minimum_required(VERSION 3.25)
project(sph LANGUAGES C CXX)  # C: VTK's HDF5 find module needs it

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

# The "fuzz" preset: only the libFuzzer target for the case parser (clang; bench/fuzz_case_parser.sh).
# toml++ is compiled header-only into it, so the parser itself is instrumented too.
option(SPH_FUZZ "Build only the case-parser fuzz target (clang, libFuzzer + ASan + UBSan)" OFF)
if(SPH_FUZZ)
  find_package(fmt REQUIRED)
  # float-cast-overflow stays recoverable so tests/fuzz/ubsan.supp can name the one known case.
  # -fno-sanitize=unreachable: toml++ 3.3.0 (Debian 12) reaches TOML_UNREACHABLE in
  # is_non_ascii_horizontal_whitespace on some non-ASCII input (reproducer:
  # tests/fuzz/toml_unreachable.input; the release sph rejects that file with a syntax error);
  # a fatal check that cannot be suppressed by name, so it is left out to let the fuzzer go on.
  set(sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
      -fsanitize-recover=float-cast-overflow -fno-sanitize=unreachable -fno-omit-frame-pointer)
  add_executable(fuzz_case_parser tests/fuzz/fuzz_case_parser.cpp io/case_file.cpp io/case_override.cpp
                 io/case_schema.cpp io/toml_table_reader.cpp io/value_text.cpp)
  target_include_directories(fuzz_case_parser PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(fuzz_case_parser PRIVATE TOML_HEADER_ONLY=1)
  target_compile_options(fuzz_case_parser PRIVATE ${sanitizers} -g)
  target_link_options(fuzz_case_parser PRIVATE ${sanitizers})
  target_link_libraries(fuzz_case_parser PRIVATE fmt::fmt)
  return()
endif()
option(SPH_NATIVE "Tune for this machine's CPU (-march=native)" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(GTest 1.12 REQUIRED)
find_package(benchmark 1.7 REQUIRED)
# MPI (issue 20; Debian's libopenmpi-dev): on by default where it is found. The communicator
# (engine/communicator.cpp) is the one source that uses it; SPH_MPI=OFF builds without MPI, and
# the communicator is then the single process.
if(NOT DEFINED SPH_MPI OR SPH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
option(SPH_MPI "Build with MPI (the communicator and the mpi tests)" ${MPI_CXX_FOUND})
if(SPH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "SPH_MPI=ON but no MPI was found (Debian: libopenmpi-dev openmpi-bin)")
endif()

# -ffp-contract=off: the same arithmetic in every instantiation. Otherwise GCC fuses
# multiply-adds differently in a pass with and without a term, and "term off" no longer equals
# "coefficient zero" bit for bit (measured cost on the drop step: none within noise).
# -fno-math-errno: sqrt never sets errno (nothing reads it), so it is one instruction and the
# pair loops' SIMD lanes can take it; the values are the same correctly rounded square roots.
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-math-errno)
if(SPH_NATIVE)
  add_compile_options(-march=native)
endif()

add_subdirectory(kernels)
add_subdirectory(engine)
add_subdirectory(io)
add_subdirectory(bench)

enable_testing()
add_subdirectory(tests)
