# swarm-bench-map: reading and inflating the flat's map, and any-angle paths on it and on a large
# synthetic floor of rooms, against 8-connected A* on the same grids. Prints its figures; never
# fails on time (not registered with ctest).
add_executable(swarm_bench_map bench_map.cpp)
target_link_libraries(swarm_bench_map PRIVATE swarm_map CLI11::CLI11 swarm_warnings)
target_compile_definitions(swarm_bench_map PRIVATE SWARM_SHARED_DIR="${SWARM_SHARED_DIR}")
set_target_properties(swarm_bench_map PROPERTIES OUTPUT_NAME swarm-bench-map)
