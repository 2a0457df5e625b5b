# End-to-end tests of m3ctl: runs the real executable and checks its JSON, errors and exit codes.
add_executable(m3ctl_cli_test m3ctl_cli_test.cpp)
target_link_libraries(m3ctl_cli_test PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json m3_warnings)
target_compile_definitions(m3ctl_cli_test PRIVATE M3CTL_PATH="$<TARGET_FILE:m3ctl>"
                                                  M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(m3ctl_cli_test m3ctl)
gtest_discover_tests(m3ctl_cli_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

add_executable(png_plot_test png_plot_test.cpp)
target_link_libraries(png_plot_test PRIVATE m3_plots GTest::gtest GTest::gtest_main m3_warnings)
gtest_discover_tests(png_plot_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app
                     ENVIRONMENT QT_QPA_PLATFORM=offscreen)

# m3ctl simulate's record (issue 8): refusals, locking, planted links, signals, record rate.
add_executable(m3ctl_records_test m3ctl_records_test.cpp)
target_link_libraries(m3ctl_records_test PRIVATE m3_records GTest::gtest GTest::gtest_main
                                                 nlohmann_json::nlohmann_json m3_warnings)
target_compile_definitions(m3ctl_records_test PRIVATE M3CTL_PATH="$<TARGET_FILE:m3ctl>")
add_dependencies(m3ctl_records_test m3ctl)
gtest_discover_tests(m3ctl_records_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app TIMEOUT 180
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# m3ctl's refusals of bad input (the real executable) and the seeded fuzzing of its option
# parsing (in-process through the same m3ctl_commands objects, then the executable).
add_executable(m3ctl_input_test m3ctl_input_test.cpp)
target_link_libraries(m3ctl_input_test PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json m3_warnings)
target_compile_definitions(m3ctl_input_test PRIVATE M3CTL_PATH="$<TARGET_FILE:m3ctl>"
                                                    M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(m3ctl_input_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(m3ctl_input_test m3ctl)
gtest_discover_tests(m3ctl_input_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

add_executable(m3ctl_fuzz_test m3ctl_fuzz_test.cpp)
target_link_libraries(m3ctl_fuzz_test PRIVATE m3ctl_commands GTest::gtest GTest::gtest_main m3_warnings)
target_compile_definitions(m3ctl_fuzz_test PRIVATE M3CTL_PATH="$<TARGET_FILE:m3ctl>"
                                                   M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(m3ctl_fuzz_test m3ctl)
gtest_discover_tests(m3ctl_fuzz_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS app ENVIRONMENT QT_QPA_PLATFORM=offscreen
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# m3ctl sky and m3ctl visibility: JSON shapes and refusals through the real executable.
add_executable(m3ctl_sky_test m3ctl_sky_test.cpp)
target_link_libraries(m3ctl_sky_test PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json m3_warnings)
target_compile_definitions(m3ctl_sky_test PRIVATE M3CTL_PATH="$<TARGET_FILE:m3ctl>")
target_include_directories(m3ctl_sky_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(m3ctl_sky_test m3ctl)
gtest_discover_tests(m3ctl_sky_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# m3ctl observe and m3ctl queue: an observation's record and figures, refusals, the queue's
# edits, runs killed or stopped mid-observation, the queue reordered while a run executes it.
add_executable(m3ctl_observations_test m3ctl_observations_test.cpp)
target_link_libraries(m3ctl_observations_test PRIVATE GTest::gtest GTest::gtest_main
                                                      nlohmann_json::nlohmann_json m3_warnings)
target_compile_definitions(m3ctl_observations_test PRIVATE M3CTL_PATH="$<TARGET_FILE:m3ctl>")
target_include_directories(m3ctl_observations_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(m3ctl_observations_test m3ctl)
# Named m3ctl_observations.<suite>.<test>: `ctest -R m3ctl_observations` runs them.
gtest_discover_tests(m3ctl_observations_test TEST_PREFIX m3ctl_observations. DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS app TIMEOUT 300
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# m3ctl montecarlo: the distribution against the runs' summaries, failures, a stop, refusals.
add_executable(m3ctl_montecarlo_test m3ctl_montecarlo_test.cpp)
target_link_libraries(m3ctl_montecarlo_test PRIVATE GTest::gtest GTest::gtest_main
                                                    nlohmann_json::nlohmann_json m3_warnings)
target_compile_definitions(m3ctl_montecarlo_test PRIVATE M3CTL_PATH="$<TARGET_FILE:m3ctl>"
                                                         M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(m3ctl_montecarlo_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(m3ctl_montecarlo_test m3ctl)
gtest_discover_tests(m3ctl_montecarlo_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app TIMEOUT 300
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# m3ctl calibrate-platform: the configuration it writes, what simulate does with it, refusals.
add_executable(m3ctl_calibrate_platform_test m3ctl_calibrate_platform_test.cpp)
target_link_libraries(m3ctl_calibrate_platform_test PRIVATE m3_config GTest::gtest GTest::gtest_main
                                                            nlohmann_json::nlohmann_json m3_warnings)
target_compile_definitions(m3ctl_calibrate_platform_test PRIVATE M3CTL_PATH="$<TARGET_FILE:m3ctl>"
                                                                 M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(m3ctl_calibrate_platform_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(m3ctl_calibrate_platform_test m3ctl)
gtest_discover_tests(m3ctl_calibrate_platform_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app
                     TIMEOUT 300 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
