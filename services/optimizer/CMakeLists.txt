# swarm-optimizer: libs/optimizer's core on DDS.
add_library(swarm_optimizer_service STATIC src/service.cpp)
target_include_directories(swarm_optimizer_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_optimizer_service PUBLIC swarm_optimizer swarm_service swarm_dds
  swarm_core PRIVATE swarm_warnings)

add_executable(swarm-optimizer main.cpp)
target_link_libraries(swarm-optimizer PRIVATE swarm_optimizer_service swarm_warnings)
