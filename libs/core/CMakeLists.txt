# swarm_core: error tiers, typed JSON configuration, logging (spdlog, Fast DDS log forwarded, the
# throttle for repeated problems).
add_library(swarm_core STATIC src/error.cpp src/config.cpp src/logging.cpp src/shutdown.cpp
  src/log_throttle.cpp src/service_keys.cpp)
target_include_directories(swarm_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_core PUBLIC nlohmann_json::nlohmann_json spdlog::spdlog
  PRIVATE swarm_warnings)
