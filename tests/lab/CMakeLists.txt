# Lab deployment: manifests and swarm-security's file lookup (unit), searches split over simulated
# hosts in network namespaces, and secured runs (both need root for `ip netns`; SERIAL: they time
# iterations).
swarm_add_unit_test(test_lab_manifest SOURCES manifest_test.cpp security_files_test.cpp
  fail_closed_test.cpp
  LIBS swarm_launch swarm_core)
target_include_directories(test_lab_manifest PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)

add_executable(swarm_test_secure_probe secure_writer_probe.cpp)
target_link_libraries(swarm_test_secure_probe PRIVATE swarm_dds swarm_warnings)

swarm_add_unit_test(test_lab_netns SERIAL SOURCES netns_test.cpp security_test.cpp outsider_test.cpp
  LIBS swarm_recording swarm_core)
target_include_directories(test_lab_netns PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
foreach(program swarm-launch swarm-recorder swarm-localization swarm-gateway swarm-rssi swarm-planner
        swarm-optimizer swarm-monitor swarm-security swarm_test_secure_probe)
  if(TARGET ${program})
    add_dependencies(test_lab_netns ${program})
    add_dependencies(test_lab_manifest ${program})
  endif()
endforeach()
