swarm_add_unit_test(test_map SOURCES map_file_test.cpp inflated_grid_test.cpp grid_path_test.cpp
  floor_distances_test.cpp
  LIBS swarm_map)
target_include_directories(test_map PRIVATE ${PROJECT_SOURCE_DIR}/tests)
