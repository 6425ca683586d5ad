# swarm-bench-table4: the paper's Table IV (sets 18-21, 4 x 1000 runs on the default obstacle map)
# timed with one and two threads, plus what the obstacle strategies did (how often a step hit an
# obstacle, extra distance, the straight-line distance the paper's avgTotalD seems to count).
# Prints figures; asserts nothing about speed.
if(NOT SWARM_BUILD_BENCHMARKS)
  return()
endif()
add_executable(swarm_bench_table4 bench_table4.cpp)
target_link_libraries(swarm_bench_table4 PRIVATE swarm_experiment swarm_planning swarm_warnings)
target_compile_definitions(swarm_bench_table4 PRIVATE SWARM_SOURCE_DIR="${SWARM_SOURCE_DIR}")
set_target_properties(swarm_bench_table4 PROPERTIES OUTPUT_NAME swarm-bench-table4)
# A short smoke run (50 runs per set) so the program keeps working; it checks no timing.
add_test(NAME bench_table4_quick COMMAND swarm_bench_table4 --quick)
swarm_test_environment(bench_table4_quick)
