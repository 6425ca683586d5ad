# swarm-bench-loop: per-iteration overhead of the DDS loop (targets -> plans -> arrival -> samples)
# with instant robots, beside a raw Fast DDS round trip, plus idle CPU and memory of the services.
# Prints figures; asserts nothing about speed.
add_executable(swarm_bench_loop bench_loop.cpp)
set_target_properties(swarm_bench_loop PROPERTIES OUTPUT_NAME swarm-bench-loop)
target_link_libraries(swarm_bench_loop PRIVATE swarm_dds swarm_service swarm_warnings)
target_include_directories(swarm_bench_loop PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(swarm_bench_loop PRIVATE SWARM_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
