swarm_add_unit_test(test_service SOURCES inbox_test.cpp service_main_test.cpp launcher_watch_test.cpp
  service_context_test.cpp LIBS swarm_service)
target_include_directories(test_service PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
