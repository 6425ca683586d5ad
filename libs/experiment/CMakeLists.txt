# swarm_experiment: Monte-Carlo runs of the PSO engine on an RSSI field (the loop
# ask -> move -> sample -> tell, with a pluggable Mover), experiment files, the paper-style table
# and JSON report, pictures of a run, and the swarm-experiment command line.
add_library(swarm_experiment STATIC
  src/runner.cpp
  src/lane_runner.cpp
  src/obstacle_mover.cpp
  src/experiment_file.cpp
  src/report.cpp
  src/pictures.cpp
  src/advise.cpp
  src/advise_plot.cpp
  src/noise_sweep.cpp
  src/cli.cpp)
target_include_directories(swarm_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_experiment PUBLIC swarm_pso swarm_field swarm_sensor swarm_planning swarm_map swarm_world swarm_core
  Threads::Threads
  PRIVATE swarm_plot CLI11::CLI11 swarm_warnings)
# --paper finds the shipped experiment files here (a source checkout; installs pass their path).
target_compile_definitions(swarm_experiment PRIVATE
  SWARM_EXPERIMENTS_DIR="${SWARM_SOURCE_DIR}/deploy/experiments")
# The run loop is hot (see libs/pso/CMakeLists.txt for the reasons).
set_source_files_properties(src/runner.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-math-errno;$<$<NOT:$<CONFIG:Debug>>:-O3>")
# The lanes must round exactly as the scalar engine: never fuse a multiply and an add (no FMA is
# enabled anyway; this keeps it so if a build adds -march flags).
set_source_files_properties(src/lane_runner.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-math-errno;-ffp-contract=off;$<$<NOT:$<CONFIG:Debug>>:-O3>")
