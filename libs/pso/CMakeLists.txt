# swarm_pso: the PSO engine (original, inertia weight, constriction, SPSO 2006/2011, and the
# Gaussian-process surrogate search; full, ring and
# adaptive random topologies; the paper's Constraints 1 and 2) with an ask/tell interface and
# JSON snapshots. No DDS, no I/O: the experiment tool, the tests and the optimizer service use it.
add_library(swarm_pso STATIC
  src/params.cpp
  src/param_table.cpp
  src/random.cpp
  src/topology.cpp
  src/engine.cpp
  src/snapshot.cpp
  src/params_config.cpp
  src/gp_model.cpp
  src/prefaulted_allocator.cpp
  src/surrogate.cpp)
target_include_directories(swarm_pso PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_pso PUBLIC swarm_core Eigen3::Eigen PRIVATE swarm_warnings)
# Hot numeric code: -fno-math-errno lets sqrt compile to one instruction (results are unchanged:
# only errno would differ, and nothing here reads it); -O3 for the update loops, without SLP
# vectorization (it packs the per-dimension draws and updates into 2-wide vectors, which costs
# more shuffles than it saves here: about 1 % more instructions per run, measured with callgrind).
target_compile_options(swarm_pso PRIVATE -fno-math-errno $<$<NOT:$<CONFIG:Debug>>:-O3 -fno-tree-slp-vectorize>)
