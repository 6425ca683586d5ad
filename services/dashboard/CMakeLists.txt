# swarm-dashboard: the live page of a run and Foxglove on the same port. The page, the model and
# the server are libs/dashboard; this folder is main.cpp, the bus's readers (src/bus.cpp) and the
# service that ties them together (src/dashboard.cpp).
add_library(swarm_dashboard_service STATIC src/bus.cpp src/dashboard.cpp)
target_include_directories(swarm_dashboard_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_dashboard_service PUBLIC swarm_dashboard swarm_service swarm_dds
  PRIVATE swarm_warnings)

add_executable(swarm-dashboard main.cpp)
target_link_libraries(swarm-dashboard PRIVATE swarm_dashboard_service swarm_warnings)
