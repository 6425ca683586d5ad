# swarm-launch: one command line over libs/launch.
add_executable(swarm-launch main.cpp)
target_link_libraries(swarm-launch PRIVATE swarm_launch swarm_warnings)
