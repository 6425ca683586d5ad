# swarm-plan: reads a JSON scenario, writes the JSON plan of one iteration (docs/planning.md).
add_executable(swarm_plan main.cpp)
target_link_libraries(swarm_plan PRIVATE swarm_planning CLI11::CLI11 swarm_warnings)
set_target_properties(swarm_plan PROPERTIES OUTPUT_NAME swarm-plan)
