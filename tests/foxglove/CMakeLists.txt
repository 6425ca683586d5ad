# The Foxglove WebSocket protocol: unit tests of the session, and the end-to-end check with
# Foxglove's own client and decoders (node, tests/js) during a sim search.
swarm_add_unit_test(test_foxglove SOURCES session_test.cpp map_grid_test.cpp
  LIBS swarm_foxglove swarm_map nlohmann_json::nlohmann_json)
target_include_directories(test_foxglove PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# A minimal Boost.Beast server around the Session, for the end-to-end test (not installed).
add_executable(test_foxglove_server test_server.cpp)
target_link_libraries(test_foxglove_server PRIVATE swarm_foxglove swarm_dds Boost::boost
  Threads::Threads swarm_warnings)
set_target_properties(test_foxglove_server PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

# The npm packages come from the js_packages fixture (tests/CMakeLists.txt).

add_executable(test_foxglove_client foxglove_client_test.cpp)
target_link_libraries(test_foxglove_client PRIVATE swarm_dds swarm_recording nlohmann_json::nlohmann_json
  GTest::gtest GTest::gtest_main swarm_warnings)
target_include_directories(test_foxglove_client PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(test_foxglove_client PRIVATE SWARM_SOURCE_DIR="${SWARM_SOURCE_DIR}"
  SWARM_SHARED_DIR="${SWARM_SHARED_DIR}"
  SWARM_BIN_DIR="${CMAKE_BINARY_DIR}/bin" SWARM_NODE="${SWARM_NODE}"
  SWARM_JS_MODULES="${SWARM_JS_DIR}/node_modules"
  SWARM_FOXGLOVE_TEST_SERVER="$<TARGET_FILE:test_foxglove_server>")
set_target_properties(test_foxglove_client PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_dependencies(test_foxglove_client test_foxglove_server)
if(TARGET swarm-dashboard)
  target_compile_definitions(test_foxglove_client PRIVATE SWARM_HAVE_DASHBOARD=1)
endif()
foreach(program swarm-launch swarm-monitor swarm-recorder swarm-localization swarm-gateway swarm-rssi
        swarm-planner swarm-optimizer swarm-dashboard)
  if(TARGET ${program})
    add_dependencies(test_foxglove_client ${program})
  endif()
endforeach()
# A whole sim search with ten echo monitors beside it: alone, like the system tests.
gtest_discover_tests(test_foxglove_client DISCOVERY_TIMEOUT 60
  PROPERTIES ${SWARM_TEST_PROPERTIES} RUN_SERIAL TRUE FIXTURES_REQUIRED js_packages)
