# libs/launch: launch files (unit), then what touches DDS or processes: the domain claim, the
# supervisor, and the command line's prepared run (it claims domains).
swarm_add_unit_test(test_launch SOURCES launch_file_test.cpp LIBS swarm_launch)
target_include_directories(test_launch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
swarm_add_unit_test(test_launch_process SOURCES domain_claim_test.cpp supervisor_test.cpp
  command_test.cpp
  LIBS swarm_launch)
target_include_directories(test_launch_process PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
