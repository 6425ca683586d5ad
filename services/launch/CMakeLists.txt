add_library(swarm_launch_service STATIC src/launch_file.cpp src/manifest.cpp src/lab_run.cpp src/supervisor.cpp src/run.cpp src/pictures.cpp
  src/domain_claim.cpp src/launcher_lease.cpp)
target_include_directories(swarm_launch_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_launch_service PUBLIC swarm_service swarm_world swarm_recording swarm_plot
  swarm_dds PRIVATE swarm_optimizer swarm_planner_service swarm_gateway_core swarm_rssi_service swarm_sensor
  swarm_warnings)

add_executable(swarm-launch main.cpp)
target_link_libraries(swarm-launch PRIVATE swarm_launch_service swarm_warnings)
