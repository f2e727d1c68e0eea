# Physics checks (seconds to a minute each): run scenes and compare against analytic values.
file(GLOB SPH_VALIDATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src IN LISTS SPH_VALIDATION_TESTS)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE sph_io GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS validation TIMEOUT 300 ENVIRONMENT OMP_WAIT_POLICY=passive)
endforeach()
