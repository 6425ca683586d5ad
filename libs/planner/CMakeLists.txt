# swarm_planner: what swarm-planner does without DDS: one iteration's plan from the swarm's targets
# (libs/planning's strategies over the run's world) and its configuration. services/planner wires
# it to DDS; the launcher reads its configuration through it.
add_library(swarm_planner STATIC src/config.cpp src/iteration_planner.cpp)
target_include_directories(swarm_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_planner PUBLIC swarm_world swarm_planning swarm_idl swarm_core
  PRIVATE swarm_map swarm_warnings)
