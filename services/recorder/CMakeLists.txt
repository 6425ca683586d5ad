# swarm-recorder: records the bus (src/record.cpp, a service_main service) and replays a
# recording onto it (src/replay.cpp); the rest is libs/recorder.
add_library(swarm_recorder_service STATIC src/record.cpp src/replay.cpp)
target_include_directories(swarm_recorder_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_recorder_service PUBLIC swarm_recorder swarm_service swarm_recording
  swarm_dds PRIVATE swarm_warnings)

add_executable(swarm-recorder main.cpp)
target_link_libraries(swarm-recorder PRIVATE swarm_recorder_service swarm_warnings)
