# swarm-mapinfo: what a floor map holds for robots of a radius (cells, inflation, free floor and
# its regions), its picture, and paths on it. Logic in libs/map.
add_executable(swarm_mapinfo main.cpp)
set_target_properties(swarm_mapinfo PROPERTIES OUTPUT_NAME swarm-mapinfo)
target_link_libraries(swarm_mapinfo PRIVATE swarm_map swarm_plot CLI11::CLI11 swarm_warnings)
