add_library(swarm_recorder_service STATIC src/config.cpp src/record.cpp src/export_json.cpp src/replay.cpp src/terminal_keys.cpp
  src/mcap_sink.cpp src/export_mcap.cpp src/export_survey.cpp)
target_include_directories(swarm_recorder_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_recorder_service PUBLIC swarm_service swarm_recording swarm_dds
  PRIVATE swarm_warnings)

add_executable(swarm-recorder main.cpp)
target_link_libraries(swarm-recorder PRIVATE swarm_recorder_service swarm_warnings)
