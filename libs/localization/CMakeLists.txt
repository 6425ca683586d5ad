# swarm_localization: swarm-localization's configuration and its pose sources: sim (simulated
# mocap over the simulator's ground truth) and vicon (Vicon Tracker's UDP object stream, through
# libs/devices). services/localization publishes what they give; the device emulator reads the
# configuration through it.
add_library(swarm_localization STATIC
  src/config.cpp src/pose_source.cpp src/sim_pose_source.cpp src/vicon_pose_source.cpp)
target_include_directories(swarm_localization PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_localization PUBLIC swarm_service swarm_world swarm_dds swarm_devices
  swarm_core PRIVATE swarm_warnings)
