find_package(Qt6 REQUIRED COMPONENTS Gui)

# PNG line charts for run reports (QImage + QPainter; no window needed).
add_library(m3_plots STATIC plots/PngPlot.cpp)
target_include_directories(m3_plots PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(m3_plots PUBLIC Qt6::Gui PRIVATE m3_warnings)

# The whole stack on the simulated world (the only place besides the executables that wires
# concrete drivers to the core).
add_library(m3_session STATIC session/SimSession.cpp session/ObservationSession.cpp
                              session/ErrorWindow.cpp session/PlatformCommissioning.cpp)
target_include_directories(m3_session PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(m3_session PUBLIC core drivers PRIVATE m3_warnings)

# m3ctl: the scriptable command-line tool. One file per command, registered at static
# initialisation (an OBJECT library keeps every registration: a static library would drop the
# unreferenced ones); Run.cpp wires them, main.cpp calls it. Tests link the same objects to run
# the command line in-process.
file(GLOB m3ctl_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/m3ctl/*.cpp)
list(REMOVE_ITEM m3ctl_sources ${CMAKE_CURRENT_SOURCE_DIR}/m3ctl/main.cpp)
add_library(m3ctl_commands OBJECT ${m3ctl_sources})
target_link_libraries(m3ctl_commands PUBLIC core drivers m3_session m3_plots CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE m3_warnings)
target_compile_definitions(m3ctl_commands PRIVATE M3_DEFAULT_CONFIG="resources/config/fast50m.yaml"
                                                  M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(m3ctl m3ctl/main.cpp)
target_link_libraries(m3ctl PRIVATE m3ctl_commands m3_warnings)

# The machine service: owns the simulated world and the controller, runs the control loop in
# real time on its own thread with the observation runner; commands in, snapshots out. No Qt.
find_package(Threads REQUIRED)
add_library(m3_machine_service STATIC service/MachineService.cpp)
target_include_directories(m3_machine_service PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(m3_machine_service PUBLIC m3_session Threads::Threads PRIVATE m3_warnings)

if(M3_BUILD_UI)
  # The operator console: the machine service on the simulators, the console's window on it.
  find_package(Qt6 REQUIRED COMPONENTS Widgets)
  add_library(m3_console STATIC console/Console.cpp)
  target_include_directories(m3_console PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(m3_console PUBLIC m3_machine_service m3_ui_console m3_ui_jog m3_ui_replay m3_ui_status m3_ui_plots m3_ui_observations PRIVATE m3_warnings)
  target_compile_definitions(m3_console PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The console's texts in English and Simplified Chinese (Qt Linguist files, compiled to .qm
  # and embedded under :/i18n; `./setup.sh translations` refreshes them from the sources).
  find_package(Qt6 REQUIRED COMPONENTS LinguistTools)
  qt_add_translations(m3_console
    TS_FILES ${PROJECT_SOURCE_DIR}/ui/i18n/m3_console_en.ts ${PROJECT_SOURCE_DIR}/ui/i18n/m3_console_zh_CN.ts
    RESOURCE_PREFIX /i18n)
  add_executable(m3-console console/main.cpp)
  target_link_libraries(m3-console PRIVATE m3_console m3_warnings)
endif()
