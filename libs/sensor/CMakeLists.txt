# swarm_sensor: the RSSI sensor model shared by swarm-experiment (in process) and the rssi
# service's sim backend: per-reading noise (Gaussian, or drawn from a survey's own residuals),
# several readings per stop with outlier rejection, whole-dBm quantization and the time the
# readings take; seeded per (run, robot, iteration, walk point) so every run is reproducible.
add_library(swarm_sensor STATIC src/outliers.cpp src/sensor_config.cpp src/sensor_model.cpp)
target_include_directories(swarm_sensor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_sensor PUBLIC swarm_field swarm_core PRIVATE swarm_warnings)
