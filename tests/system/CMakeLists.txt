# Whole-system tests: swarm-launch runs the six services as processes over DDS; the tests check the
# result JSON and the SQLite recording.
swarm_add_unit_test(test_system SERIAL SOURCES search_test.cpp consistency_test.cpp faults_test.cpp
  emulated_test.cpp launcher_test.cpp recording_complete_test.cpp large_swarm_test.cpp
  strategy2_test.cpp floor_map_test.cpp
  LIBS swarm_recording swarm_experiment swarm_planning swarm_map swarm_pso swarm_field swarm_core)
# Strategy 2 through the device emulator: two minutes of robots driving in real time at little
# CPU, so it runs beside the other tests (and starts first), not alone.
swarm_add_unit_test(test_system_walk COST 130 SOURCES emulated_walk_test.cpp
  LIBS swarm_recording swarm_planning swarm_core)
foreach(test test_system test_system_walk)
  target_include_directories(${test} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  foreach(program swarm-launch swarm-recorder swarm-localization swarm-gateway swarm-rssi
          swarm-planner swarm-optimizer swarm-device-emulator)
    if(TARGET ${program})
      add_dependencies(${test} ${program})
    endif()
  endforeach()
endforeach()
