# m3ctl: the scriptable command-line tool. One file per command; main.cpp wires them.
file(GLOB m3ctl_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/m3ctl/*.cpp)
add_executable(m3ctl ${m3ctl_sources})
target_link_libraries(m3ctl PRIVATE core drivers CLI11::CLI11 nlohmann_json::nlohmann_json m3_warnings)
target_compile_definitions(m3ctl PRIVATE M3_DEFAULT_CONFIG="resources/config/fast50m.yaml"
                                         M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
