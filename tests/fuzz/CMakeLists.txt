# libFuzzer targets for every codec. Built only with -DSWARM_BUILD_FUZZERS=ON and a clang compiler;
# tests/fuzz/run-fuzzers.sh configures such a build on its own and runs each target for a while.
if(NOT SWARM_BUILD_FUZZERS)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(STATUS "tests/fuzz: SWARM_BUILD_FUZZERS needs clang (compiler is ${CMAKE_CXX_COMPILER_ID}); fuzzers skipped")
  return()
endif()

set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer)

# The codec sources again, instrumented for coverage (the regular swarm_codecs is not).
get_target_property(codec_sources swarm_codecs SOURCES)
get_target_property(codec_dir swarm_codecs SOURCE_DIR)
list(TRANSFORM codec_sources PREPEND "${codec_dir}/")
add_library(swarm_codecs_fuzzing STATIC ${codec_sources})
target_include_directories(swarm_codecs_fuzzing PUBLIC ${codec_dir}/include
  ${SWARM_SOURCE_DIR}/libs/devices/include)
target_compile_options(swarm_codecs_fuzzing PUBLIC -fsanitize=fuzzer-no-link,address,undefined
  -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_link_libraries(swarm_codecs_fuzzing PRIVATE swarm_warnings)

set(swarm_fuzz_targets "")
foreach(name vicon_datagram xbee_frame robot_command)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE swarm_codecs_fuzzing swarm_warnings)
  target_compile_options(fuzz_${name} PRIVATE ${fuzz_flags})
  target_link_options(fuzz_${name} PRIVATE ${fuzz_flags})
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  list(APPEND swarm_fuzz_targets fuzz_${name})
endforeach()
add_custom_target(swarm_fuzzers DEPENDS ${swarm_fuzz_targets})
