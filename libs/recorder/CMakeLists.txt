# swarm_recorder: what swarm-recorder does besides reading the bus: its configuration, the MCAP
# output it writes while recording, exports of a recording (JSON lines, CSV, MCAP, survey CSV)
# and the terminal keys that steer a replay. services/recorder records and replays over DDS.
add_library(swarm_recorder STATIC src/config.cpp src/export_json.cpp src/export_mcap.cpp
  src/export_survey.cpp src/mcap_sink.cpp src/terminal_keys.cpp)
target_include_directories(swarm_recorder PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_recorder PUBLIC swarm_recording swarm_dds swarm_core
  PRIVATE swarm_service swarm_warnings)
