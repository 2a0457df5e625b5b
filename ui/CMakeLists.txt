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
