# swarm_dds: RAII participant, typed and dynamic readers/writers, the topic table, QoS from XML.
add_library(swarm_dds STATIC src/participant.cpp src/endpoints.cpp src/dynamic.cpp
  src/topics.cpp src/log_bridge.cpp src/fastdds_errors.cpp src/idl_schema.cpp src/raw_reader.cpp src/cdr_decoder.cpp
  src/drop_counter.cpp)
target_include_directories(swarm_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_dds PUBLIC swarm_idl swarm_core fastrtps fastcdr spdlog::spdlog
  nlohmann_json::nlohmann_json Threads::Threads PRIVATE swarm_warnings)
target_compile_definitions(swarm_dds PRIVATE
  SWARM_DEFAULT_PROFILES_FILE="${SWARM_SOURCE_DIR}/deploy/dds/loopback.xml")
