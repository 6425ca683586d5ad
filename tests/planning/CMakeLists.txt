swarm_add_unit_test(test_planning
  SOURCES obstacle_map_test.cpp hand_made_test.cpp properties_test.cpp json_test.cpp
  repairs_test.cpp options_config_test.cpp boundary_walk_test.cpp point_grid_test.cpp
  floor_test.cpp
  LIBS swarm_planning)
# point_grid_test checks a piece inside the library against a full pass.
target_include_directories(test_planning PRIVATE ${PROJECT_SOURCE_DIR}/libs/planning/src)
