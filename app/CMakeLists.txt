find_package(Qt6 REQUIRED COMPONENTS Gui)

# PNG line charts for run reports (QImage + QPainter; no window needed).
add_library(m3_plots STATIC plots/PngPlot.cpp)
target_include_directories(m3_plots PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(m3_plots PUBLIC Qt6::Gui PRIVATE m3_warnings)

# The whole stack on the simulated world (the only place besides the executables that wires
# concrete drivers to the core).
add_library(m3_session STATIC session/SimSession.cpp)
target_include_directories(m3_session PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(m3_session PUBLIC core drivers PRIVATE m3_warnings)

# m3ctl: the scriptable command-line tool. One file per command; main.cpp wires them.
file(GLOB m3ctl_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/m3ctl/*.cpp)
add_executable(m3ctl ${m3ctl_sources})
target_link_libraries(m3ctl PRIVATE core drivers m3_session m3_plots CLI11::CLI11 nlohmann_json::nlohmann_json m3_warnings)
target_compile_definitions(m3ctl PRIVATE M3_DEFAULT_CONFIG="resources/config/fast50m.yaml"
                                         M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
