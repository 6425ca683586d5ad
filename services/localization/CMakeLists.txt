# swarm-localization: robot poses on rt/swarm/poses from a backend: sim (simulated mocap) or vicon
# (Vicon Tracker's UDP object stream, through libs/devices).
add_library(swarm_localization_service STATIC
  src/config.cpp src/pose_source.cpp src/sim_pose_source.cpp src/vicon_pose_source.cpp
  src/service.cpp)
target_include_directories(swarm_localization_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_localization_service PUBLIC swarm_service swarm_world swarm_dds
  swarm_devices swarm_core
  PRIVATE swarm_warnings)

add_executable(swarm-localization main.cpp)
target_link_libraries(swarm-localization PRIVATE swarm_localization_service swarm_warnings)
