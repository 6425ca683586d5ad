# swarm_add_unit_test(NAME SOURCES... LIBS ...): one gtest executable, each test case a ctest test.
function(swarm_add_unit_test name)
  cmake_parse_arguments(T "SERIAL" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main swarm_warnings)
  target_compile_definitions(${name} PRIVATE SWARM_SHARED_DIR="${SWARM_SHARED_DIR}"
    SWARM_SOURCE_DIR="${SWARM_SOURCE_DIR}" SWARM_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  if(T_SERIAL)
    # Whole-system runs time robots and restarts: run them one at a time, not beside other tests.
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  endif()
endfunction()

# Every folder under tests/ with a CMakeLists.txt is a test layer (unit tests per library,
# integration tests across processes, benchmarks).
file(GLOB dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT dirs)
foreach(dir ${dirs})
  if(EXISTS ${dir}/CMakeLists.txt)
    get_filename_component(name ${dir} NAME)
    if(name STREQUAL "bench" AND NOT SWARM_BUILD_BENCHMARKS)
      continue()
    endif()
    add_subdirectory(${dir})
  endif()
endforeach()

