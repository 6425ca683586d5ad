# swarm_field: RSSI fields behind one interface (surveys, the paper's eq. (1), synthetic maps),
# evaluated from precomputed regular grids; grid CSV export; construction from JSON configuration.
add_library(swarm_field STATIC
  src/grid_field.cpp
  src/survey_csv.cpp
  src/survey_field.cpp
  src/spot_index.cpp
  src/theoretical.cpp
  src/synthetic.cpp
  src/local_maxima.cpp
  src/grid_csv.cpp
  src/field_config.cpp)
target_include_directories(swarm_field PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_field PUBLIC swarm_core Eigen3::Eigen PRIVATE swarm_warnings)
