# swarm_plot: a small SVG writer (field heatmaps, trajectories, obstacles, line charts) with no
# dependency beyond the standard library and Eigen, so any tool or test can draw what it computed.
add_library(swarm_plot STATIC src/svg_document.cpp src/colour.cpp src/axes.cpp src/map_plot.cpp
  src/line_chart.cpp)
target_include_directories(swarm_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_plot PUBLIC Eigen3::Eigen PRIVATE swarm_warnings)
