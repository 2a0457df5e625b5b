# The console's 3D view. The builder's tests need no display; the render test runs a real window
# under Xvfb with Mesa's software OpenGL (DESIGN §5); the fallback test runs where there is no
# OpenGL at all (QT_QPA_PLATFORM=offscreen).
add_executable(scene_builder_test scene_builder_test.cpp)
target_link_libraries(scene_builder_test PRIVATE m3_ui_scene_model GTest::gtest GTest::gtest_main m3_warnings)
target_compile_definitions(scene_builder_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(scene_builder_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ui)

# The main of the Qt tests (a QApplication, offscreen unless the run chose a platform).
find_package(Qt6 REQUIRED COMPONENTS Widgets)
add_library(m3_qt_gtest_main STATIC QtGTestMain.cpp)
target_link_libraries(m3_qt_gtest_main PUBLIC Qt6::Widgets GTest::gtest PRIVATE m3_warnings)

set(M3_TEST_ARTEFACTS ${CMAKE_BINARY_DIR}/test-artefacts)
file(MAKE_DIRECTORY ${M3_TEST_ARTEFACTS})

find_program(XVFB_RUN xvfb-run)
add_executable(scene_view_render_test scene_view_render_test.cpp)
target_link_libraries(scene_view_render_test PRIVATE m3_qt_gtest_main m3_ui_scene GTest::gtest m3_warnings)
target_compile_definitions(scene_view_render_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                         M3_ARTEFACT_DIR="${M3_TEST_ARTEFACTS}")
if(XVFB_RUN)
  add_test(NAME scene_view_render_xvfb
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:scene_view_render_test>)
  set_tests_properties(scene_view_render_xvfb PROPERTIES LABELS ui TIMEOUT 120
                       ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1;QT_QPA_PLATFORM=xcb")
endif()

add_executable(scene_view_fallback_test scene_view_fallback_test.cpp)
target_link_libraries(scene_view_fallback_test PRIVATE m3_qt_gtest_main m3_ui_scene GTest::gtest m3_warnings)
target_compile_definitions(scene_view_fallback_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME scene_view_fallback_offscreen COMMAND scene_view_fallback_test)
set_tests_properties(scene_view_fallback_offscreen PROPERTIES LABELS ui TIMEOUT 60
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DISPLAY=")

# The console on the simulated machine, clicked through offscreen (the 3D view falls back: no
# OpenGL there). Real time: each test brings a machine up as an operator would.
find_package(Qt6 REQUIRED COMPONENTS Test Widgets)
add_executable(console_state_test console_state_test.cpp)
target_link_libraries(console_state_test PRIVATE m3_qt_gtest_main m3_console Qt6::Test GTest::gtest m3_warnings)
target_compile_definitions(console_state_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(console_state_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS ui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# The whole console under Xvfb (software OpenGL): the screenshot with the 3D view, as a test
# artefact; and m3-console's own --screenshot as people and the README use it.
add_executable(console_screenshot_test console_screenshot_test.cpp)
target_link_libraries(console_screenshot_test PRIVATE m3_qt_gtest_main m3_console Qt6::Test GTest::gtest m3_warnings)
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
target_link_libraries(console_language_test PRIVATE m3_qt_gtest_main m3_console Qt6::Test GTest::gtest m3_warnings)
target_compile_definitions(console_language_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                        M3_ARTEFACT_DIR="${M3_TEST_ARTEFACTS}")
gtest_discover_tests(console_language_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS ui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# Replay of a recorded run: a real `m3ctl simulate` run (the executable, as a child process),
# then its record read back; the figures must equal its summary.json.
add_executable(replay_run_test replay_run_test.cpp)
target_link_libraries(replay_run_test PRIVATE m3_ui_replay_model GTest::gtest GTest::gtest_main
                                              nlohmann_json::nlohmann_json m3_warnings)
target_compile_definitions(replay_run_test PRIVATE M3CTL_PATH="$<TARGET_FILE:m3ctl>")
add_dependencies(replay_run_test m3ctl)
gtest_discover_tests(replay_run_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ui TIMEOUT 180)
add_executable(replay_figures_test replay_figures_test.cpp)
target_link_libraries(replay_figures_test PRIVATE m3_ui_replay_model GTest::gtest GTest::gtest_main
                                                  m3_warnings)
gtest_discover_tests(replay_figures_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ui)

# The replay page offscreen (its 3D view is the fallback there) on a real run's record.
add_executable(replay_page_test replay_page_test.cpp)
target_link_libraries(replay_page_test PRIVATE m3_qt_gtest_main m3_ui_replay Qt6::Test GTest::gtest
                                               nlohmann_json::nlohmann_json m3_warnings)
target_compile_definitions(replay_page_test PRIVATE M3CTL_PATH="$<TARGET_FILE:m3ctl>"
                                                   M3_ARTEFACT_DIR="${M3_TEST_ARTEFACTS}")
add_dependencies(replay_page_test m3ctl)
add_test(NAME replay_page_offscreen COMMAND replay_page_test)
set_tests_properties(replay_page_offscreen PROPERTIES LABELS ui TIMEOUT 180
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DISPLAY=")

# The live plots (ui/plots): the store's decimation needs no display.
add_executable(series_decimation_test series_decimation_test.cpp)
target_link_libraries(series_decimation_test PRIVATE m3_ui_plots_store GTest::gtest GTest::gtest_main m3_warnings)
gtest_discover_tests(series_decimation_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ui)

# The live plots page offscreen: window, pause, zoom, CSV and PNG exports, and the measured cost
# of a whole run's appends and redraws (printed).
add_executable(plots_page_test plots_page_test.cpp)
target_link_libraries(plots_page_test PRIVATE m3_qt_gtest_main m3_ui_plots GTest::gtest m3_warnings)
target_compile_definitions(plots_page_test PRIVATE M3_ARTEFACT_DIR="${M3_TEST_ARTEFACTS}")
gtest_discover_tests(plots_page_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS ui TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DISPLAY=")
# The status page: its event log (no display), and the page on a real machine service
# (offscreen).
add_executable(status_event_log_test status_event_log_test.cpp)
target_link_libraries(status_event_log_test PRIVATE m3_ui_status GTest::gtest GTest::gtest_main
                                                    m3_warnings)
gtest_discover_tests(status_event_log_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ui)

add_executable(status_page_test status_page_test.cpp)
target_link_libraries(status_page_test PRIVATE m3_qt_gtest_main m3_ui_status m3_machine_service GTest::gtest
                                               m3_warnings)
target_compile_definitions(status_page_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                  M3_ARTEFACT_DIR="${M3_TEST_ARTEFACTS}")
add_test(NAME status_page_offscreen COMMAND status_page_test)
set_tests_properties(status_page_offscreen PROPERTIES LABELS ui TIMEOUT 120
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DISPLAY=")

# The observations page. Its computations (visibility, path preview, coordinates) need no
# display; the click-through runs the real machine service on the simulators in real time
# (about two and a half minutes: homing, slews, preadjustments, a 25 s track) with the page
# offscreen.
add_executable(observations_compute_test observations_compute_test.cpp)
target_link_libraries(observations_compute_test PRIVATE m3_ui_observations GTest::gtest
                                                        GTest::gtest_main m3_warnings)
target_compile_definitions(observations_compute_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(observations_compute_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ui)

find_package(Qt6 REQUIRED COMPONENTS Test)
add_executable(observations_page_e2e_test observations_page_e2e_test.cpp)
target_link_libraries(observations_page_e2e_test PRIVATE m3_qt_gtest_main m3_ui_observations m3_machine_service
                                                         Qt6::Test GTest::gtest m3_warnings)
target_compile_definitions(observations_page_e2e_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME observations_page_e2e_offscreen COMMAND observations_page_e2e_test)
set_tests_properties(observations_page_e2e_offscreen PROPERTIES LABELS ui TIMEOUT 600
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DISPLAY=")

add_executable(observations_queue_view_test observations_queue_view_test.cpp)
target_link_libraries(observations_queue_view_test PRIVATE m3_qt_gtest_main m3_ui_observations Qt6::Test GTest::gtest
                                                           m3_warnings)
target_compile_definitions(observations_queue_view_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME observations_queue_view_offscreen COMMAND observations_queue_view_test)
set_tests_properties(observations_queue_view_offscreen PROPERTIES LABELS ui TIMEOUT 120
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DISPLAY=")

add_executable(observations_page_test observations_page_test.cpp)
target_link_libraries(observations_page_test PRIVATE m3_qt_gtest_main m3_ui_observations Qt6::Test GTest::gtest
                                                     m3_warnings)
target_compile_definitions(observations_page_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME observations_page_offscreen COMMAND observations_page_test)
set_tests_properties(observations_page_offscreen PROPERTIES LABELS ui TIMEOUT 120
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DISPLAY=")

# The whole console clicked through an observation on the simulators (offscreen, real time:
# about three minutes): bring-up, select, add, run, observing, hold, resume, STOP from tracking
# and from holding.
add_executable(console_observation_test console_observation_test.cpp)
target_link_libraries(console_observation_test PRIVATE m3_qt_gtest_main m3_console Qt6::Test GTest::gtest m3_warnings)
target_compile_definitions(console_observation_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME console_observation_offscreen COMMAND console_observation_test)
set_tests_properties(console_observation_offscreen PROPERTIES LABELS ui TIMEOUT 600
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DISPLAY=")

# The commissioning jogs through the console's window (offscreen) on the simulated machine:
# commissioning mode, continuous jogs held and released, keys, increments, a soft limit, and
# the mode changes that end a jog. Real time: each test brings the machine up to Homed.
add_executable(console_jog_test console_jog_test.cpp)
target_link_libraries(console_jog_test PRIVATE m3_qt_gtest_main m3_console Qt6::Test GTest::gtest m3_warnings)
target_compile_definitions(console_jog_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(console_jog_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS ui TIMEOUT 180 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# A measuring test (figures reported, not timed pass/fail): the whole console under Xvfb with
# software OpenGL at 1280x800 on the Operate page while the machine observes a 20 s track at
# 330 Hz: the GUI thread's event-loop latency, the 3D view's frames per second, the control
# loop's timing; then the same observation on the machine service alone. About three minutes.
# Prints one JSON line and writes test-artefacts/console-measure.json.
add_executable(console_measure_test console_measure_test.cpp)
target_link_libraries(console_measure_test PRIVATE m3_console m3_ui_scene Qt6::Test GTest::gtest
                                                   nlohmann_json::nlohmann_json m3_warnings)
target_compile_definitions(console_measure_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                       M3_ARTEFACT_DIR="${M3_TEST_ARTEFACTS}")
if(XVFB_RUN)
  add_test(NAME console_measure_xvfb
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:console_measure_test>)
  set_tests_properties(console_measure_xvfb PROPERTIES LABELS "ui;measure" TIMEOUT 600
                       ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1;QT_QPA_PLATFORM=xcb")
endif()
