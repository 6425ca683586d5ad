# swarm-gateway: plans -> robots -> robot status; the sim backend is also the run's clock master.
# swarm_gateway_core is the pure part (plan executor, clock stepping,
# config, backends) that the unit tests link without DDS; swarm_gateway_service adds the DDS shell.
add_library(swarm_gateway_core STATIC
  src/sim_backend.cpp src/plan_executor.cpp
  src/clock_stepper.cpp src/config.cpp src/backend_factory.cpp src/xbee_backend.cpp
  src/mixed_backend.cpp)
target_include_directories(swarm_gateway_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_gateway_core PUBLIC swarm_world swarm_field swarm_devices swarm_planning swarm_core Eigen3::Eigen
  PRIVATE swarm_warnings)

add_library(swarm_gateway_service STATIC src/service.cpp)
target_link_libraries(swarm_gateway_service PUBLIC swarm_gateway_core swarm_service swarm_dds
  PRIVATE swarm_warnings)

add_executable(swarm-gateway main.cpp)
set_target_properties(swarm-gateway PROPERTIES OUTPUT_NAME swarm-gateway)
target_link_libraries(swarm-gateway PRIVATE swarm_gateway_service swarm_warnings)
