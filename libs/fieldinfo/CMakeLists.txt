# swarm_fieldinfo: what a field looks like (bounds, max, local maxima), its picture, its grid CSV
# and the survey interpolators' cross-validation error. swarm-fieldinfo (services/fieldinfo)
# prints it.
add_library(swarm_fieldinfo STATIC src/fieldinfo.cpp)
target_include_directories(swarm_fieldinfo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_fieldinfo PUBLIC swarm_field swarm_plot PRIVATE swarm_warnings)
