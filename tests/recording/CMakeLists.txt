# Recording formats: the MCAP writer against the specification, SQLite compatibility, and the
# recordings of a real search read back by the field's own JavaScript readers (tests/js).
swarm_add_unit_test(test_recording SOURCES mcap_writer_test.cpp recording_compat_test.cpp
  player_test.cpp
  LIBS swarm_recording)
target_include_directories(test_recording PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)

# The npm packages of tests/js come from the js_packages fixture (tests/CMakeLists.txt).

add_executable(test_recording_search mcap_search_test.cpp)
target_link_libraries(test_recording_search PRIVATE swarm_recording swarm_dds swarm_core GTest::gtest
  GTest::gtest_main swarm_warnings)
target_include_directories(test_recording_search PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(test_recording_search PRIVATE SWARM_SOURCE_DIR="${SWARM_SOURCE_DIR}"
  SWARM_BIN_DIR="${CMAKE_BINARY_DIR}/bin" SWARM_JS_DIR="${SWARM_JS_DIR}")
set_target_properties(test_recording_search PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
gtest_discover_tests(test_recording_search DISCOVERY_TIMEOUT 60 PROPERTIES ${SWARM_TEST_PROPERTIES}
  RUN_SERIAL TRUE FIXTURES_REQUIRED js_packages)
foreach(program swarm-launch swarm-recorder swarm-localization swarm-gateway swarm-rssi swarm-planner
        swarm-optimizer)
  if(TARGET ${program})
    add_dependencies(test_recording_search ${program})
  endif()
endforeach()
