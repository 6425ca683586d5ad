# swarm_map: floors as occupancy grids (the ROS map_server format: a YAML file and its PGM image),
# inflated by the robot's radius, with any-angle paths (Theta*) through their free cells.
find_package(yaml-cpp REQUIRED)
add_library(swarm_map STATIC
  src/occupancy_grid.cpp
  src/pgm.cpp
  src/map_file.cpp
  src/inflated_grid.cpp
  src/grid_path.cpp
  src/floor_distances.cpp
  src/map_report.cpp)
target_include_directories(swarm_map PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_map PUBLIC swarm_core swarm_plot Eigen3::Eigen
  PRIVATE yaml-cpp Boost::headers swarm_warnings)
