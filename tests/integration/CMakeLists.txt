# LinuxCNC-style scenario tests: the whole stack headless on the simulated world (plant with
# its default parameter errors and wind), compared against the issue's expected results.
file(GLOB scenario_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(test_source ${scenario_tests})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE m3_session GTest::gtest GTest::gtest_main m3_warnings)
  if(test_name MATCHES "service(_status)?_test$")  # the machine service's own tests
    target_link_libraries(${test_name} PRIVATE m3_machine_service)
  endif()
  target_compile_definitions(${test_name} PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS scenario TIMEOUT 300)
endforeach()
