# swarm_optimizer: the optimizer without DDS (docs/protocol.md's iteration protocol on messages,
# its configuration, its state file and the belief it publishes). The optimizer service wires it to
# DDS; the launcher reads its configuration through it.
add_library(swarm_optimizer STATIC src/config.cpp src/core.cpp src/state_file.cpp src/belief.cpp)
target_include_directories(swarm_optimizer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_optimizer PUBLIC swarm_pso swarm_world swarm_idl swarm_core
  PRIVATE swarm_warnings)
