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

# The live plots (ui/plots): the store's decimation needs no display.
add_executable(series_decimation_test series_decimation_test.cpp)
target_link_libraries(series_decimation_test PRIVATE m3_ui_plots_store GTest::gtest GTest::gtest_main m3_warnings)
gtest_discover_tests(series_decimation_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ui)

# The live plots page offscreen: window, pause, zoom, CSV and PNG exports, and the measured cost
# of a whole run's appends and redraws (printed).
add_executable(plots_page_test plots_page_test.cpp)
target_link_libraries(plots_page_test PRIVATE m3_ui_plots GTest::gtest m3_warnings)
target_compile_definitions(plots_page_test PRIVATE M3_ARTEFACT_DIR="${M3_TEST_ARTEFACTS}")
gtest_discover_tests(plots_page_test DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS ui TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DISPLAY=")
