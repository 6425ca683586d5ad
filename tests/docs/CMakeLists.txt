# The docs against the programs and the tree: every option README.md and docs/*.md show for a
# program is in that program's --help, every path they name exists, every configuration they show
# parses with its kind's parser (tests/docs/docs_test.cpp).
swarm_add_unit_test(test_docs SOURCES docs_test.cpp
  LIBS swarm_devices swarm_sensor swarm_planning swarm_rssi swarm_core)
target_include_directories(test_docs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
