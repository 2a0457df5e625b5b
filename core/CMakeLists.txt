# The core: models, planner and (later) runtime. Plain C++ with Eigen, NLopt, yaml-cpp; no widgets.
# Each feature folder is its own small library so that it builds and tests on its own; `core`
# is the one target the rest of the project links.

find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ERFA REQUIRED IMPORTED_TARGET erfa)  # the IAU's SOFA as a library (liberfa-dev)

function(m3_core_feature name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT sources)  # a feature folder not yet written: header-only placeholder
    add_library(m3_${name} INTERFACE)
    target_include_directories(m3_${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(m3_${name} INTERFACE Eigen3::Eigen ${ARG_DEPS})
    return()
  endif()
  add_library(m3_${name} STATIC ${sources})
  target_include_directories(m3_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(m3_${name} PUBLIC Eigen3::Eigen ${ARG_DEPS} PRIVATE m3_warnings)
  set_target_properties(m3_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

m3_core_feature(geometry)
m3_core_feature(config DEPS m3_geometry yaml-cpp)
m3_core_feature(catenary)
m3_core_feature(statics DEPS m3_config m3_catenary)
m3_core_feature(planner DEPS m3_statics NLopt::nlopt)
m3_core_feature(stewart DEPS m3_config)
m3_core_feature(feed DEPS m3_config)
m3_core_feature(preadjust DEPS m3_geometry)
m3_core_feature(workspace DEPS m3_planner m3_stewart m3_feed)
m3_core_feature(devices DEPS m3_config)
m3_core_feature(trajectory DEPS m3_workspace m3_feed m3_planner)
m3_core_feature(runtime DEPS m3_trajectory m3_devices m3_stewart m3_preadjust)
m3_core_feature(records DEPS m3_config SQLite::SQLite3)
m3_core_feature(sky DEPS m3_workspace PkgConfig::ERFA)
# defaultCataloguePath() looks in the source tree too, as m3ctl does for the configuration.
target_compile_definitions(m3_sky PRIVATE M3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
m3_core_feature(observations DEPS m3_sky m3_runtime m3_records SQLite::SQLite3
                                  nlohmann_json::nlohmann_json)
m3_core_feature(service DEPS m3_observations)

add_library(core INTERFACE)
target_link_libraries(core INTERFACE m3_geometry m3_config m3_catenary m3_statics m3_planner
                                     m3_stewart m3_feed m3_preadjust m3_workspace m3_devices
                                     m3_trajectory m3_runtime m3_records m3_sky
                                     m3_observations m3_service)
