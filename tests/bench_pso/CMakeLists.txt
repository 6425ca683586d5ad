# swarm-bench-pso: our engine against pagmo2's pso on the same field, and the 17 x 1000 paper runs.
# Prints figures; asserts nothing about speed. Optional: needs pagmo2 (Debian's libpagmo-dev).
if(NOT SWARM_BUILD_BENCHMARKS)
  return()
endif()
find_package(Pagmo QUIET CONFIG)
if(NOT Pagmo_FOUND)
  message(STATUS "pagmo2 not found: swarm-bench-pso (PSO speed against pagmo) is not built")
  return()
endif()
add_executable(swarm_bench_pso bench_pso.cpp bench_surrogate.cpp)
target_link_libraries(swarm_bench_pso PRIVATE swarm_experiment swarm_field Pagmo::pagmo swarm_warnings)
target_compile_definitions(swarm_bench_pso PRIVATE SWARM_SOURCE_DIR="${SWARM_SOURCE_DIR}"
  SWARM_SHARED_DIR="${SWARM_SHARED_DIR}")
set_target_properties(swarm_bench_pso PROPERTIES OUTPUT_NAME swarm-bench-pso)
# A seconds-long smoke run so the program keeps working; it checks no timing.
add_test(NAME bench_pso_quick COMMAND swarm_bench_pso --quick)
swarm_test_environment(bench_pso_quick)
