# swarm-localization: robot poses on rt/swarm/poses from a pose source of libs/localization (sim
# or vicon); this folder is main.cpp and the DDS shell (src/service.cpp).
add_library(swarm_localization_service STATIC src/service.cpp)
target_include_directories(swarm_localization_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_localization_service PUBLIC swarm_localization swarm_service swarm_dds
  swarm_core PRIVATE swarm_warnings)

add_executable(swarm-localization main.cpp)
target_link_libraries(swarm-localization PRIVATE swarm_localization_service swarm_warnings)
