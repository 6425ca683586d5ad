# swarm-fieldinfo: what a field looks like (bounds, max, local maxima), its picture, its grid CSV,
# and the survey interpolators' cross-validation error. Logic in swarm_fieldinfo (tests link it).
add_library(swarm_fieldinfo STATIC src/fieldinfo.cpp)
target_include_directories(swarm_fieldinfo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_fieldinfo PUBLIC swarm_field swarm_plot PRIVATE swarm_warnings)

add_executable(swarm_fieldinfo_main main.cpp)
set_target_properties(swarm_fieldinfo_main PROPERTIES OUTPUT_NAME swarm-fieldinfo)
target_link_libraries(swarm_fieldinfo_main PRIVATE swarm_fieldinfo CLI11::CLI11 swarm_warnings)
