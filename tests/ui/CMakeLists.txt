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
target_link_libraries(observations_page_e2e_test PRIVATE m3_ui_observations m3_machine_service
                                                         Qt6::Test GTest::gtest m3_warnings)
target_compile_definitions(observations_page_e2e_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME observations_page_e2e_offscreen COMMAND observations_page_e2e_test)
set_tests_properties(observations_page_e2e_offscreen PROPERTIES LABELS ui TIMEOUT 600
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DISPLAY=")

add_executable(observations_queue_view_test observations_queue_view_test.cpp)
target_link_libraries(observations_queue_view_test PRIVATE m3_ui_observations Qt6::Test GTest::gtest
                                                           m3_warnings)
target_compile_definitions(observations_queue_view_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME observations_queue_view_offscreen COMMAND observations_queue_view_test)
set_tests_properties(observations_queue_view_offscreen PROPERTIES LABELS ui TIMEOUT 120
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DISPLAY=")

add_executable(observations_page_test observations_page_test.cpp)
target_link_libraries(observations_page_test PRIVATE m3_ui_observations Qt6::Test GTest::gtest
                                                     m3_warnings)
target_compile_definitions(observations_page_test PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME observations_page_offscreen COMMAND observations_page_test)
set_tests_properties(observations_page_offscreen PROPERTIES LABELS ui TIMEOUT 120
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DISPLAY=")
