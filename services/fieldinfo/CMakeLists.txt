# swarm-fieldinfo: one command line over libs/fieldinfo.
add_executable(swarm_fieldinfo_main main.cpp)
set_target_properties(swarm_fieldinfo_main PROPERTIES OUTPUT_NAME swarm-fieldinfo)
target_link_libraries(swarm_fieldinfo_main PRIVATE swarm_fieldinfo CLI11::CLI11 swarm_warnings)
