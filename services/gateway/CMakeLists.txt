# swarm-gateway: plans -> robots -> robot status; the sim backend is also the run's clock master.
# Its logic is libs/gateway; this folder is main.cpp and the DDS shell (src/service.cpp).
add_library(swarm_gateway_service STATIC src/service.cpp)
target_include_directories(swarm_gateway_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_gateway_service PUBLIC swarm_gateway swarm_service swarm_dds
  PRIVATE swarm_warnings)

add_executable(swarm-gateway main.cpp)
set_target_properties(swarm-gateway PROPERTIES OUTPUT_NAME swarm-gateway)
target_link_libraries(swarm-gateway PRIVATE swarm_gateway_service swarm_warnings)
