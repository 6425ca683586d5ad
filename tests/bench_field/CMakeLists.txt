# Speed of field evaluation (the PSO experiments' inner loop) and of building fields. A plain
# program that prints its figures; registered with ctest because it takes well under a second and
# asserts nothing about speed.
add_executable(bench_field bench_field.cpp)
target_link_libraries(bench_field PRIVATE swarm_field swarm_warnings)
target_compile_definitions(bench_field PRIVATE SWARM_SHARED_DIR="${SWARM_SHARED_DIR}")
add_test(NAME bench_field COMMAND bench_field)
swarm_test_environment(bench_field)
