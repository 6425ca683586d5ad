# swarm-rssi: robot arrivals -> RSSI readings on rt/swarm/rssi. Its logic is libs/rssi; this
# folder is main.cpp and the DDS shell (src/service.cpp).
add_library(swarm_rssi_service STATIC src/service.cpp)
target_include_directories(swarm_rssi_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_rssi_service PUBLIC swarm_rssi swarm_service swarm_dds swarm_core
  PRIVATE swarm_warnings)

add_executable(swarm-rssi main.cpp)
set_target_properties(swarm-rssi PROPERTIES OUTPUT_NAME swarm-rssi)
target_link_libraries(swarm-rssi PRIVATE swarm_rssi_service swarm_warnings)
