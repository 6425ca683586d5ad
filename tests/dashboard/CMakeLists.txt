# swarm-dashboard: the pure core (unit), the server's safety and bad input (the real program over
# real sockets), the page in headless Chromium during a sim search, and the CPU benchmark.
swarm_add_unit_test(test_dashboard_core SOURCES run_model_test.cpp
  LIBS swarm_dashboard)
swarm_add_unit_test(test_dashboard_server SOURCES server_test.cpp access_test.cpp
  LIBS swarm_dashboard swarm_dds)
target_include_directories(test_dashboard_server PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_dependencies(test_dashboard_server swarm-dashboard)

find_program(SWARM_CHROMIUM chromium)
swarm_add_unit_test(test_dashboard_browser SERIAL SOURCES browser_test.cpp hostile_test.cpp
  replay_steer_test.cpp server_fuzz_test.cpp LIBS swarm_recording swarm_dds util)
target_include_directories(test_dashboard_browser PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(test_dashboard_browser PRIVATE SWARM_CHROMIUM="${SWARM_CHROMIUM}")
foreach(program swarm-dashboard swarm-launch swarm-recorder swarm-localization swarm-gateway
        swarm-rssi swarm-planner swarm-optimizer)
  add_dependencies(test_dashboard_browser ${program})
endforeach()

# swarm-bench-dashboard: the dashboard's CPU (from /proc) while a 12-robot search streams.
add_executable(swarm_bench_dashboard bench_dashboard.cpp)
set_target_properties(swarm_bench_dashboard PROPERTIES OUTPUT_NAME swarm-bench-dashboard)
target_link_libraries(swarm_bench_dashboard PRIVATE swarm_dds swarm_warnings nlohmann_json::nlohmann_json)
target_include_directories(swarm_bench_dashboard PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(swarm_bench_dashboard PRIVATE SWARM_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
  SWARM_SOURCE_DIR="${SWARM_SOURCE_DIR}")

# The page across a lab: a secured run, and a run split over two network-namespace hosts by a
# manifest (root needed for `ip netns`, like tests/lab).
swarm_add_unit_test(test_dashboard_lab SERIAL SOURCES lab_test.cpp LIBS swarm_recording swarm_dds swarm_core)
target_include_directories(test_dashboard_lab PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(test_dashboard_lab PRIVATE SWARM_CHROMIUM="${SWARM_CHROMIUM}")
foreach(program swarm-dashboard swarm-launch swarm-recorder swarm-localization swarm-gateway
        swarm-rssi swarm-planner swarm-optimizer swarm-security)
  add_dependencies(test_dashboard_lab ${program})
endforeach()
