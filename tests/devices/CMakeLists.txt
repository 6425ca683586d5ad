swarm_add_unit_test(test_devices
  SOURCES vicon_tracker_test.cpp vicon_udp_test.cpp rssi_sampler_test.cpp robot_commander_test.cpp
    controller_test.cpp xbee_pty_test.cpp pose_stale_guard_test.cpp
    unicycle_robot_test.cpp
  LIBS swarm_devices)
if(TARGET swarm_vicon_replay)
  add_dependencies(test_devices swarm_vicon_replay)
endif()
