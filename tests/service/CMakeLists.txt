swarm_add_unit_test(test_service SOURCES inbox_test.cpp service_main_test.cpp launcher_watch_test.cpp
  LIBS swarm_service)
