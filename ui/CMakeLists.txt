# The operator console's widgets. `ui/` links the core only (never drivers/, DESIGN §4).
find_package(Qt6 REQUIRED COMPONENTS Gui Widgets 3DCore 3DRender 3DExtras 3DInput 3DLogic)

# What the 3D view shows, built from the core's models: plain C++, no Qt.
add_library(m3_ui_scene_model STATIC scene/SceneBuilder.cpp)
target_include_directories(m3_ui_scene_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(m3_ui_scene_model PUBLIC core PRIVATE m3_warnings)

# The 3D view behind SceneView (Qt3D now; Qt Quick 3D could replace it behind the same interface).
add_library(m3_ui_scene STATIC scene/SceneView.cpp scene/Qt3DSceneView.cpp scene/Qt3DSceneView.hpp
                               scene/SceneView.hpp)
set_target_properties(m3_ui_scene PROPERTIES AUTOMOC ON)
target_include_directories(m3_ui_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(m3_ui_scene PUBLIC m3_ui_scene_model core Qt6::Widgets Qt6::3DCore Qt6::3DRender
                                         Qt6::3DExtras Qt6::3DInput Qt6::3DLogic
                                  PRIVATE m3_warnings)

# The 3D view alone on the shipped 50 m model: for people, screenshots and the frame-rate figure.
add_executable(m3-scene-demo scene/SceneDemo.cpp)
target_link_libraries(m3-scene-demo PRIVATE m3_ui_scene core m3_warnings)
target_compile_definitions(m3-scene-demo PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The console's link to the machine service (snapshots and series in, commands out).
add_library(m3_ui_client STATIC console/MachineClient.cpp console/MachineClient.hpp)
set_target_properties(m3_ui_client PROPERTIES AUTOMOC ON)
target_include_directories(m3_ui_client PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(m3_ui_client PUBLIC core Qt6::Core PRIVATE m3_warnings)

# The console's window and its always-visible parts (STOP, the machine's chain, the clock, the
# SIMULATION banner) and the operator's page with the 3D view.
add_library(m3_ui_console STATIC
  console/HoldToConfirmButton.cpp console/StopButton.cpp console/StateStrip.cpp
  console/SimulationBanner.cpp console/SkyClock.cpp console/SceneFeeder.cpp
  console/OperatePage.cpp console/Theme.cpp console/MainWindow.cpp console/SettingsPage.cpp)
set_target_properties(m3_ui_console PROPERTIES AUTOMOC ON)
target_include_directories(m3_ui_console PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(m3_ui_console PUBLIC m3_ui_client m3_ui_scene m3_ui_plots core Qt6::Widgets PRIVATE m3_warnings)

# Replay of a recorded run: the record read back and its figures recomputed (plain C++, no Qt)...
add_library(m3_ui_replay_model STATIC replay/ReplayRun.cpp replay/ReplayFigures.cpp)
target_include_directories(m3_ui_replay_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(m3_ui_replay_model PUBLIC m3_ui_scene_model core PRIVATE m3_warnings)
# ...and its page: the figures, a time slider, the 3D view at the scrubbed instant, room for plots.
add_library(m3_ui_replay STATIC replay/ReplayPage.cpp replay/ReplayPage.hpp replay/ReplayPlotFrames.cpp
                                replay/ReplayFigureText.cpp replay/ReplayFigureText.hpp)
set_target_properties(m3_ui_replay PROPERTIES AUTOMOC ON)
target_include_directories(m3_ui_replay PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(m3_ui_replay PUBLIC m3_ui_replay_model m3_ui_scene m3_ui_plots_store Qt6::Widgets
                                   PRIVATE m3_warnings)

# The replay page alone on a record: for people and screenshots until the console takes it in.
add_executable(m3-replay-demo replay/ReplayDemo.cpp)
target_link_libraries(m3-replay-demo PRIVATE m3_ui_replay m3_warnings)

# The live plots' store and min/max decimation: plain C++, no Qt (ui/plots).
add_library(m3_ui_plots_store STATIC plots/SeriesStore.cpp plots/MinMaxDecimator.cpp)
target_include_directories(m3_ui_plots_store PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(m3_ui_plots_store PRIVATE m3_warnings)

# The live plots' widgets, drawn with QCustomPlot's Qt6 build (chosen by measurement, see
# plots/LivePlot.hpp; Debian: libqcustomplot-dev, libqcustomplot2.1-qt6).
find_package(Qt6 REQUIRED COMPONENTS PrintSupport)  # QCustomPlot's own dependency
find_package(QCustomPlotQt6 REQUIRED)
add_library(m3_ui_plots STATIC plots/LivePlot.cpp plots/LivePlot.hpp plots/PlotsPage.cpp
                               plots/PlotsPage.hpp)
set_target_properties(m3_ui_plots PROPERTIES AUTOMOC ON)
target_link_libraries(m3_ui_plots PUBLIC m3_ui_plots_store Qt6::Widgets
                                         QCustomPlotQt6::QCustomPlotQt6 PRIVATE m3_warnings)

# Jogging for commissioning staff (its own mode; the core enforces the soft limits).
add_library(m3_ui_jog STATIC jog/JogPage.cpp jog/JogPage.hpp)
set_target_properties(m3_ui_jog PROPERTIES AUTOMOC ON)
target_include_directories(m3_ui_jog PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(m3_ui_jog PUBLIC m3_ui_console core Qt6::Widgets PRIVATE m3_warnings)

# The status page: the machine's figures, the alarms with acknowledge, the persistent event log
# (SQLite), and in simulation the wind and the simulators' faults.
add_library(m3_ui_status STATIC status/StatusPage.cpp status/StatusPage.hpp status/EventLog.cpp
                                status/EventLog.hpp status/EventRecorder.cpp
                                status/EventRecorder.hpp)
set_target_properties(m3_ui_status PROPERTIES AUTOMOC ON)
target_include_directories(m3_ui_status PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(m3_ui_status PUBLIC m3_ui_client core Qt6::Widgets PRIVATE m3_warnings)

# The operators' observations page: sources, visibility, modes, the path preview and the queue.
add_library(m3_ui_observations STATIC
            observations/ObservationsCompute.cpp observations/ObservationsCompute.hpp
            observations/ObservationsWorker.cpp observations/ObservationsWorker.hpp
            observations/VisibilityPlot.cpp observations/VisibilityPlot.hpp
            observations/QueueView.cpp observations/QueueView.hpp
            observations/ObservationsPage.cpp observations/ObservationsPage.hpp)
set_target_properties(m3_ui_observations PROPERTIES AUTOMOC ON)
target_include_directories(m3_ui_observations PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(m3_ui_observations PUBLIC m3_ui_client core Qt6::Widgets PRIVATE m3_warnings)
