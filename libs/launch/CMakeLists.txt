# swarm_launch: what swarm-launch does: launch and manifest files, the run (services started,
# supervised, watched over DDS, judged and drawn), a secured lab run's set-up and the DDS domain
# claim. services/launch is its main.cpp. It reads the services' configurations through their
# libraries (libs/optimizer, planner, gateway, rssi), never through a service.
add_library(swarm_launch STATIC src/launch_file.cpp src/manifest.cpp src/lab_run.cpp
  src/supervisor.cpp src/run.cpp src/pictures.cpp src/domain_claim.cpp src/launcher_lease.cpp
  src/command.cpp)
target_include_directories(swarm_launch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_launch PUBLIC swarm_service swarm_world swarm_recording swarm_plot
  swarm_dds PRIVATE swarm_optimizer swarm_planner swarm_gateway swarm_rssi swarm_sensor
  swarm_warnings)
