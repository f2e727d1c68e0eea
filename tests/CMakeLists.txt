include(GoogleTest)

# One GoogleTest executable per tests/unit/test_*.cpp (each test well under a second or two).
file(GLOB SPH_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
foreach(src IN LISTS SPH_UNIT_TESTS)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE sph_io GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit ENVIRONMENT OMP_WAIT_POLICY=passive)
endforeach()

# The neighbour list's portable (scalar) encode and decode, which an AVX-512 machine never takes:
# the same tests, with the list and what it needs compiled without the vector paths.
add_executable(test_neighbour_list_scalar unit/test_neighbour_list.cpp ${PROJECT_SOURCE_DIR}/engine/neighbour_list.cpp
               ${PROJECT_SOURCE_DIR}/engine/cell_list.cpp ${PROJECT_SOURCE_DIR}/engine/particle_store.cpp)
target_include_directories(test_neighbour_list_scalar PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_neighbour_list_scalar PRIVATE sph_kernels Eigen3::Eigen OpenMP::OpenMP_CXX fmt::fmt GTest::gtest_main)
target_compile_definitions(test_neighbour_list_scalar PRIVATE SPH_SCALAR_LIST_CHECK)
gtest_discover_tests(test_neighbour_list_scalar DISCOVERY_TIMEOUT 60 TEST_SUFFIX .scalar
                     PROPERTIES LABELS unit ENVIRONMENT OMP_WAIT_POLICY=passive)

# The communicator (tests/mpi/): as a unit test the single process, which calls no MPI; with
# MPI built in, also the whole executable under mpirun on 2 and 3 ranks (label mpi, a few seconds).
# As root (CI) mpirun needs --allow-run-as-root; --oversubscribe lets 3 ranks share 2 cores.
# The same for the halo exchange (tests/mpi/test_halo_exchange.cpp): each rank runs the whole dam
# break and its own domain of it; a second or two a run.
add_executable(test_communicator mpi/test_communicator.cpp)
target_link_libraries(test_communicator PRIVATE sph_domain GTest::gtest)
add_executable(test_halo_exchange mpi/test_halo_exchange.cpp)
target_link_libraries(test_halo_exchange PRIVATE sph_engine GTest::gtest)
target_compile_definitions(test_halo_exchange PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
foreach(name IN ITEMS communicator halo_exchange)
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit ENVIRONMENT OMP_WAIT_POLICY=passive)
  if(SPH_MPI)
    foreach(ranks IN ITEMS 2 3)
      add_test(NAME mpi_${name}_np${ranks}
               COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${ranks}
                       $<TARGET_FILE:test_${name}> --mpi)
      set_tests_properties(mpi_${name}_np${ranks} PROPERTIES LABELS mpi TIMEOUT 60 PROCESSORS ${ranks}
                           ENVIRONMENT "OMPI_MCA_rmaps_base_oversubscribe=1;OMP_NUM_THREADS=1")
    endforeach()
  endif()
endforeach()
# A particle moved beyond its rank's neighbours needs a rank that is not next to rank 0: 4 ranks.
if(SPH_MPI)
  add_test(NAME mpi_halo_exchange_too_far_np4
           COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 4
                   $<TARGET_FILE:test_halo_exchange> --mpi --gtest_filter=*TooFar*)
  set_tests_properties(mpi_halo_exchange_too_far_np4 PROPERTIES LABELS mpi TIMEOUT 60 PROCESSORS 2
                       ENVIRONMENT "OMPI_MCA_rmaps_base_oversubscribe=1;OMP_NUM_THREADS=1"
                       SKIP_REGULAR_EXPRESSION "SKIPPED \\]")
endif()

# The writer test reads frames back through VTK itself.
target_link_libraries(test_vtu_writer PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOXMLParser)
target_link_libraries(test_field_table PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)

add_subdirectory(validation)

add_test(NAME cli_end_to_end COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/end_to_end.sh
         $<TARGET_FILE:sph> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_end_to_end PROPERTIES LABELS validation TIMEOUT 300 ENVIRONMENT OMP_WAIT_POLICY=passive)

# ParaView renders of a small drop run (scripts/setup.sh installs ParaView and unpacks
# python3-paraview; scripts/pvbatch renders offscreen under Xvfb). About 5 s each.
set(SPH_PARAVIEW_RUN ${CMAKE_CURRENT_BINARY_DIR}/paraview/run)
add_test(NAME paraview_small_run
         COMMAND sph run ${PROJECT_SOURCE_DIR}/cases/drop_impact.toml --set numerics.spacing=0.001
                 --set time.end=0.06 --out ${SPH_PARAVIEW_RUN} --force --quiet)
set_tests_properties(paraview_small_run PROPERTIES FIXTURES_SETUP paraview_run LABELS paraview
                     ENVIRONMENT OMP_WAIT_POLICY=passive TIMEOUT 120)
foreach(mode IN ITEMS frame contours blank refuse)
  add_test(NAME paraview_render_${mode}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paraview/render.sh ${mode} ${PROJECT_SOURCE_DIR}
                   ${SPH_PARAVIEW_RUN} ${CMAKE_CURRENT_BINARY_DIR}/paraview/${mode})
  set_tests_properties(paraview_render_${mode} PROPERTIES FIXTURES_REQUIRED paraview_run LABELS paraview
                       TIMEOUT 180)
endforeach()
# An Oldroyd-B drop (1 mm, Wi = 0.01) to T = 3: the normal-stress figure too.
set(SPH_PARAVIEW_RUN_POLYMER ${CMAKE_CURRENT_BINARY_DIR}/paraview/run_polymer)
add_test(NAME paraview_small_run_polymer
         COMMAND sph run ${PROJECT_SOURCE_DIR}/cases/drop_impact.toml --set numerics.spacing=0.001
                 --set time.end=0.06 --set physics.viscosity=0.4 --set physics.polymer_viscosity=3.6
                 --set physics.relaxation_time=0.0002 --out ${SPH_PARAVIEW_RUN_POLYMER} --force --quiet)
set_tests_properties(paraview_small_run_polymer PROPERTIES FIXTURES_SETUP paraview_run_polymer LABELS paraview
                     ENVIRONMENT OMP_WAIT_POLICY=passive TIMEOUT 120)
add_test(NAME paraview_render_polymer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paraview/render.sh polymer ${PROJECT_SOURCE_DIR}
                 ${SPH_PARAVIEW_RUN_POLYMER} ${CMAKE_CURRENT_BINARY_DIR}/paraview/polymer)
set_tests_properties(paraview_render_polymer PROPERTIES FIXTURES_REQUIRED paraview_run_polymer LABELS paraview
                     TIMEOUT 180)
# The same for a coarse 3D drop (dx = 2 mm, D/10, 515 fluid particles) to T = 3: the perspective
# view and the midplane contour plots through scripts/figures.
set(SPH_PARAVIEW_RUN_3D ${CMAKE_CURRENT_BINARY_DIR}/paraview/run_3d)
add_test(NAME paraview_small_run_3d
         COMMAND sph run ${PROJECT_SOURCE_DIR}/cases/drop_impact_3d.toml --set numerics.spacing=2e-3
                 --set time.end=0.06 --out ${SPH_PARAVIEW_RUN_3D} --force --quiet)
set_tests_properties(paraview_small_run_3d PROPERTIES FIXTURES_SETUP paraview_run_3d LABELS paraview
                     ENVIRONMENT OMP_WAIT_POLICY=passive TIMEOUT 120)
foreach(mode IN ITEMS frame3d blank3d)
  add_test(NAME paraview_render_${mode}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paraview/render.sh ${mode} ${PROJECT_SOURCE_DIR}
                   ${SPH_PARAVIEW_RUN_3D} ${CMAKE_CURRENT_BINARY_DIR}/paraview/${mode})
  set_tests_properties(paraview_render_${mode} PROPERTIES FIXTURES_REQUIRED paraview_run_3d LABELS paraview
                       TIMEOUT 300)
endforeach()
# The contour figures interpolate with VTK's SPH kernels: they must be the engine's (W(r), support).
add_executable(kernel_table paraview/kernel_table.cpp)
target_link_libraries(kernel_table PRIVATE sph_kernels)
add_test(NAME paraview_kernel_match
         COMMAND sh -c "\"$1\" > \"$2\" && bash \"$3/scripts/pvbatch\" \"$3/tests/paraview/kernel_match.py\" \"$2\""
                 kernel_match $<TARGET_FILE:kernel_table> ${CMAKE_CURRENT_BINARY_DIR}/kernel_table.txt
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(paraview_kernel_match PROPERTIES LABELS paraview TIMEOUT 120)
# Checkpoint/restart and signals through the command line (tests/cli/restart.sh).
add_executable(compare_checkpoints cli/compare_checkpoints.cpp)
target_link_libraries(compare_checkpoints PRIVATE sph_io)
add_test(NAME cli_restart COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/restart.sh
         $<TARGET_FILE:sph> $<TARGET_FILE:compare_checkpoints> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_restart PROPERTIES LABELS validation TIMEOUT 120 ENVIRONMENT OMP_WAIT_POLICY=passive)
add_test(NAME cli_health COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/health.sh $<TARGET_FILE:sph> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_health PROPERTIES LABELS validation TIMEOUT 120 ENVIRONMENT OMP_WAIT_POLICY=passive)
add_test(NAME cli_bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.sh $<TARGET_FILE:sph> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_bad_input PROPERTIES LABELS validation TIMEOUT 120 ENVIRONMENT OMP_WAIT_POLICY=passive)
add_test(NAME cli_omp_waiting COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/omp_waiting.sh $<TARGET_FILE:sph> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_omp_waiting PROPERTIES LABELS validation TIMEOUT 120)
