# swarm_devices: device layer without DDS. Vicon UDP receiver and emulator, XBee serial link,
# RSSI sampling, the robot command link (gateway side), the waypoint controller, the pose-stale
# guard, the robot model (UnicycleRobot: the sim gateway's and the emulated Shield-Bots' body) and
# pseudo-terminal XBee emulators. drive_law.hpp and robot_behaviour.hpp are header-only
# and shared with the Shield-Bot firmware (deploy/firmware/).
add_library(swarm_devices STATIC
  src/log.cpp src/spdlog_sink.cpp
  src/vicon_tracker.cpp src/vicon_config.cpp src/vicon_receiver.cpp
  src/vicon_emulator.cpp src/vicon_recording.cpp
  src/pty.cpp src/xbee_serial.cpp src/rssi_sampler.cpp src/xbee_rssi_radio.cpp src/xbee_emulators.cpp
  src/shieldbot_fleet_emulator.cpp src/unicycle_robot.cpp
  src/robot_commander.cpp src/pose_stale_guard.cpp src/waypoint_controller.cpp)
target_include_directories(swarm_devices PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_devices PUBLIC swarm_codecs swarm_sensor swarm_core Boost::headers Threads::Threads
  Eigen3::Eigen
  PRIVATE swarm_warnings)
