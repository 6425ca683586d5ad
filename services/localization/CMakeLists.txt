add_library(swarm_localization_service STATIC src/config.cpp src/sim_pose_source.cpp src/service.cpp)
target_include_directories(swarm_localization_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_localization_service PUBLIC swarm_service swarm_world swarm_dds swarm_core
  PRIVATE swarm_warnings)

add_executable(swarm-localization main.cpp)
target_link_libraries(swarm-localization PRIVATE swarm_localization_service swarm_warnings)
