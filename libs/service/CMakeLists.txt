# swarm_service: what every swarm-* program shares (common options, exit codes, health reporting).
execute_process(COMMAND git -C ${SWARM_SOURCE_DIR} rev-parse --short=12 HEAD
  OUTPUT_VARIABLE swarm_git_revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT swarm_git_revision)
  set(swarm_git_revision "unknown")
endif()
add_library(swarm_service STATIC src/cli.cpp src/health.cpp src/clock.cpp src/launcher_watch.cpp
  src/service_main.cpp src/service_context.cpp)
target_include_directories(swarm_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_service PUBLIC swarm_dds swarm_world swarm_core CLI11::CLI11 PRIVATE swarm_warnings)
target_compile_definitions(swarm_service PRIVATE SWARM_VERSION="${PROJECT_VERSION}"
  SWARM_GIT_REVISION="${swarm_git_revision}")
