# Whole-system tests: swarm-launch runs the six services as processes over DDS; the tests check the
# result JSON and the SQLite recording.
swarm_add_unit_test(test_system SERIAL SOURCES search_test.cpp consistency_test.cpp faults_test.cpp
  emulated_test.cpp launcher_test.cpp recording_complete_test.cpp large_swarm_test.cpp
  strategy2_test.cpp floor_map_test.cpp
  LIBS swarm_recording swarm_experiment swarm_planning swarm_map swarm_pso swarm_field swarm_core)
target_include_directories(test_system PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
foreach(program swarm-launch swarm-recorder swarm-localization swarm-gateway swarm-rssi swarm-planner
        swarm-optimizer swarm-device-emulator)
  if(TARGET ${program})
    add_dependencies(test_system ${program})
  endif()
endforeach()
