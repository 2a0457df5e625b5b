# The console's 3D view. The builder's tests need no display; the render test runs a real window
# under Xvfb with Mesa's software OpenGL (DESIGN §5); the fallback test runs where there is no
# OpenGL at all (QT_QPA_PLATFORM=offscreen).
add_executable(scene_builder_test scene_builder_test.cpp)
target_link_libraries(scene_builder_test PRIVATE m3_ui_scene_model GTest::gtest GTest::gtest_main m3_warnings)
target_compile_definitions(scene_builder_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(scene_builder_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ui)

set(M3_TEST_ARTEFACTS ${CMAKE_BINARY_DIR}/test-artefacts)
file(MAKE_DIRECTORY ${M3_TEST_ARTEFACTS})

find_program(XVFB_RUN xvfb-run)
add_executable(scene_view_render_test scene_view_render_test.cpp)
target_link_libraries(scene_view_render_test PRIVATE m3_ui_scene GTest::gtest m3_warnings)
target_compile_definitions(scene_view_render_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                         M3_ARTEFACT_DIR="${M3_TEST_ARTEFACTS}")
if(XVFB_RUN)
  add_test(NAME scene_view_render_xvfb
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:scene_view_render_test>)
  set_tests_properties(scene_view_render_xvfb PROPERTIES LABELS ui TIMEOUT 120
                       ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1;QT_QPA_PLATFORM=xcb")
endif()

add_executable(scene_view_fallback_test scene_view_fallback_test.cpp)
target_link_libraries(scene_view_fallback_test PRIVATE m3_ui_scene GTest::gtest m3_warnings)
target_compile_definitions(scene_view_fallback_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME scene_view_fallback_offscreen COMMAND scene_view_fallback_test)
set_tests_properties(scene_view_fallback_offscreen PROPERTIES LABELS ui TIMEOUT 60
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DISPLAY=")

# The console on the simulated machine, clicked through offscreen (the 3D view falls back: no
# OpenGL there). Real time: each test brings a machine up as an operator would.
find_package(Qt6 REQUIRED COMPONENTS Test Widgets)
add_executable(console_state_test console_state_test.cpp)
target_link_libraries(console_state_test PRIVATE m3_console Qt6::Test GTest::gtest m3_warnings)
target_compile_definitions(console_state_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(console_state_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS ui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# The whole console under Xvfb (software OpenGL): the screenshot with the 3D view, as a test
# artefact; and m3-console's own --screenshot as people and the README use it.
add_executable(console_screenshot_test console_screenshot_test.cpp)
target_link_libraries(console_screenshot_test PRIVATE m3_console Qt6::Test GTest::gtest m3_warnings)
target_compile_definitions(console_screenshot_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                          M3_ARTEFACT_DIR="${M3_TEST_ARTEFACTS}")
if(XVFB_RUN)
  add_test(NAME console_screenshot_xvfb
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:console_screenshot_test>)
  set_tests_properties(console_screenshot_xvfb PROPERTIES LABELS ui TIMEOUT 180
                       ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1;QT_QPA_PLATFORM=xcb")
  add_test(NAME m3_console_screenshot_cli
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:m3-console>
                   --data ${M3_TEST_ARTEFACTS}/m3-console-cli --utc 2026-12-18T01:00:00Z
                   --screenshot ${M3_TEST_ARTEFACTS}/m3-console-main.png --after 4)
  set_tests_properties(m3_console_screenshot_cli PROPERTIES LABELS ui TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "m3-console-main.png"
                       ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1;QT_QPA_PLATFORM=xcb;XDG_CONFIG_HOME=${M3_TEST_ARTEFACTS}/m3-console-cli-config")
endif()

# The console in English and in Simplified Chinese (offscreen), a screenshot of each.
add_executable(console_language_test console_language_test.cpp)
target_link_libraries(console_language_test PRIVATE m3_console Qt6::Test GTest::gtest m3_warnings)
target_compile_definitions(console_language_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                        M3_ARTEFACT_DIR="${M3_TEST_ARTEFACTS}")
gtest_discover_tests(console_language_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS ui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# The status page: its event log (no display), and the page on a real machine service
# (offscreen).
add_executable(status_event_log_test status_event_log_test.cpp)
target_link_libraries(status_event_log_test PRIVATE m3_ui_status GTest::gtest GTest::gtest_main
                                                    m3_warnings)
gtest_discover_tests(status_event_log_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ui)

add_executable(status_page_test status_page_test.cpp)
target_link_libraries(status_page_test PRIVATE m3_ui_status m3_machine_service GTest::gtest
                                               m3_warnings)
target_compile_definitions(status_page_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                  M3_ARTEFACT_DIR="${M3_TEST_ARTEFACTS}")
add_test(NAME status_page_offscreen COMMAND status_page_test)
set_tests_properties(status_page_offscreen PROPERTIES LABELS ui TIMEOUT 120
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DISPLAY=")
