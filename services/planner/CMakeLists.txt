# swarm-planner: targets -> collision-free plans. Its logic is libs/planner; this folder is
# main.cpp and the DDS shell (src/service.cpp).
add_library(swarm_planner_service STATIC src/service.cpp)
target_include_directories(swarm_planner_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_planner_service PUBLIC swarm_planner swarm_service swarm_dds
  swarm_core PRIVATE swarm_foxglove swarm_map swarm_warnings)

add_executable(swarm-planner main.cpp)
set_target_properties(swarm-planner PROPERTIES OUTPUT_NAME swarm-planner)
target_link_libraries(swarm-planner PRIVATE swarm_planner_service swarm_warnings)
