# swarm-bench-planning: one iteration's planning for 5 to 1000 robots among 10 obstacles.
# Prints its figures; never fails on time (not registered with ctest).
add_executable(swarm_bench_planning bench_planning.cpp)
target_link_libraries(swarm_bench_planning PRIVATE swarm_planning CLI11::CLI11 swarm_warnings)
set_target_properties(swarm_bench_planning PROPERTIES OUTPUT_NAME swarm-bench-planning)
