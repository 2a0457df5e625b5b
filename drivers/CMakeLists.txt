# Device implementations behind the core's device interfaces (core/devices): the simulators,
# which share one physics plant, and (later) the hardware drivers. Only app/ wires them.

file(GLOB plant_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/plant/*.cpp)
if(plant_sources)
  add_library(m3_plant STATIC ${plant_sources})
else()
  add_library(m3_plant INTERFACE)
endif()
get_target_property(plant_type m3_plant TYPE)
if(plant_type STREQUAL "INTERFACE_LIBRARY")
  target_include_directories(m3_plant INTERFACE ${PROJECT_SOURCE_DIR})
  target_link_libraries(m3_plant INTERFACE core)
else()
  target_include_directories(m3_plant PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(m3_plant PUBLIC core PRIVATE m3_warnings)
endif()

file(GLOB driver_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp
                                           ${CMAKE_CURRENT_SOURCE_DIR}/hardware/*.cpp)
if(driver_sources)
  add_library(drivers STATIC ${driver_sources})
  target_include_directories(drivers PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(drivers PUBLIC core m3_plant PRIVATE m3_warnings)
else()
  add_library(drivers INTERFACE)
  target_include_directories(drivers INTERFACE ${PROJECT_SOURCE_DIR})
  target_link_libraries(drivers INTERFACE core m3_plant)
endif()
