add_library(swarm_monitor_service STATIC src/monitor.cpp)
target_include_directories(swarm_monitor_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_monitor_service PUBLIC swarm_service swarm_dds PRIVATE swarm_warnings)

add_executable(swarm-monitor main.cpp)
target_link_libraries(swarm-monitor PRIVATE swarm_monitor_service swarm_warnings)
