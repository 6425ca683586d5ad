# swarm_gateway: what swarm-gateway does without DDS: the plan executor (docs/protocol.md's
# iteration on each robot), clock stepping, its configuration and the robot backends (sim, xbee,
# mixed). services/gateway wires it to DDS; the launcher and the device emulator read its
# configuration through it.
add_library(swarm_gateway STATIC
  src/sim_backend.cpp src/plan_executor.cpp
  src/clock_stepper.cpp src/config.cpp src/backend_factory.cpp src/xbee_backend.cpp
  src/mixed_backend.cpp)
target_include_directories(swarm_gateway PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_gateway PUBLIC swarm_world swarm_field swarm_devices swarm_planning swarm_core Eigen3::Eigen
  PRIVATE swarm_warnings)
