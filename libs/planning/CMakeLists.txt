# swarm_planning: the paper's section IV (static obstacle strategies 1 and 2, the repulsive
# end-point arrangement, sequential moves over a reduced visibility graph) as a plain library with
# no DDS inside, plus the JSON scenario/plan formats and the swarm-plan command's logic.
add_library(swarm_planning STATIC
  src/obstacle_map.cpp
  src/problem.cpp
  src/options_config.cpp
  src/workspace.cpp
  src/visibility.cpp
  src/boundary_walk.cpp
  src/static_strategies.cpp
  src/point_grid.cpp
  src/arrangement.cpp
  src/sequencing.cpp
  src/plan_iteration.cpp
  src/repairs.cpp
  src/scenario_json.cpp
  src/plan_json.cpp
  src/svg.cpp
  src/plan_command.cpp)
target_include_directories(swarm_planning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(swarm_planning PUBLIC swarm_core swarm_map swarm_plot Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE Boost::headers swarm_warnings)
