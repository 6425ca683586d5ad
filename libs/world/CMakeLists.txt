# swarm_world: the world of a run (field, arena, robots, obstacles, clock, seed) shared by services.
add_library(swarm_world STATIC src/world.cpp src/start_layout.cpp src/strongest_spot.cpp)
target_include_directories(swarm_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_world PUBLIC swarm_field swarm_planning swarm_core Eigen3::Eigen
  nlohmann_json::nlohmann_json PRIVATE swarm_warnings)
