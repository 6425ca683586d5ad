# swarm-bench-recorder: the sustained rate swarm-recorder records pose-sized messages over real DDS
# without loss, beside a reader process that only counts, in the same run. Prints figures; asserts
# nothing about speed.
add_executable(swarm_bench_recorder bench_recorder.cpp)
set_target_properties(swarm_bench_recorder PROPERTIES OUTPUT_NAME swarm-bench-recorder)
target_link_libraries(swarm_bench_recorder PRIVATE swarm_dds swarm_service swarm_warnings)
target_include_directories(swarm_bench_recorder PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(swarm_bench_recorder PRIVATE SWARM_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
add_dependencies(swarm_bench_recorder swarm-recorder)
