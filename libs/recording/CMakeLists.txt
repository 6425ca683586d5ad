# swarm_recording: the SQLite recording format shared by recorder, export, replay and tests.
add_library(swarm_recording STATIC src/recording.cpp src/mcap_writer.cpp src/player.cpp
  src/floor_map_row.cpp)
target_include_directories(swarm_recording PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_recording PUBLIC SQLite::SQLite3 swarm_core
  PRIVATE swarm_map nlohmann_json::nlohmann_json swarm_warnings)
